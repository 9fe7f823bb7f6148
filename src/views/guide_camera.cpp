#include "guide_camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace fdp {

namespace {

using render::ViewPreset;

FaceSide sideOf(const GuideShotInput& in, const glm::vec3& centre)
{
    if (const FeaturePointInfo* info = findFeaturePoint(in.id); info && info->side != FaceSide::Unknown)
        return info->side;
    return in.point.x >= centre.x ? FaceSide::Left : FaceSide::Right;
}

// Left side of the face (+x) turns the eye towards +x.
float towards(FaceSide side, float degrees) { return side == FaceSide::Right ? -degrees : degrees; }

bool isTeeth(FeaturePointId id) { return id.group == 9 && id.index >= 8 && id.index <= 11; }
bool isInnerLip(FeaturePointId id) { return id.group == 2 && id.index >= 2 && id.index <= 9; }

// The model's frame around the point: its centre, its size (the unit of every radius) and the face's side.
struct ShotContext {
    const GuideShotInput& in;
    glm::vec3 centre;
    // The model's bounding radius is the unit: a head alone and a head with shoulders differ, but the features
    // keep their proportion to it well enough for framing.
    float size;
    FaceSide side;

    explicit ShotContext(const GuideShotInput& input)
        : in(input), centre(0.5f * (input.modelMin + input.modelMax)),
          size(std::max(0.5f * glm::length(input.modelMax - input.modelMin), 1e-6f)), side(sideOf(input, centre))
    {}

    // From the front, on the point.
    GuideShot base() const
    {
        GuideShot shot;
        shot.focus = in.point;
        shot.radius = 0.3f * size;
        return shot;
    }

    // Blend the focus a little towards the face's centre line and middle height, so the point sits among its
    // neighbours (a chin point shows the mouth above it, not the empty space below the chin).
    glm::vec3 inContext(float towardsCentre) const
    {
        glm::vec3 f = in.point;
        f.x += towardsCentre * (centre.x - f.x);
        f.y += towardsCentre * (centre.y - f.y);
        return f;
    }
};

// The tongue and the teeth: their surface alone, framed.
GuideShot isolatedSurfaceShot(const ShotContext& c)
{
    const GuideShotInput& in = c.in;
    GuideShot shot = c.base();
    const glm::vec3 surfaceCentre = 0.5f * (in.surfaceMin + in.surfaceMax);
    const float surfaceSize = 0.5f * glm::length(in.surfaceMax - in.surfaceMin);
    shot.isolatedSurface = in.surface;
    shot.focus = surfaceCentre;
    shot.radius = std::max(0.42f * surfaceSize, 0.03f * c.size);
    // The tongue lies flat: seen from the front it is a sliver, from above the front its whole top shows.
    shot.pitchDegrees = in.id.group == 6 ? 40.0f : 8.0f;
    return shot;
}

// The ear (group 10), the head in profile (11.6, 7.1), the top of the skull (11.4, 11.5) and the hair line
// (group 11); none for the other points.
std::optional<GuideShot> headShot(const ShotContext& c)
{
    const GuideShotInput& in = c.in;
    const FeaturePointId id = in.id;
    GuideShot shot = c.base();
    if (id.group == 10) {
        shot.preset = c.side == FaceSide::Right ? ViewPreset::Right : ViewPreset::Left;
        shot.focus = in.point;
        shot.radius = 0.17f * c.size;
        return shot;
    }
    if (id == FeaturePointId{11, 6} || id == FeaturePointId{7, 1}) {
        // In profile: the back of the skull on the silhouette, the top of the spine inside the neck.
        shot.preset = ViewPreset::Left;
        shot.yawDegrees = id.group == 11 ? 25.0f : 0.0f;  // a little of the back, still the face's profile
        shot.focus = glm::vec3(c.centre.x, 0.5f * (in.point.y + c.centre.y), 0.5f * (in.point.z + c.centre.z));
        shot.radius = 0.3f * c.size;
        shot.xray = id.group == 7;
        if (id.group == 11)
            shot.isolatedSurface = in.surface;  // the skull under the hair
        return shot;
    }
    if (id.group == 11 && (id.index == 4 || id.index == 5)) {
        shot.pitchDegrees = 50.0f;
        shot.focus = c.inContext(0.15f);
        shot.radius = 0.24f * c.size;
        // The top of the skull lies under any hair: show its surface alone. 11.5 is on the hair itself.
        if (id.index == 4)
            shot.isolatedSurface = in.surface;
        return shot;
    }
    if (id.group == 11) {  // the hair line: the forehead from a little above
        shot.pitchDegrees = 15.0f;
        shot.focus = c.inContext(0.3f);
        shot.radius = 0.2f * c.size;
        return shot;
    }
    return std::nullopt;
}

// The face's own points: the jaw corners (2.13, 2.14) and cheeks (group 5) three-quarter, the eyes and brows
// (groups 3, 4) as a pair, and the rest (the mouth, the nose, the chin, unknown ids) from the front.
GuideShot faceShot(const ShotContext& c)
{
    const GuideShotInput& in = c.in;
    const FeaturePointId id = in.id;
    GuideShot shot = c.base();
    if (id == FeaturePointId{2, 13} || id == FeaturePointId{2, 14}) {
        shot.yawDegrees = towards(c.side, 45.0f);
        shot.focus = c.inContext(0.35f);
        shot.radius = 0.2f * c.size;
        return shot;
    }
    if (id.group == 5) {
        shot.yawDegrees = towards(c.side, 25.0f);
        shot.focus = c.inContext(0.3f);
        shot.radius = 0.17f * c.size;
        return shot;
    }
    if (id.group == 3 || id.group == 4) {
        // Both eyes (and brows) in view: the pair reads as a face, one eye alone does not.
        shot.focus = in.point;
        shot.focus.x = c.centre.x + 0.35f * (in.point.x - c.centre.x);
        shot.radius = 0.13f * c.size;
        return shot;
    }
    shot.focus = c.inContext(0.25f);
    shot.radius = 0.14f * c.size;
    // The inner lip contour lies where the closed lips meet, behind their outer surfaces from any side.
    shot.xray = isInnerLip(id);
    return shot;
}

}  // namespace

GuideShot chooseGuideShot(const GuideShotInput& in)
{
    const ShotContext context(in);
    if (in.surface >= 0 && (in.id.group == 6 || isTeeth(in.id)))
        return isolatedSurfaceShot(context);
    if (std::optional<GuideShot> shot = headShot(context))
        return *shot;
    return faceShot(context);
}

CameraPose poseOf(const GuideShot& shot)
{
    float yaw = 0.0f, pitch = 0.0f;
    switch (shot.preset) {
        case ViewPreset::Front: break;
        case ViewPreset::Back: yaw = 180.0f; break;
        case ViewPreset::Left: yaw = 90.0f; break;
        case ViewPreset::Right: yaw = -90.0f; break;
        case ViewPreset::Top: pitch = 90.0f; break;
        case ViewPreset::Bottom: pitch = -90.0f; break;
    }
    return {std::remainder(yaw + shot.yawDegrees, 360.0f), std::clamp(pitch + shot.pitchDegrees, -90.0f, 90.0f),
            shot.focus, shot.radius};
}

CameraPose poseOf(const render::Camera& camera)
{
    CameraPose pose;
    const glm::vec3 toEye = glm::normalize(camera.eye() - camera.target());
    pose.pitchDegrees = glm::degrees(std::asin(std::clamp(toEye.y, -1.0f, 1.0f)));
    if (std::abs(toEye.y) > 0.999f) {
        // On a pole the direction says nothing about yaw; the up vector does (Top has up -z at yaw 0).
        const glm::vec3 up = camera.orientation() * glm::vec3(0.0f, 1.0f, 0.0f);
        pose.yawDegrees =
            toEye.y > 0.0f ? glm::degrees(std::atan2(-up.x, -up.z)) : glm::degrees(std::atan2(up.x, up.z));
    } else {
        pose.yawDegrees = glm::degrees(std::atan2(toEye.x, toEye.z));
    }
    pose.target = camera.target();
    // focus() maps a radius to a distance linearly (above the minimum distance); measure the factor.
    render::Camera probe = camera;
    const float reference = std::max(camera.sceneSize(), 1e-6f);
    probe.focus(camera.target(), reference);
    pose.radius = camera.distance() * reference / probe.distance();
    return pose;
}

CameraPose interpolate(const CameraPose& a, const CameraPose& b, float t)
{
    const float s = std::clamp(t, 0.0f, 1.0f);
    CameraPose pose;
    pose.yawDegrees = a.yawDegrees + s * std::remainder(b.yawDegrees - a.yawDegrees, 360.0f);
    pose.pitchDegrees = a.pitchDegrees + s * (b.pitchDegrees - a.pitchDegrees);
    pose.target = a.target + s * (b.target - a.target);
    pose.radius = (a.radius > 0.0f && b.radius > 0.0f) ? a.radius * std::pow(b.radius / a.radius, s)
                                                       : a.radius + s * (b.radius - a.radius);
    return pose;
}

void applyPose(render::Camera& camera, const CameraPose& pose)
{
    // The camera turns only through its presets and drags; a turntable drag from Front by a known number of
    // pixels gives exactly the angles (half a turn per viewport height).
    const render::NavigationStyle style = camera.navigationStyle();
    camera.setNavigationStyle(render::NavigationStyle::Turntable);
    camera.setPreset(ViewPreset::Front);
    const render::Viewport viewport{1000, 1000, 1.0f};
    const float pixelsPerDegree = float(viewport.height) / 180.0f;
    camera.orbit(glm::vec2(0.0f), glm::vec2(-pose.yawDegrees * pixelsPerDegree, pose.pitchDegrees * pixelsPerDegree),
                 viewport);
    camera.setNavigationStyle(style);
    camera.focus(pose.target, pose.radius);
}

}  // namespace fdp
