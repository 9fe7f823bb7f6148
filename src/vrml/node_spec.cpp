#include "node_spec.h"

#include <algorithm>

namespace fdp::vrml {

namespace {

// Generated once from ISO/IEC 14772-1 clause 6 and checked in; the table is sorted by node name.
constexpr FieldSpec kAnchorFields[] = {
    {"children", FieldType::MFNode, FieldKind::ExposedField},
    {"description", FieldType::SFString, FieldKind::ExposedField},
    {"parameter", FieldType::MFString, FieldKind::ExposedField},
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},
    {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
    {"addChildren", FieldType::MFNode, FieldKind::EventIn},
    {"removeChildren", FieldType::MFNode, FieldKind::EventIn},
};
constexpr FieldSpec kAppearanceFields[] = {
    {"material", FieldType::SFNode, FieldKind::ExposedField},
    {"texture", FieldType::SFNode, FieldKind::ExposedField},
    {"textureTransform", FieldType::SFNode, FieldKind::ExposedField},
};
constexpr FieldSpec kAudioClipFields[] = {
    {"description", FieldType::SFString, FieldKind::ExposedField},
    {"loop", FieldType::SFBool, FieldKind::ExposedField},
    {"pitch", FieldType::SFFloat, FieldKind::ExposedField},
    {"startTime", FieldType::SFTime, FieldKind::ExposedField},
    {"stopTime", FieldType::SFTime, FieldKind::ExposedField},
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"duration_changed", FieldType::SFTime, FieldKind::EventOut},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kBackgroundFields[] = {
    {"set_bind", FieldType::SFBool, FieldKind::EventIn},
    {"groundAngle", FieldType::MFFloat, FieldKind::ExposedField},
    {"groundColor", FieldType::MFColor, FieldKind::ExposedField},
    {"backUrl", FieldType::MFString, FieldKind::ExposedField},
    {"bottomUrl", FieldType::MFString, FieldKind::ExposedField},
    {"frontUrl", FieldType::MFString, FieldKind::ExposedField},
    {"leftUrl", FieldType::MFString, FieldKind::ExposedField},
    {"rightUrl", FieldType::MFString, FieldKind::ExposedField},
    {"topUrl", FieldType::MFString, FieldKind::ExposedField},
    {"skyAngle", FieldType::MFFloat, FieldKind::ExposedField},
    {"skyColor", FieldType::MFColor, FieldKind::ExposedField},
    {"isBound", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kBillboardFields[] = {
    {"addChildren", FieldType::MFNode, FieldKind::EventIn},
    {"removeChildren", FieldType::MFNode, FieldKind::EventIn},
    {"axisOfRotation", FieldType::SFVec3f, FieldKind::ExposedField},
    {"children", FieldType::MFNode, FieldKind::ExposedField},
    {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},
    {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
};
constexpr FieldSpec kBoxFields[] = {
    {"size", FieldType::SFVec3f, FieldKind::Field},
};
constexpr FieldSpec kCollisionFields[] = {
    {"addChildren", FieldType::MFNode, FieldKind::EventIn},   {"removeChildren", FieldType::MFNode, FieldKind::EventIn},
    {"children", FieldType::MFNode, FieldKind::ExposedField}, {"collide", FieldType::SFBool, FieldKind::ExposedField},
    {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},     {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
    {"proxy", FieldType::SFNode, FieldKind::Field},           {"collideTime", FieldType::SFTime, FieldKind::EventOut},
};
constexpr FieldSpec kColorFields[] = {
    {"color", FieldType::MFColor, FieldKind::ExposedField},
};
constexpr FieldSpec kColorInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFColor, FieldKind::ExposedField},
    {"value_changed", FieldType::SFColor, FieldKind::EventOut},
};
constexpr FieldSpec kConeFields[] = {
    {"bottomRadius", FieldType::SFFloat, FieldKind::Field},
    {"height", FieldType::SFFloat, FieldKind::Field},
    {"side", FieldType::SFBool, FieldKind::Field},
    {"bottom", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kCoordinateFields[] = {
    {"point", FieldType::MFVec3f, FieldKind::ExposedField},
};
constexpr FieldSpec kCoordinateInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFVec3f, FieldKind::ExposedField},
    {"value_changed", FieldType::MFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kCylinderFields[] = {
    {"bottom", FieldType::SFBool, FieldKind::Field},  {"height", FieldType::SFFloat, FieldKind::Field},
    {"radius", FieldType::SFFloat, FieldKind::Field}, {"side", FieldType::SFBool, FieldKind::Field},
    {"top", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kCylinderSensorFields[] = {
    {"autoOffset", FieldType::SFBool, FieldKind::ExposedField},
    {"diskAngle", FieldType::SFFloat, FieldKind::ExposedField},
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"maxAngle", FieldType::SFFloat, FieldKind::ExposedField},
    {"minAngle", FieldType::SFFloat, FieldKind::ExposedField},
    {"offset", FieldType::SFFloat, FieldKind::ExposedField},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"rotation_changed", FieldType::SFRotation, FieldKind::EventOut},
    {"trackPoint_changed", FieldType::SFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kDirectionalLightFields[] = {
    {"ambientIntensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"color", FieldType::SFColor, FieldKind::ExposedField},
    {"direction", FieldType::SFVec3f, FieldKind::ExposedField},
    {"intensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"on", FieldType::SFBool, FieldKind::ExposedField},
};
constexpr FieldSpec kElevationGridFields[] = {
    {"set_height", FieldType::MFFloat, FieldKind::EventIn},   {"color", FieldType::SFNode, FieldKind::ExposedField},
    {"normal", FieldType::SFNode, FieldKind::ExposedField},   {"texCoord", FieldType::SFNode, FieldKind::ExposedField},
    {"height", FieldType::MFFloat, FieldKind::Field},         {"ccw", FieldType::SFBool, FieldKind::Field},
    {"colorPerVertex", FieldType::SFBool, FieldKind::Field},  {"creaseAngle", FieldType::SFFloat, FieldKind::Field},
    {"normalPerVertex", FieldType::SFBool, FieldKind::Field}, {"solid", FieldType::SFBool, FieldKind::Field},
    {"xDimension", FieldType::SFInt32, FieldKind::Field},     {"xSpacing", FieldType::SFFloat, FieldKind::Field},
    {"zDimension", FieldType::SFInt32, FieldKind::Field},     {"zSpacing", FieldType::SFFloat, FieldKind::Field},
};
constexpr FieldSpec kExtrusionFields[] = {
    {"set_crossSection", FieldType::MFVec2f, FieldKind::EventIn},
    {"set_orientation", FieldType::MFRotation, FieldKind::EventIn},
    {"set_scale", FieldType::MFVec2f, FieldKind::EventIn},
    {"set_spine", FieldType::MFVec3f, FieldKind::EventIn},
    {"beginCap", FieldType::SFBool, FieldKind::Field},
    {"ccw", FieldType::SFBool, FieldKind::Field},
    {"convex", FieldType::SFBool, FieldKind::Field},
    {"creaseAngle", FieldType::SFFloat, FieldKind::Field},
    {"crossSection", FieldType::MFVec2f, FieldKind::Field},
    {"endCap", FieldType::SFBool, FieldKind::Field},
    {"orientation", FieldType::MFRotation, FieldKind::Field},
    {"scale", FieldType::MFVec2f, FieldKind::Field},
    {"solid", FieldType::SFBool, FieldKind::Field},
    {"spine", FieldType::MFVec3f, FieldKind::Field},
};
constexpr FieldSpec kFogFields[] = {
    {"color", FieldType::SFColor, FieldKind::ExposedField},
    {"fogType", FieldType::SFString, FieldKind::ExposedField},
    {"visibilityRange", FieldType::SFFloat, FieldKind::ExposedField},
    {"set_bind", FieldType::SFBool, FieldKind::EventIn},
    {"isBound", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kFontStyleFields[] = {
    {"family", FieldType::MFString, FieldKind::Field},    {"horizontal", FieldType::SFBool, FieldKind::Field},
    {"justify", FieldType::MFString, FieldKind::Field},   {"language", FieldType::SFString, FieldKind::Field},
    {"leftToRight", FieldType::SFBool, FieldKind::Field}, {"size", FieldType::SFFloat, FieldKind::Field},
    {"spacing", FieldType::SFFloat, FieldKind::Field},    {"style", FieldType::SFString, FieldKind::Field},
    {"topToBottom", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kGroupFields[] = {
    {"addChildren", FieldType::MFNode, FieldKind::EventIn},   {"removeChildren", FieldType::MFNode, FieldKind::EventIn},
    {"children", FieldType::MFNode, FieldKind::ExposedField}, {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},
    {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
};
constexpr FieldSpec kImageTextureFields[] = {
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"repeatS", FieldType::SFBool, FieldKind::Field},
    {"repeatT", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kIndexedFaceSetFields[] = {
    {"set_colorIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"set_coordIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"set_normalIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"set_texCoordIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"color", FieldType::SFNode, FieldKind::ExposedField},
    {"coord", FieldType::SFNode, FieldKind::ExposedField},
    {"normal", FieldType::SFNode, FieldKind::ExposedField},
    {"texCoord", FieldType::SFNode, FieldKind::ExposedField},
    {"ccw", FieldType::SFBool, FieldKind::Field},
    {"colorIndex", FieldType::MFInt32, FieldKind::Field},
    {"colorPerVertex", FieldType::SFBool, FieldKind::Field},
    {"convex", FieldType::SFBool, FieldKind::Field},
    {"coordIndex", FieldType::MFInt32, FieldKind::Field},
    {"creaseAngle", FieldType::SFFloat, FieldKind::Field},
    {"normalIndex", FieldType::MFInt32, FieldKind::Field},
    {"normalPerVertex", FieldType::SFBool, FieldKind::Field},
    {"solid", FieldType::SFBool, FieldKind::Field},
    {"texCoordIndex", FieldType::MFInt32, FieldKind::Field},
};
constexpr FieldSpec kIndexedLineSetFields[] = {
    {"set_colorIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"set_coordIndex", FieldType::MFInt32, FieldKind::EventIn},
    {"color", FieldType::SFNode, FieldKind::ExposedField},
    {"coord", FieldType::SFNode, FieldKind::ExposedField},
    {"colorIndex", FieldType::MFInt32, FieldKind::Field},
    {"colorPerVertex", FieldType::SFBool, FieldKind::Field},
    {"coordIndex", FieldType::MFInt32, FieldKind::Field},
};
constexpr FieldSpec kInlineFields[] = {
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},
    {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
};
constexpr FieldSpec kLODFields[] = {
    {"level", FieldType::MFNode, FieldKind::ExposedField},
    {"center", FieldType::SFVec3f, FieldKind::Field},
    {"range", FieldType::MFFloat, FieldKind::Field},
};
constexpr FieldSpec kMaterialFields[] = {
    {"ambientIntensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"diffuseColor", FieldType::SFColor, FieldKind::ExposedField},
    {"emissiveColor", FieldType::SFColor, FieldKind::ExposedField},
    {"shininess", FieldType::SFFloat, FieldKind::ExposedField},
    {"specularColor", FieldType::SFColor, FieldKind::ExposedField},
    {"transparency", FieldType::SFFloat, FieldKind::ExposedField},
};
constexpr FieldSpec kMovieTextureFields[] = {
    {"loop", FieldType::SFBool, FieldKind::ExposedField},
    {"speed", FieldType::SFFloat, FieldKind::ExposedField},
    {"startTime", FieldType::SFTime, FieldKind::ExposedField},
    {"stopTime", FieldType::SFTime, FieldKind::ExposedField},
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"repeatS", FieldType::SFBool, FieldKind::Field},
    {"repeatT", FieldType::SFBool, FieldKind::Field},
    {"duration_changed", FieldType::SFTime, FieldKind::EventOut},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kNavigationInfoFields[] = {
    {"set_bind", FieldType::SFBool, FieldKind::EventIn},
    {"avatarSize", FieldType::MFFloat, FieldKind::ExposedField},
    {"headlight", FieldType::SFBool, FieldKind::ExposedField},
    {"speed", FieldType::SFFloat, FieldKind::ExposedField},
    {"type", FieldType::MFString, FieldKind::ExposedField},
    {"visibilityLimit", FieldType::SFFloat, FieldKind::ExposedField},
    {"isBound", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kNormalFields[] = {
    {"vector", FieldType::MFVec3f, FieldKind::ExposedField},
};
constexpr FieldSpec kNormalInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFVec3f, FieldKind::ExposedField},
    {"value_changed", FieldType::MFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kOrientationInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFRotation, FieldKind::ExposedField},
    {"value_changed", FieldType::SFRotation, FieldKind::EventOut},
};
constexpr FieldSpec kPixelTextureFields[] = {
    {"image", FieldType::SFImage, FieldKind::ExposedField},
    {"repeatS", FieldType::SFBool, FieldKind::Field},
    {"repeatT", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kPlaneSensorFields[] = {
    {"autoOffset", FieldType::SFBool, FieldKind::ExposedField},
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"maxPosition", FieldType::SFVec2f, FieldKind::ExposedField},
    {"minPosition", FieldType::SFVec2f, FieldKind::ExposedField},
    {"offset", FieldType::SFVec3f, FieldKind::ExposedField},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"trackPoint_changed", FieldType::SFVec3f, FieldKind::EventOut},
    {"translation_changed", FieldType::SFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kPointLightFields[] = {
    {"ambientIntensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"attenuation", FieldType::SFVec3f, FieldKind::ExposedField},
    {"color", FieldType::SFColor, FieldKind::ExposedField},
    {"intensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"location", FieldType::SFVec3f, FieldKind::ExposedField},
    {"on", FieldType::SFBool, FieldKind::ExposedField},
    {"radius", FieldType::SFFloat, FieldKind::ExposedField},
};
constexpr FieldSpec kPointSetFields[] = {
    {"color", FieldType::SFNode, FieldKind::ExposedField},
    {"coord", FieldType::SFNode, FieldKind::ExposedField},
};
constexpr FieldSpec kPositionInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFVec3f, FieldKind::ExposedField},
    {"value_changed", FieldType::SFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kProximitySensorFields[] = {
    {"center", FieldType::SFVec3f, FieldKind::ExposedField},
    {"size", FieldType::SFVec3f, FieldKind::ExposedField},
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"position_changed", FieldType::SFVec3f, FieldKind::EventOut},
    {"orientation_changed", FieldType::SFRotation, FieldKind::EventOut},
    {"enterTime", FieldType::SFTime, FieldKind::EventOut},
    {"exitTime", FieldType::SFTime, FieldKind::EventOut},
};
constexpr FieldSpec kScalarInterpolatorFields[] = {
    {"set_fraction", FieldType::SFFloat, FieldKind::EventIn},
    {"key", FieldType::MFFloat, FieldKind::ExposedField},
    {"keyValue", FieldType::MFFloat, FieldKind::ExposedField},
    {"value_changed", FieldType::SFFloat, FieldKind::EventOut},
};
constexpr FieldSpec kScriptFields[] = {
    {"url", FieldType::MFString, FieldKind::ExposedField},
    {"directOutput", FieldType::SFBool, FieldKind::Field},
    {"mustEvaluate", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kShapeFields[] = {
    {"appearance", FieldType::SFNode, FieldKind::ExposedField},
    {"geometry", FieldType::SFNode, FieldKind::ExposedField},
};
constexpr FieldSpec kSoundFields[] = {
    {"direction", FieldType::SFVec3f, FieldKind::ExposedField},
    {"intensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"location", FieldType::SFVec3f, FieldKind::ExposedField},
    {"maxBack", FieldType::SFFloat, FieldKind::ExposedField},
    {"maxFront", FieldType::SFFloat, FieldKind::ExposedField},
    {"minBack", FieldType::SFFloat, FieldKind::ExposedField},
    {"minFront", FieldType::SFFloat, FieldKind::ExposedField},
    {"priority", FieldType::SFFloat, FieldKind::ExposedField},
    {"source", FieldType::SFNode, FieldKind::ExposedField},
    {"spatialize", FieldType::SFBool, FieldKind::Field},
};
constexpr FieldSpec kSphereFields[] = {
    {"radius", FieldType::SFFloat, FieldKind::Field},
};
constexpr FieldSpec kSphereSensorFields[] = {
    {"autoOffset", FieldType::SFBool, FieldKind::ExposedField},
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"offset", FieldType::SFRotation, FieldKind::ExposedField},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"rotation_changed", FieldType::SFRotation, FieldKind::EventOut},
    {"trackPoint_changed", FieldType::SFVec3f, FieldKind::EventOut},
};
constexpr FieldSpec kSpotLightFields[] = {
    {"ambientIntensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"attenuation", FieldType::SFVec3f, FieldKind::ExposedField},
    {"beamWidth", FieldType::SFFloat, FieldKind::ExposedField},
    {"color", FieldType::SFColor, FieldKind::ExposedField},
    {"cutOffAngle", FieldType::SFFloat, FieldKind::ExposedField},
    {"direction", FieldType::SFVec3f, FieldKind::ExposedField},
    {"intensity", FieldType::SFFloat, FieldKind::ExposedField},
    {"location", FieldType::SFVec3f, FieldKind::ExposedField},
    {"on", FieldType::SFBool, FieldKind::ExposedField},
    {"radius", FieldType::SFFloat, FieldKind::ExposedField},
};
constexpr FieldSpec kSwitchFields[] = {
    {"choice", FieldType::MFNode, FieldKind::ExposedField},
    {"whichChoice", FieldType::SFInt32, FieldKind::ExposedField},
};
constexpr FieldSpec kTextFields[] = {
    {"string", FieldType::MFString, FieldKind::ExposedField},
    {"fontStyle", FieldType::SFNode, FieldKind::ExposedField},
    {"length", FieldType::MFFloat, FieldKind::ExposedField},
    {"maxExtent", FieldType::SFFloat, FieldKind::ExposedField},
};
constexpr FieldSpec kTextureCoordinateFields[] = {
    {"point", FieldType::MFVec2f, FieldKind::ExposedField},
};
constexpr FieldSpec kTextureTransformFields[] = {
    {"center", FieldType::SFVec2f, FieldKind::ExposedField},
    {"rotation", FieldType::SFFloat, FieldKind::ExposedField},
    {"scale", FieldType::SFVec2f, FieldKind::ExposedField},
    {"translation", FieldType::SFVec2f, FieldKind::ExposedField},
};
constexpr FieldSpec kTimeSensorFields[] = {
    {"cycleInterval", FieldType::SFTime, FieldKind::ExposedField},
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"loop", FieldType::SFBool, FieldKind::ExposedField},
    {"startTime", FieldType::SFTime, FieldKind::ExposedField},
    {"stopTime", FieldType::SFTime, FieldKind::ExposedField},
    {"cycleTime", FieldType::SFTime, FieldKind::EventOut},
    {"fraction_changed", FieldType::SFFloat, FieldKind::EventOut},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"time", FieldType::SFTime, FieldKind::EventOut},
};
constexpr FieldSpec kTouchSensorFields[] = {
    {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"hitNormal_changed", FieldType::SFVec3f, FieldKind::EventOut},
    {"hitPoint_changed", FieldType::SFVec3f, FieldKind::EventOut},
    {"hitTexCoord_changed", FieldType::SFVec2f, FieldKind::EventOut},
    {"isActive", FieldType::SFBool, FieldKind::EventOut},
    {"isOver", FieldType::SFBool, FieldKind::EventOut},
    {"touchTime", FieldType::SFTime, FieldKind::EventOut},
};
constexpr FieldSpec kTransformFields[] = {
    {"addChildren", FieldType::MFNode, FieldKind::EventIn},
    {"removeChildren", FieldType::MFNode, FieldKind::EventIn},
    {"center", FieldType::SFVec3f, FieldKind::ExposedField},
    {"children", FieldType::MFNode, FieldKind::ExposedField},
    {"rotation", FieldType::SFRotation, FieldKind::ExposedField},
    {"scale", FieldType::SFVec3f, FieldKind::ExposedField},
    {"scaleOrientation", FieldType::SFRotation, FieldKind::ExposedField},
    {"translation", FieldType::SFVec3f, FieldKind::ExposedField},
    {"bboxCenter", FieldType::SFVec3f, FieldKind::Field},
    {"bboxSize", FieldType::SFVec3f, FieldKind::Field},
};
constexpr FieldSpec kViewpointFields[] = {
    {"set_bind", FieldType::SFBool, FieldKind::EventIn},
    {"fieldOfView", FieldType::SFFloat, FieldKind::ExposedField},
    {"jump", FieldType::SFBool, FieldKind::ExposedField},
    {"orientation", FieldType::SFRotation, FieldKind::ExposedField},
    {"position", FieldType::SFVec3f, FieldKind::ExposedField},
    {"description", FieldType::SFString, FieldKind::Field},
    {"bindTime", FieldType::SFTime, FieldKind::EventOut},
    {"isBound", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kVisibilitySensorFields[] = {
    {"center", FieldType::SFVec3f, FieldKind::ExposedField}, {"enabled", FieldType::SFBool, FieldKind::ExposedField},
    {"size", FieldType::SFVec3f, FieldKind::ExposedField},   {"enterTime", FieldType::SFTime, FieldKind::EventOut},
    {"exitTime", FieldType::SFTime, FieldKind::EventOut},    {"isActive", FieldType::SFBool, FieldKind::EventOut},
};
constexpr FieldSpec kWorldInfoFields[] = {
    {"info", FieldType::MFString, FieldKind::Field},
    {"title", FieldType::SFString, FieldKind::Field},
};

constexpr NodeSpec kNodes[] = {
    {"Anchor", kAnchorFields},
    {"Appearance", kAppearanceFields},
    {"AudioClip", kAudioClipFields},
    {"Background", kBackgroundFields},
    {"Billboard", kBillboardFields},
    {"Box", kBoxFields},
    {"Collision", kCollisionFields},
    {"Color", kColorFields},
    {"ColorInterpolator", kColorInterpolatorFields},
    {"Cone", kConeFields},
    {"Coordinate", kCoordinateFields},
    {"CoordinateInterpolator", kCoordinateInterpolatorFields},
    {"Cylinder", kCylinderFields},
    {"CylinderSensor", kCylinderSensorFields},
    {"DirectionalLight", kDirectionalLightFields},
    {"ElevationGrid", kElevationGridFields},
    {"Extrusion", kExtrusionFields},
    {"Fog", kFogFields},
    {"FontStyle", kFontStyleFields},
    {"Group", kGroupFields},
    {"ImageTexture", kImageTextureFields},
    {"IndexedFaceSet", kIndexedFaceSetFields},
    {"IndexedLineSet", kIndexedLineSetFields},
    {"Inline", kInlineFields},
    {"LOD", kLODFields},
    {"Material", kMaterialFields},
    {"MovieTexture", kMovieTextureFields},
    {"NavigationInfo", kNavigationInfoFields},
    {"Normal", kNormalFields},
    {"NormalInterpolator", kNormalInterpolatorFields},
    {"OrientationInterpolator", kOrientationInterpolatorFields},
    {"PixelTexture", kPixelTextureFields},
    {"PlaneSensor", kPlaneSensorFields},
    {"PointLight", kPointLightFields},
    {"PointSet", kPointSetFields},
    {"PositionInterpolator", kPositionInterpolatorFields},
    {"ProximitySensor", kProximitySensorFields},
    {"ScalarInterpolator", kScalarInterpolatorFields},
    {"Script", kScriptFields},
    {"Shape", kShapeFields},
    {"Sound", kSoundFields},
    {"Sphere", kSphereFields},
    {"SphereSensor", kSphereSensorFields},
    {"SpotLight", kSpotLightFields},
    {"Switch", kSwitchFields},
    {"Text", kTextFields},
    {"TextureCoordinate", kTextureCoordinateFields},
    {"TextureTransform", kTextureTransformFields},
    {"TimeSensor", kTimeSensorFields},
    {"TouchSensor", kTouchSensorFields},
    {"Transform", kTransformFields},
    {"Viewpoint", kViewpointFields},
    {"VisibilitySensor", kVisibilitySensorFields},
    {"WorldInfo", kWorldInfoFields},
};

constexpr std::string_view kTypeNames[] = {
    "SFBool",  "SFColor", "SFFloat", "SFImage", "SFInt32", "SFNode",     "SFRotation", "SFString", "SFTime",  "SFVec2f",
    "SFVec3f", "MFColor", "MFFloat", "MFInt32", "MFNode",  "MFRotation", "MFString",   "MFTime",   "MFVec2f", "MFVec3f",
};

}  // namespace

const FieldSpec* NodeSpec::find(std::string_view fieldName) const
{
    for (const FieldSpec& f : fields)
        if (f.name == fieldName)
            return &f;
    // An exposedField "x" also answers to "set_x" and "x_changed" (ISO/IEC 14772-1, 4.7).
    std::string_view base;
    if (fieldName.starts_with("set_"))
        base = fieldName.substr(4);
    else if (fieldName.ends_with("_changed"))
        base = fieldName.substr(0, fieldName.size() - 8);
    if (base.empty())
        return nullptr;
    for (const FieldSpec& f : fields)
        if (f.name == base && f.kind == FieldKind::ExposedField)
            return &f;
    return nullptr;
}

const NodeSpec* findNodeSpec(std::string_view name)
{
    const auto* it = std::lower_bound(std::begin(kNodes), std::end(kNodes), name,
                                      [](const NodeSpec& spec, std::string_view n) { return spec.name < n; });
    return it != std::end(kNodes) && it->name == name ? it : nullptr;
}

std::string_view fieldTypeName(FieldType type) { return kTypeNames[static_cast<int>(type)]; }

bool fieldTypeFromName(std::string_view name, FieldType& out)
{
    for (std::size_t i = 0; i < std::size(kTypeNames); ++i)
        if (kTypeNames[i] == name) {
            out = static_cast<FieldType>(i);
            return true;
        }
    return false;
}

bool isMultiple(FieldType type) { return type >= FieldType::MFColor; }

int floatsPerElement(FieldType type)
{
    switch (type) {
        case FieldType::SFFloat:
        case FieldType::MFFloat: return 1;
        case FieldType::SFVec2f:
        case FieldType::MFVec2f: return 2;
        case FieldType::SFVec3f:
        case FieldType::MFVec3f:
        case FieldType::SFColor:
        case FieldType::MFColor: return 3;
        case FieldType::SFRotation:
        case FieldType::MFRotation: return 4;
        default: return 0;
    }
}

}  // namespace fdp::vrml
