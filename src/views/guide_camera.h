#pragma once

// How the guide view shows a feature point: from which side, how close, and whether one surface is shown alone
// (the tongue, the teeth). Pure functions over plain values, no Qt and no GL, so the choice is unit-tested as a
// table. Directions follow render::Camera: the face looks along +z, y is up, the face's left is +x.

#include "fdp/feature_points.h"
#include "render/camera.h"

#include <glm/vec3.hpp>

namespace fdp {

struct GuideShotInput {
    FeaturePointId id;
    glm::vec3 point{0.0f};      // where the guide's .fdp puts the point, world space
    int surface = -1;           // the surface it lies on; -1 when it is on none
    glm::vec3 modelMin{-1.0f};  // the whole model's bounds
    glm::vec3 modelMax{1.0f};
    glm::vec3 surfaceMin{0.0f};  // `surface`'s bounds (used when the shot isolates it)
    glm::vec3 surfaceMax{0.0f};
};

struct GuideShot {
    render::ViewPreset preset = render::ViewPreset::Front;
    // Turned further from the preset: yaw about world +y (positive: the eye moves towards the face's left, +x),
    // pitch (positive: the eye rises and looks down). Degrees.
    float yawDegrees = 0.0f;
    float pitchDegrees = 0.0f;
    glm::vec3 focus{0.0f};  // the camera's target
    float radius = 1.0f;    // as render::Camera::focus: fills about a third of the view's height
    int isolatedSurface = -1;
    // The point is hidden from every side (7.1 inside the neck, the inner lip contour between closed lips): the
    // guide draws markers through the surfaces (RenderSettings::xray).
    bool xray = false;
};

// Front, framed so the point sits in its facial context (the mouth around a lip point, both eyes around a pupil);
// a side view of the ear for group 10 (Left shows the face's left, from +x); the head in profile for 11.6 (back
// of skull) and 7.1 (top of spine, inside the neck, in x-ray, as are the inner lip points); from above the forehead
// for 11.4/11.5; a three-quarter view for the jaw corners and cheeks. Group 6 (tongue) and 9.8-9.11 (teeth) isolate the
// surface the point lies on and frame it; 11.4 and 11.6 isolate theirs without reframing (the skull under the hair).
// Never fails: an unknown id gets the front rule.
GuideShot chooseGuideShot(const GuideShotInput& input);

// A camera direction and framing that can be interpolated: the guide animates between two of these.
struct CameraPose {
    float yawDegrees = 0.0f;    // 0: from the front (+z); 90: from the face's left (+x)
    float pitchDegrees = 0.0f;  // positive: from above
    glm::vec3 target{0.0f};
    float radius = 1.0f;  // as render::Camera::focus
};

CameraPose poseOf(const GuideShot& shot);
// The pose the camera has now (its roll, if a trackball drag left one, is dropped).
CameraPose poseOf(const render::Camera& camera);
// From `a` at t = 0 to `b` at t = 1; yaw turns the short way round, radius interpolates geometrically.
CameraPose interpolate(const CameraPose& a, const CameraPose& b, float t);
// Turns `camera` to the pose; its projection, navigation style and scene size stay.
void applyPose(render::Camera& camera, const CameraPose& pose);

}  // namespace fdp
