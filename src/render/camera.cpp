#include "camera.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace fdp::render {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 0.5f * kPi;
// Turntable pitch stops half a degree short of the poles, where yaw about +y would turn into a spin.
constexpr float kPitchLimit = kHalfPi - 0.5f * kPi / 180.0f;
// Close enough that a lip vertex and its neighbours fill the view (a head of radius 12 cm: 1.2 mm away, 0.8 mm
// of view height), far enough from float noise: vertices are floats, and at 1e-3 a model placed a few radii off
// the origin already jitters by half a pixel.
constexpr float kMinDistanceFraction = 1e-2f;
constexpr float kMaxDistanceFraction = 1e4f;
constexpr float kZoomPerStep = 0.8f;
// frame() leaves a tenth of the half-height free around the sphere.
constexpr float kFrameMargin = 1.1f;
// focus(): the sphere's diameter is a third of the view's height.
constexpr float kFocusFraction = 1.0f / 3.0f;

const glm::vec3 kAxisX(1.0f, 0.0f, 0.0f);
const glm::vec3 kAxisY(0.0f, 1.0f, 0.0f);
const glm::vec3 kAxisZ(0.0f, 0.0f, 1.0f);

float safeWidth(const Viewport& v) { return float(std::max(v.width, 1)); }
float safeHeight(const Viewport& v) { return float(std::max(v.height, 1)); }
float safeAspect(const Viewport& v) { return safeWidth(v) / safeHeight(v); }

// The one place where screen space (device pixels, top-left origin, y down) meets OpenGL's normalised device
// coordinates (bottom-left, y up) and window depth: windowMatrix maps NDC to screen, screenToNdc undoes it.
glm::mat4 windowMatrix(const Viewport& v)
{
    const float w = safeWidth(v), h = safeHeight(v);
    glm::mat4 m(1.0f);
    m[0][0] = 0.5f * w;
    m[1][1] = -0.5f * h;  // the y flip
    m[2][2] = 0.5f;
    m[3] = glm::vec4(0.5f * w, 0.5f * h, 0.5f, 1.0f);
    return m;
}

glm::vec2 screenToNdc(const glm::vec2& pixel, const Viewport& v)
{
    return {2.0f * pixel.x / safeWidth(v) - 1.0f, 1.0f - 2.0f * pixel.y / safeHeight(v)};
}

// Yaw about world +y and pitch about the camera's x axis of a camera-to-world rotation, such that
// orientation = angleAxis(yaw, y) * angleAxis(pitch, x) when it has no roll. Positive pitch puts the eye
// below the target.
void yawPitch(const glm::quat& q, float& yaw, float& pitch)
{
    const glm::vec3 back = q * kAxisZ;
    pitch = -std::asin(std::clamp(back.y, -1.0f, 1.0f));
    if (std::abs(back.y) < 0.999f) {
        yaw = std::atan2(back.x, back.z);
    } else {
        // Looking (almost) straight down or up: the horizontal direction is in the right vector.
        const glm::vec3 right = q * kAxisX;
        yaw = std::atan2(-right.z, right.x);
    }
}

glm::quat fromYawPitch(float yaw, float pitch)
{
    return glm::normalize(glm::angleAxis(yaw, kAxisY) * glm::angleAxis(pitch, kAxisX));
}

// A point on the virtual trackball for a drag position, in camera space: a sphere of radius 1 (half the smaller
// viewport side) that blends into a hyperbolic sheet outside (Holroyd), so drags beyond it keep turning
// smoothly instead of jumping.
glm::vec3 trackballPoint(const glm::vec2& pixel, const Viewport& v)
{
    const glm::vec2 ndc = screenToNdc(pixel, v);
    const float w = safeWidth(v), h = safeHeight(v), s = std::min(w, h);
    const glm::vec2 p(ndc.x * w / s, ndc.y * h / s);
    const float r2 = glm::dot(p, p);
    const float z = r2 <= 0.5f ? std::sqrt(1.0f - r2) : 0.5f / std::sqrt(r2);
    return glm::normalize(glm::vec3(p, z));
}

}  // namespace

Camera::Camera() = default;

float Camera::minimumDistance() const { return kMinDistanceFraction * m_sceneSize; }

glm::vec3 Camera::eye() const { return m_target + m_orientation * (kAxisZ * m_distance); }

void Camera::frame(const glm::vec3& boundsMin, const glm::vec3& boundsMax)
{
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(boundsMin[i]) || !std::isfinite(boundsMax[i]) || boundsMin[i] > boundsMax[i])
            return;
    }
    const glm::vec3 centre = 0.5f * (boundsMin + boundsMax);
    float radius = 0.5f * glm::length(boundsMax - boundsMin);
    if (!(radius > 0.0f)) {
        const float magnitude = std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)});
        radius = std::max(1e-3f * magnitude, 1e-6f);
    }
    m_sceneCentre = centre;
    m_sceneSize = radius;
    m_target = centre;
    // The sphere's silhouette is a cone of half-angle asin(r / d) around the view axis.
    m_distance = kFrameMargin * radius / std::sin(0.5f * m_fovY);
}

void Camera::focus(const glm::vec3& point, float radius)
{
    const float r = radius > 0.0f ? radius : 0.05f * m_sceneSize;
    m_target = point;
    m_distance = std::max(r / (kFocusFraction * std::tan(0.5f * m_fovY)), minimumDistance());
}

void Camera::setPreset(ViewPreset preset)
{
    float yaw = 0.0f, pitch = 0.0f;
    switch (preset) {
        case ViewPreset::Front: break;
        case ViewPreset::Back: yaw = kPi; break;
        case ViewPreset::Left: yaw = kHalfPi; break;
        case ViewPreset::Right: yaw = -kHalfPi; break;
        case ViewPreset::Top: pitch = -kHalfPi; break;
        case ViewPreset::Bottom: pitch = kHalfPi; break;
    }
    m_orientation = fromYawPitch(yaw, pitch);
}

void Camera::lookAlong(const glm::vec3& direction, const glm::vec3& up)
{
    const float length = glm::length(direction);
    if (!(length > 0.0f) || !std::isfinite(length))
        return;
    const glm::vec3 z = -direction / length;  // the camera looks down its own -z
    const glm::vec3 y0 = up - glm::dot(up, z) * z;
    const float upLength = glm::length(y0);
    if (!(upLength > 1e-6f * glm::length(up)) || !std::isfinite(upLength))
        return;
    const glm::vec3 y = y0 / upLength;
    const glm::vec3 x = glm::cross(y, z);
    m_orientation = glm::normalize(glm::quat_cast(glm::mat3(x, y, z)));
}

void Camera::orbit(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport)
{
    if (m_navigation == NavigationStyle::Turntable) {
        // Grab-the-model feel: dragging right turns the model's front to the right (the eye goes left), dragging
        // down tips its top towards the viewer (the eye goes up).
        const float radiansPerPixel = kPi / safeHeight(viewport);
        float yaw = 0.0f, pitch = 0.0f;
        yawPitch(m_orientation, yaw, pitch);
        yaw -= (to.x - from.x) * radiansPerPixel;
        const float wanted = pitch - (to.y - from.y) * radiansPerPixel;
        // Clamp only what the drag adds, so a Top or Bottom preset on the pole is not knocked off it.
        pitch = std::clamp(wanted, std::min(pitch, -kPitchLimit), std::max(pitch, kPitchLimit));
        yaw = std::remainder(yaw, 2.0f * kPi);
        m_orientation = fromYawPitch(yaw, pitch);
        return;
    }
    const glm::vec3 a = trackballPoint(from, viewport);
    const glm::vec3 b = trackballPoint(to, viewport);
    const glm::vec3 axis = glm::cross(a, b);
    const float sine = glm::length(axis);
    if (!(sine > 1e-7f))
        return;
    const float angle = std::atan2(sine, glm::dot(a, b));
    // The model turns by `angle` about `axis` in camera space, so the camera turns the other way.
    const glm::quat turn = glm::angleAxis(angle, axis / sine);
    m_orientation = glm::normalize(m_orientation * glm::conjugate(turn));
}

void Camera::pan(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport)
{
    // The grabbed point sits at the target's depth, where both projections show half-extents
    // (halfHeight * aspect, halfHeight); moving the camera parallel to the screen keeps that depth.
    const float halfHeight = m_distance * std::tan(0.5f * m_fovY);
    const glm::vec2 ndcShift = screenToNdc(to, viewport) - screenToNdc(from, viewport);
    const glm::vec3 shift =
        m_orientation * glm::vec3(ndcShift.x * halfHeight * safeAspect(viewport), ndcShift.y * halfHeight, 0.0f);
    m_target -= shift;
}

void Camera::zoom(float steps, const glm::vec2& cursor, const Viewport& viewport)
{
    if (!std::isfinite(steps))
        return;
    const float oldDistance = m_distance;
    const float newDistance =
        std::clamp(oldDistance * std::pow(kZoomPerStep, steps), minimumDistance(), kMaxDistanceFraction * m_sceneSize);
    if (newDistance == oldDistance)
        return;
    // The point under the cursor at the target's depth, relative to the target. Scaling the distance scales the
    // visible extent at the target's depth alike (perspective: the frustum; orthographic: the view height), so
    // moving the target by (1 - new/old) of that offset keeps the point under the cursor.
    const float halfHeight = oldDistance * std::tan(0.5f * m_fovY);
    const glm::vec2 ndc = screenToNdc(cursor, viewport);
    const glm::vec3 offset =
        m_orientation * glm::vec3(ndc.x * halfHeight * safeAspect(viewport), ndc.y * halfHeight, 0.0f);
    m_target += offset * (1.0f - newDistance / oldDistance);
    m_distance = newDistance;
}

glm::mat4 Camera::viewMatrix() const
{
    const glm::quat toCamera = glm::conjugate(m_orientation);
    glm::mat4 view = glm::mat4_cast(toCamera);
    view[3] = glm::vec4(-(toCamera * eye()), 1.0f);
    return view;
}

// Depth precision of a 24-bit perspective depth buffer depends on far/near, so the planes hug what can be seen:
// the framed sphere (centre and radius r from frame(), which stay when the target is panned or focused away) and
// the target, with 2 % of r to spare. Inside the sphere the near plane would reach the eye; it stops at 1/100 of
// the distance to the target instead, which still shows everything from just in front of the target to the back
// of the scene. One depth step at view depth z is about z^2 / near / 2^24. Framed (distance 3.66 r): near 2.6 r,
// far 4.7 r, a step of 3e-7 r at the target. Zoomed in to the minimum distance (1e-2 r): near 1e-4 r, far 2 r,
// a step of 6e-8 r at the target. Every quantity is relative to r, so a 2 cm and a 2 m model get the same
// precision (a few nanometres and a few tenths of a micrometre). Orthographic depth is linear, so it simply
// takes the whole range, behind the eye included.
float Camera::nearPlane() const
{
    const glm::vec3 forward = m_orientation * -kAxisZ;
    const float centreDepth = glm::dot(m_sceneCentre - eye(), forward);
    const float lo = std::min(centreDepth - m_sceneSize, m_distance) - 0.02f * m_sceneSize;
    if (m_projection == Projection::Orthographic)
        return lo;
    return std::max(lo, 0.01f * m_distance);
}

float Camera::farPlane() const
{
    const glm::vec3 forward = m_orientation * -kAxisZ;
    const float centreDepth = glm::dot(m_sceneCentre - eye(), forward);
    return std::max(centreDepth + m_sceneSize, m_distance) + 0.02f * m_sceneSize;
}

glm::mat4 Camera::projectionMatrix(const Viewport& viewport) const
{
    const float aspect = safeAspect(viewport);
    const float nearZ = nearPlane(), farZ = farPlane();
    if (m_projection == Projection::Perspective)
        return glm::perspectiveRH_NO(m_fovY, aspect, nearZ, farZ);
    const float halfHeight = m_distance * std::tan(0.5f * m_fovY);
    const float halfWidth = halfHeight * aspect;
    return glm::orthoRH_NO(-halfWidth, halfWidth, -halfHeight, halfHeight, nearZ, farZ);
}

glm::mat4 Camera::screenMatrix(const Viewport& viewport) const
{
    return windowMatrix(viewport) * projectionMatrix(viewport) * viewMatrix();
}

glm::vec3 Camera::worldToScreen(const glm::vec3& world, const Viewport& viewport, bool* visible) const
{
    const glm::vec4 s = screenMatrix(viewport) * glm::vec4(world, 1.0f);
    if (visible)
        *visible = s.w > 0.0f && s.z >= 0.0f && s.z <= s.w;
    const float w = std::abs(s.w) > 1e-30f ? s.w : 1e-30f;
    return glm::vec3(s) / w;
}

Ray Camera::screenRay(const glm::vec2& pixel, const Viewport& viewport) const
{
    const glm::vec2 ndc = screenToNdc(pixel, viewport);
    const float tanHalf = std::tan(0.5f * m_fovY);
    const float aspect = safeAspect(viewport);
    const glm::vec3 forward = m_orientation * -kAxisZ;
    Ray ray;
    if (m_projection == Projection::Perspective) {
        ray.origin = eye();
        ray.direction = glm::normalize(m_orientation * glm::vec3(ndc.x * tanHalf * aspect, ndc.y * tanHalf, -1.0f));
    } else {
        const float halfHeight = m_distance * tanHalf;
        ray.origin = eye() + m_orientation * glm::vec3(ndc.x * halfHeight * aspect, ndc.y * halfHeight, 0.0f) +
                     forward * nearPlane();
        ray.direction = forward;
    }
    return ray;
}

float Camera::pixelSizeAtTarget(const Viewport& viewport) const
{
    return 2.0f * m_distance * std::tan(0.5f * m_fovY) / safeHeight(viewport);
}

}  // namespace fdp::render
