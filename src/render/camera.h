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
// bottom-left convention happens. Coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1) and its
// centre is (i + 0.5, j + 0.5); the viewport centre is (width / 2, height / 2). All speeds are relative to the
// framed model's size, so a 2 cm and a 2 m model feel the same.
//
// Presets (the camera's up vector in brackets): Front from +z (+y), Back from -z (+y), Left from +x (+y), Right
// from -x (+y), Top from +y (-z: the face at the bottom of the screen), Bottom from -y (+z: the face at the top).
// Top and Bottom are where a turntable drag down or up from Front ends. In Front the face's left eye (+x) is on
// the right of the image, as in a photograph of a person facing the camera.
//
// Plain value type; not thread-safe for writes, const members may be called from any thread.
class Camera {
public:
    Camera();

    // Fits the box's bounding sphere in the view's height from the current direction (a window taller than
    // wide may cut its sides), and makes its size the unit of every speed (sceneSize, sceneCentre). An empty
    // box (a min above its max) or a non-finite one leaves the camera unchanged; a single point frames a tiny
    // sphere around it.
    void frame(const glm::vec3& boundsMin, const glm::vec3& boundsMax);
    // Centres on `point` and comes close enough that `radius` fills about a third of the view's height
    // (radius <= 0: a twentieth of sceneSize). Keeps the direction, the projection and sceneSize.
    void focus(const glm::vec3& point, float radius);
    // Sets the viewing direction only; target and distance stay.
    void setPreset(ViewPreset preset);
    // Looks along `direction` with `up` as near the screen's up as it can be (the face frame of a turned or z-up
    // model). Target and distance stay. A zero direction, or an up parallel to it, leaves the camera unchanged.
    void lookAlong(const glm::vec3& direction, const glm::vec3& up);

    // Mouse drags, in device pixels. Turntable: half a turn per viewport height, about world +y and the camera's
    // x axis; it removes any roll a trackball drag left and stops half a degree short of the poles (a preset
    // sitting on a pole stays there). Trackball: a virtual sphere (arcball) of half the smaller viewport side,
    // free in every axis. Both orbit about the target at a constant distance.
    void orbit(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport);
    // Moves target and eye so that the point under `from` at the target's depth ends up under `to`.
    void pan(const glm::vec2& from, const glm::vec2& to, const Viewport& viewport);
    // Wheel steps (positive: closer; 20 % of the distance per step, fractional steps allowed) towards the point
    // under `cursor`: that point, at the target's depth, stays under the cursor. The distance stays within
    // [minimumDistance(), 1e4 * sceneSize], so zooming never passes through the target.
    void zoom(float steps, const glm::vec2& cursor, const Viewport& viewport);

    void setProjection(Projection p) { m_projection = p; }
    Projection projection() const { return m_projection; }
    void setNavigationStyle(NavigationStyle s) { m_navigation = s; }
    NavigationStyle navigationStyle() const { return m_navigation; }

    glm::mat4 viewMatrix() const;
    // OpenGL clip space (NDC z in [-1, 1], right-handed, whatever GLM_FORCE_* says). Orthographic: the view's
    // height is the perspective one's at the target's depth, so toggling keeps the apparent size.
    glm::mat4 projectionMatrix(const Viewport& viewport) const;
    // World to homogeneous screen coordinates: (x * w, y * w, depth * w, w) with x, y device pixels (top-left
    // origin) and depth the window depth (glDepthRange 0..1). The y flip lives here; picking uses it so it
    // needs no conventions of its own. w is the view depth (perspective) or 1 (orthographic).
    glm::mat4 screenMatrix(const Viewport& viewport) const;

    // Device pixel (top-left origin) and window depth in [0, 1] of a world point; `visible` is false when it
    // is behind the camera or outside the near/far range (then x and y mean nothing). Whether the pixel lies
    // inside the viewport is not checked.
    glm::vec3 worldToScreen(const glm::vec3& world, const Viewport& viewport, bool* visible = nullptr) const;
    // The ray through a device pixel position (pass (i + 0.5, j + 0.5) for the centre of pixel (i, j)).
    // Perspective: from the eye. Orthographic: from the near plane, along the view direction.
    Ray screenRay(const glm::vec2& pixel, const Viewport& viewport) const;
    // The world-space size of one device pixel at the target's depth (the same in both projections).
    float pixelSizeAtTarget(const Viewport& viewport) const;

    glm::vec3 target() const { return m_target; }
    glm::vec3 eye() const;
    float distance() const { return m_distance; }
    // The radius of the framed box's bounding sphere, and its centre.
    float sceneSize() const { return m_sceneSize; }
    glm::vec3 sceneCentre() const { return m_sceneCentre; }
    // How close zoom and focus may come to the target: 1/100 of sceneSize.
    float minimumDistance() const;
    glm::quat orientation() const { return m_orientation; }
    float fieldOfViewY() const { return m_fovY; }
    // The clip planes bracket the framed sphere and the target, as tight as they can for depth precision
    // (see camera.cpp). Orthographic: the near plane may lie behind the eye (it is a distance along the view
    // direction and may be negative), so the whole scene stays visible however close one zooms.
    float nearPlane() const;
    float farPlane() const;

private:
    glm::vec3 m_target{0.0f};
    glm::quat m_orientation{1.0f, 0.0f, 0.0f, 0.0f};  // camera-to-world rotation
    float m_distance = 3.0f;
    float m_sceneSize = 1.0f;
    glm::vec3 m_sceneCentre{0.0f};
    float m_fovY = 0.6108652f;  // 35 degrees: close to a portrait lens, little distortion on faces
    Projection m_projection = Projection::Perspective;
    NavigationStyle m_navigation = NavigationStyle::Turntable;
};

}  // namespace fdp::render
