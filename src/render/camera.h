#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace fdp::render {

// The drawable area in device pixels, and how many device pixels one device-independent pixel has (HiDPI).
struct Viewport {
    int width = 1;
    int height = 1;
    float devicePixelRatio = 1.0f;

    float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }
};

enum class Projection { Perspective, Orthographic };
enum class NavigationStyle { Turntable, Trackball };
// The face's front looks along +z (MPEG-4 neutral face: gaze along +z, y up, the face's left is +x), so
// Front looks at the face from +z; Left shows the face's left side (from +x).
enum class ViewPreset { Front, Back, Left, Right, Top, Bottom };

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

// An orbit camera around a target point. Screen coordinates are device pixels with the origin at the top-left
// corner, y down, as mouse events give them; this class is the one place where the flip to OpenGL's
// bottom-left convention happens. All speeds are relative to the framed model's size, so a 2 cm and a 2 m model
// feel the same.
class Camera {
public:
    Camera();

    // Fits the box in view from the current direction, and makes its size the unit of every speed.
    void frame(const glm::vec3& boundsMin, const glm::vec3& boundsMax);
    // Centres on `point` and comes close enough that `radius` fills about a third of the view.
    void focus(const glm::vec3& point, float radius);
    void setPreset(ViewPreset preset);

    // Mouse drags, in device pixels.
    void orbit(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport);
    void pan(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport);
    // Wheel steps (positive: closer) towards the point under `cursor`.
    void zoom(float steps, const glm::vec2& cursor, const Viewport& viewport);

    void setProjection(Projection p) { m_projection = p; }
    Projection projection() const { return m_projection; }
    void setNavigationStyle(NavigationStyle s) { m_navigation = s; }
    NavigationStyle navigationStyle() const { return m_navigation; }

    glm::mat4 viewMatrix() const;
    glm::mat4 projectionMatrix(const Viewport& viewport) const;

    // Device pixel (top-left origin) and window depth in [0, 1] of a world point; `visible` is false when it
    // is behind the camera or outside the near/far range.
    glm::vec3 worldToScreen(const glm::vec3& world, const Viewport& viewport, bool* visible = nullptr) const;
    Ray screenRay(const glm::vec2& pixel, const Viewport& viewport) const;
    // The world-space size of one device pixel at the target's depth.
    float pixelSizeAtTarget(const Viewport& viewport) const;

    glm::vec3 target() const { return m_target; }
    glm::vec3 eye() const;
    float distance() const { return m_distance; }
    float sceneSize() const { return m_sceneSize; }
    glm::quat orientation() const { return m_orientation; }
    float fieldOfViewY() const { return m_fovY; }
    float nearPlane() const;
    float farPlane() const;

private:
    glm::vec3 m_target{0.0f};
    glm::quat m_orientation{1.0f, 0.0f, 0.0f, 0.0f};  // camera-to-world rotation
    float m_distance = 3.0f;
    float m_sceneSize = 1.0f;
    float m_fovY = 0.6108652f;  // 35 degrees: close to a portrait lens, little distortion on faces
    Projection m_projection = Projection::Perspective;
    NavigationStyle m_navigation = NavigationStyle::Turntable;
};

}  // namespace fdp::render
