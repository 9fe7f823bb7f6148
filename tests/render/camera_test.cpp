// Tests of the orbit camera: world <-> screen in both projections, presets, navigation (pan, zoom, orbit), framing
// and the clip planes. Expected values come from the geometry of the situation, not from the camera's own code.

#include "render/camera.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

const Viewport kView{800, 600, 1.0f};

std::string projectionName(Projection p) { return p == Projection::Perspective ? "Perspective" : "Orthographic"; }

glm::vec3 forwardOf(const Camera& c) { return c.orientation() * glm::vec3(0.0f, 0.0f, -1.0f); }
glm::vec3 rightOf(const Camera& c) { return c.orientation() * glm::vec3(1.0f, 0.0f, 0.0f); }
glm::vec3 upOf(const Camera& c) { return c.orientation() * glm::vec3(0.0f, 1.0f, 0.0f); }

glm::vec2 screen(const Camera& c, const glm::vec3& p, const Viewport& v = kView)
{
    return glm::vec2(c.worldToScreen(p, v));
}

// Where the ray through `pixel` meets the plane through the target facing the camera: the point "under the
// cursor at the target's depth".
glm::vec3 underCursorAtTargetDepth(const Camera& c, const glm::vec2& pixel, const Viewport& v = kView)
{
    const Ray ray = c.screenRay(pixel, v);
    const glm::vec3 n = forwardOf(c);
    const float t = glm::dot(c.target() - ray.origin, n) / glm::dot(ray.direction, n);
    return ray.origin + t * ray.direction;
}

float distanceToRay(const glm::vec3& p, const Ray& ray)
{
    const glm::vec3 d = p - ray.origin;
    return glm::length(d - glm::dot(d, ray.direction) * ray.direction);
}

// A head-sized box (2 cm or 2 m across, off the origin) framed from an oblique direction.
Camera obliqueCamera(Projection projection, float scale = 0.2f)
{
    Camera c;
    c.setProjection(projection);
    c.frame(glm::vec3(-0.4f, -0.5f, -0.45f) * scale + glm::vec3(0.1f, 1.6f, 0.0f) * scale,
            glm::vec3(0.4f, 0.5f, 0.45f) * scale + glm::vec3(0.1f, 1.6f, 0.0f) * scale);
    c.orbit({400.0f, 300.0f}, {470.0f, 250.0f}, kView);
    return c;
}

class CameraProjection : public ::testing::TestWithParam<Projection> {};

INSTANTIATE_TEST_SUITE_P(Both, CameraProjection, ::testing::Values(Projection::Perspective, Projection::Orthographic),
                         [](const auto& info) { return projectionName(info.param); });

// ---------------------------------------------------------------------------------------------------------------
// World <-> screen

TEST_P(CameraProjection, WorldToScreenAndScreenRayAreInverse)
{
    const Camera c = obliqueCamera(GetParam());
    const float size = c.sceneSize();
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.55f, 0.55f);  // inside the framed sphere
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 p = c.sceneCentre() + size * glm::vec3(u(rng), u(rng), u(rng));
        bool visible = false;
        const glm::vec3 s = c.worldToScreen(p, kView, &visible);
        ASSERT_TRUE(visible);
        EXPECT_GE(s.z, 0.0f);
        EXPECT_LE(s.z, 1.0f);
        const Ray ray = c.screenRay(glm::vec2(s), kView);
        EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-5f);
        EXPECT_LT(distanceToRay(p, ray), 1e-5f * size) << "point " << i;
    }
    // And the other way: points along the rays through pixels all over the viewport land on those pixels.
    for (const glm::vec2 pixel : {glm::vec2(0.5f, 0.5f), glm::vec2(799.5f, 0.5f), glm::vec2(0.5f, 599.5f),
                                  glm::vec2(400.0f, 300.0f), glm::vec2(123.25f, 456.75f)}) {
        const Ray ray = c.screenRay(pixel, kView);
        for (const float along : {0.9f, 1.0f, 1.2f}) {
            const glm::vec3 p = underCursorAtTargetDepth(c, pixel) + (along - 1.0f) * size * ray.direction;
            const glm::vec2 back = screen(c, p);
            EXPECT_NEAR(back.x, pixel.x, 2e-3f);
            EXPECT_NEAR(back.y, pixel.y, 2e-3f);
        }
    }
}

TEST_P(CameraProjection, TargetProjectsToTheViewportCentre)
{
    Camera c = obliqueCamera(GetParam());
    for (int step = 0; step < 3; ++step) {
        const glm::vec2 s = screen(c, c.target());
        EXPECT_NEAR(s.x, 400.0f, 1e-3f);
        EXPECT_NEAR(s.y, 300.0f, 1e-3f);
        c.pan({100.0f, 100.0f}, {160.0f, 80.0f}, kView);
        c.setNavigationStyle(step == 1 ? NavigationStyle::Trackball : NavigationStyle::Turntable);
        c.orbit({300.0f, 300.0f}, {340.0f, 360.0f}, kView);
    }
    // Odd sizes: the centre is (width / 2, height / 2) in continuous pixel coordinates.
    const Viewport odd{301, 199, 1.0f};
    const glm::vec2 s = screen(c, c.target(), odd);
    EXPECT_NEAR(s.x, 150.5f, 1e-3f);
    EXPECT_NEAR(s.y, 99.5f, 1e-3f);
}

TEST_P(CameraProjection, ScreenYGrowsDownwards)
{
    Camera c;
    c.setProjection(GetParam());
    c.setPreset(ViewPreset::Front);
    const glm::vec2 centre = screen(c, c.target());
    const glm::vec2 above = screen(c, c.target() + glm::vec3(0.0f, 0.1f, 0.0f));
    EXPECT_LT(above.y, centre.y - 1.0f);
    EXPECT_NEAR(above.x, centre.x, 1e-3f);
}

TEST_P(CameraProjection, VisibilityFollowsTheClipVolume)
{
    const Camera c = obliqueCamera(GetParam());
    const glm::vec3 f = forwardOf(c);
    bool visible = false;
    c.worldToScreen(c.target(), kView, &visible);
    EXPECT_TRUE(visible);
    c.worldToScreen(c.target() + f * (c.farPlane() - c.distance() + 0.01f * c.sceneSize()), kView, &visible);
    EXPECT_FALSE(visible) << "beyond the far plane";
    c.worldToScreen(c.eye() + f * (c.nearPlane() - 0.01f * c.sceneSize()), kView, &visible);
    EXPECT_FALSE(visible) << "in front of the near plane";
    c.worldToScreen(c.eye() - f * (c.farPlane() + c.sceneSize()), kView, &visible);
    EXPECT_FALSE(visible) << "far behind the camera";
}

TEST_P(CameraProjection, PixelSizeAtTargetIsOnePixel)
{
    const Camera c = obliqueCamera(GetParam());
    const float size = c.pixelSizeAtTarget(kView);
    const glm::vec2 a = screen(c, c.target());
    const glm::vec2 b = screen(c, c.target() + 50.0f * size * rightOf(c));
    const glm::vec2 d = screen(c, c.target() + 50.0f * size * upOf(c));
    EXPECT_NEAR(b.x - a.x, 50.0f, 1e-2f);
    EXPECT_NEAR(b.y - a.y, 0.0f, 1e-2f);
    EXPECT_NEAR(d.y - a.y, -50.0f, 1e-2f);
}

TEST(Camera, OrthographicKeepsTheApparentSizeAtTheTarget)
{
    Camera c = obliqueCamera(Projection::Perspective);
    const glm::vec3 p = c.target() + 0.3f * c.sceneSize() * (rightOf(c) - upOf(c));
    const glm::vec2 perspective = screen(c, p);
    c.setProjection(Projection::Orthographic);
    const glm::vec2 orthographic = screen(c, p);
    EXPECT_NEAR(perspective.x, orthographic.x, 1e-2f);
    EXPECT_NEAR(perspective.y, orthographic.y, 1e-2f);
}

TEST(Camera, OrthographicRaysAreParallelAndPerspectiveRaysStartAtTheEye)
{
    Camera c = obliqueCamera(Projection::Orthographic);
    const Ray a = c.screenRay({10.0f, 20.0f}, kView), b = c.screenRay({700.0f, 500.0f}, kView);
    EXPECT_NEAR(glm::dot(a.direction, b.direction), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(a.direction, forwardOf(c)), 1.0f, 1e-6f);
    c.setProjection(Projection::Perspective);
    const Ray p = c.screenRay({10.0f, 20.0f}, kView);
    EXPECT_LT(glm::length(p.origin - c.eye()), 1e-6f);
    EXPECT_LT(glm::dot(p.direction, forwardOf(c)), 0.99f);
}

// ---------------------------------------------------------------------------------------------------------------
// Presets

struct PresetCase {
    std::string name;
    ViewPreset preset;
    glm::vec3 eyeSide;      // where the eye sits, seen from the target
    glm::vec3 screenRight;  // the world axis that points to the right of the screen
    glm::vec3 screenUp;     // the world axis that points to the top of the screen
};

class CameraPreset : public ::testing::TestWithParam<PresetCase> {};

INSTANTIATE_TEST_SUITE_P(All, CameraPreset,
                         ::testing::Values(PresetCase{"Front", ViewPreset::Front, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
                                           PresetCase{"Back", ViewPreset::Back, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                                           PresetCase{"Left", ViewPreset::Left, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
                                           PresetCase{"Right", ViewPreset::Right, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                           PresetCase{"Top", ViewPreset::Top, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
                                           PresetCase{"Bottom", ViewPreset::Bottom, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}}),
                         [](const auto& info) { return info.param.name; });

TEST_P(CameraPreset, LooksFromTheDocumentedSide)
{
    const PresetCase& row = GetParam();
    Camera c;
    c.frame(glm::vec3(-0.08f, -0.1f, -0.09f), glm::vec3(0.08f, 0.12f, 0.1f));
    c.setPreset(row.preset);
    const glm::vec3 toEye = glm::normalize(c.eye() - c.target());
    EXPECT_NEAR(glm::dot(toEye, row.eyeSide), 1.0f, 1e-6f);
    EXPECT_NEAR(c.distance(), glm::length(c.eye() - c.target()), 1e-5f * c.distance());

    // Measured on the screen, not read off the orientation.
    const float step = 0.01f;
    const glm::vec2 centre = screen(c, c.target());
    const glm::vec2 right = screen(c, c.target() + step * row.screenRight) - centre;
    const glm::vec2 up = screen(c, c.target() + step * row.screenUp) - centre;
    EXPECT_GT(right.x, 10.0f);
    EXPECT_NEAR(right.y, 0.0f, 1e-3f);
    EXPECT_LT(up.y, -10.0f) << "screen y grows downwards";
    EXPECT_NEAR(up.x, 0.0f, 1e-3f);
}

TEST(Camera, FrontViewShowsTheFacesLeftEyeOnTheImagesRight)
{
    // MPEG-4 neutral face: looking along +z, its left eye at +x. Like a photograph of a person facing you.
    Camera c;
    c.frame(glm::vec3(-0.08f, -0.12f, -0.1f), glm::vec3(0.08f, 0.12f, 0.1f));
    c.setPreset(ViewPreset::Front);
    const glm::vec3 leftEye(0.032f, 0.035f, 0.07f), rightEye(-0.032f, 0.035f, 0.07f), mouth(0.0f, -0.04f, 0.08f);
    const glm::vec2 l = screen(c, leftEye), r = screen(c, rightEye), m = screen(c, mouth);
    EXPECT_GT(l.x, 400.0f);
    EXPECT_LT(r.x, 400.0f);
    EXPECT_LT(l.y, m.y) << "eyes above the mouth";

    // Left shows the face's left side: the nose points to the left of the screen, the back of the head right.
    c.setPreset(ViewPreset::Left);
    EXPECT_LT(screen(c, glm::vec3(0.0f, 0.0f, 0.1f)).x, 400.0f);
    EXPECT_GT(screen(c, glm::vec3(0.0f, 0.0f, -0.1f)).x, 400.0f);
    // Top: the face at the bottom of the screen.
    c.setPreset(ViewPreset::Top);
    EXPECT_GT(screen(c, glm::vec3(0.0f, 0.0f, 0.1f)).y, 300.0f);
}

TEST(Camera, PresetsKeepTargetAndDistance)
{
    Camera c = obliqueCamera(Projection::Perspective);
    c.pan({10.0f, 10.0f}, {50.0f, 30.0f}, kView);
    const glm::vec3 target = c.target();
    const float distance = c.distance();
    c.setPreset(ViewPreset::Right);
    EXPECT_EQ(c.target(), target);
    EXPECT_EQ(c.distance(), distance);
}

// ---------------------------------------------------------------------------------------------------------------
// Navigation

TEST_P(CameraProjection, PanKeepsTheGrabbedPointUnderTheCursor)
{
    for (const float scale : {0.02f, 2.0f}) {
        Camera c = obliqueCamera(GetParam(), scale);
        const glm::quat orientation = c.orientation();
        const float distance = c.distance();
        glm::vec2 from(250.0f, 420.0f);
        for (const glm::vec2 to : {glm::vec2(380.0f, 260.0f), glm::vec2(20.0f, 590.0f), glm::vec2(700.0f, 10.0f)}) {
            const glm::vec3 grabbed = underCursorAtTargetDepth(c, from);
            c.pan(from, to, kView);
            const glm::vec2 now = screen(c, grabbed);
            EXPECT_NEAR(now.x, to.x, 1e-2f) << "scale " << scale;
            EXPECT_NEAR(now.y, to.y, 1e-2f) << "scale " << scale;
            from = to;
        }
        EXPECT_EQ(c.orientation(), orientation);
        EXPECT_EQ(c.distance(), distance);
    }
}

TEST_P(CameraProjection, ZoomKeepsThePointUnderTheCursor)
{
    for (const float scale : {0.02f, 2.0f}) {
        Camera c = obliqueCamera(GetParam(), scale);
        for (const auto& [steps, cursor] : std::vector<std::pair<float, glm::vec2>>{
                 {3.0f, {620.0f, 140.0f}}, {-2.0f, {100.0f, 500.0f}}, {0.5f, {400.0f, 300.0f}}, {7.0f, {5.0f, 5.0f}}}) {
            const glm::vec3 fixed = underCursorAtTargetDepth(c, cursor);
            const float before = c.distance();
            c.zoom(steps, cursor, kView);
            EXPECT_NEAR(c.distance(), before * std::pow(0.8f, steps), 1e-4f * before);
            const glm::vec2 now = screen(c, fixed);
            EXPECT_NEAR(now.x, cursor.x, 2e-2f) << "scale " << scale << " steps " << steps;
            EXPECT_NEAR(now.y, cursor.y, 2e-2f) << "scale " << scale << " steps " << steps;
        }
    }
}

TEST_P(CameraProjection, ZoomComesVeryCloseButNeverThroughTheTarget)
{
    for (const float scale : {0.02f, 2.0f}) {
        Camera c = obliqueCamera(GetParam(), scale);
        // A "lip vertex" on the box's front, under the cursor; zoom at it until the zoom stops.
        const glm::vec2 cursor(430.0f, 330.0f);
        const glm::vec3 lip = underCursorAtTargetDepth(c, cursor);
        for (int i = 0; i < 200; ++i)
            c.zoom(1.0f, cursor, kView);
        EXPECT_FLOAT_EQ(c.distance(), c.minimumDistance());
        EXPECT_GT(c.minimumDistance(), 0.0f);
        EXPECT_LE(c.minimumDistance(), 0.01f * c.sceneSize());
        EXPECT_GT(glm::dot(c.target() - c.eye(), forwardOf(c)), 0.0f) << "the target stays in front";
        const glm::vec2 now = screen(c, lip);
        EXPECT_NEAR(now.x, cursor.x, 0.1f);
        EXPECT_NEAR(now.y, cursor.y, 0.1f);
        bool visible = false;
        c.worldToScreen(c.target(), kView, &visible);
        EXPECT_TRUE(visible);
        // The scene behind the target is still inside the clip volume, and so is what lies between the eye and
        // the target, down to a twentieth of the way.
        c.worldToScreen(c.target() + forwardOf(c) * c.sceneSize(), kView, &visible);
        EXPECT_TRUE(visible);
        c.worldToScreen(c.eye() + forwardOf(c) * (0.05f * c.distance()), kView, &visible);
        EXPECT_TRUE(visible);
        const float stopped = c.distance();
        c.zoom(5.0f, cursor, kView);
        EXPECT_EQ(c.distance(), stopped);
    }
}

TEST(Camera, TurntableKeepsWorldUpUprightOnTheScreen)
{
    Camera c = obliqueCamera(Projection::Perspective);
    c.setNavigationStyle(NavigationStyle::Turntable);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> x(0.0f, 800.0f), y(0.0f, 600.0f);
    for (int i = 0; i < 100; ++i) {
        c.orbit({x(rng), y(rng)}, {x(rng), y(rng)}, kView);
        // A vertical line through the target stays vertical on the screen, pointing up: no roll.
        const glm::vec2 base = screen(c, c.target());
        const glm::vec2 top = screen(c, c.target() + glm::vec3(0.0f, 0.05f * c.sceneSize(), 0.0f));
        EXPECT_NEAR(top.x, base.x, 1e-2f) << "drag " << i;
        EXPECT_LT(top.y, base.y) << "drag " << i;
        EXPECT_NEAR(glm::dot(rightOf(c), glm::vec3(0.0f, 1.0f, 0.0f)), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(c.eye() - c.target()), c.distance(), 1e-4f * c.distance());
    }
}

TEST(Camera, TurntableDirections)
{
    Camera c;
    c.setPreset(ViewPreset::Front);
    // Dragging right turns the model's front to the right: the eye moves towards -x.
    c.orbit({400.0f, 300.0f}, {450.0f, 300.0f}, kView);
    EXPECT_LT(c.eye().x, 0.0f);
    // Dragging down shows more of the top: the eye rises.
    c.setPreset(ViewPreset::Front);
    c.orbit({400.0f, 300.0f}, {400.0f, 350.0f}, kView);
    EXPECT_GT(c.eye().y, 0.0f);
    // Half a turn per viewport height.
    c.setPreset(ViewPreset::Front);
    c.orbit({400.0f, 300.0f}, {400.0f - 300.0f, 300.0f}, kView);
    EXPECT_NEAR(glm::dot(glm::normalize(c.eye() - c.target()), glm::vec3(1.0f, 0.0f, 0.0f)), 1.0f, 1e-5f);
}

TEST(Camera, TurntableStopsShortOfThePoles)
{
    Camera c;
    c.setPreset(ViewPreset::Front);
    c.orbit({400.0f, 0.0f}, {400.0f, 6000.0f}, kView);  // ten half turns down
    const glm::vec3 toEye = glm::normalize(c.eye() - c.target());
    EXPECT_GT(toEye.y, std::cos(glm::radians(1.0f)));
    EXPECT_LT(toEye.y, 1.0f);
    EXPECT_GT(upOf(c).y, 0.0f) << "not flipped over";
    EXPECT_LT(upOf(c).z, 0.0f) << "the face at the bottom, as in Top";
    c.orbit({400.0f, 6000.0f}, {400.0f, 0.0f}, kView);
    EXPECT_LT(glm::normalize(c.eye() - c.target()).y, -std::cos(glm::radians(1.0f)));

    // A preset on the pole stays on it under a sideways drag (the view spins about the vertical).
    c.setPreset(ViewPreset::Top);
    c.orbit({400.0f, 300.0f}, {500.0f, 300.0f}, kView);
    EXPECT_NEAR(glm::normalize(c.eye() - c.target()).y, 1.0f, 1e-6f);
}

TEST(Camera, TurntableRemovesTrackballRoll)
{
    Camera c;
    c.setNavigationStyle(NavigationStyle::Trackball);
    c.orbit({700.0f, 300.0f}, {700.0f, 500.0f}, kView);  // at the side of the ball: mostly roll
    EXPECT_GT(std::abs(rightOf(c).y), 0.1f);
    c.setNavigationStyle(NavigationStyle::Turntable);
    c.orbit({400.0f, 300.0f}, {401.0f, 300.0f}, kView);
    EXPECT_NEAR(rightOf(c).y, 0.0f, 1e-5f);
}

TEST(Camera, TrackballIsAVirtualSphere)
{
    Camera c = obliqueCamera(Projection::Perspective);
    c.setNavigationStyle(NavigationStyle::Trackball);
    const glm::quat start = c.orientation();
    const glm::vec3 target = c.target();
    // There and back again restores the orientation.
    c.orbit({380.0f, 280.0f}, {520.0f, 180.0f}, kView);
    EXPECT_GT(std::abs(glm::dot(c.orientation(), start)), 0.0f);
    EXPECT_LT(std::abs(glm::dot(c.orientation(), start)), 0.999f);
    c.orbit({520.0f, 180.0f}, {380.0f, 280.0f}, kView);
    EXPECT_NEAR(std::abs(glm::dot(c.orientation(), start)), 1.0f, 1e-6f);
    EXPECT_EQ(c.target(), target);

    // A horizontal drag through the centre turns about the screen's vertical axis.
    const glm::vec3 up = upOf(c);
    c.orbit({350.0f, 300.0f}, {450.0f, 300.0f}, kView);
    EXPECT_NEAR(glm::dot(upOf(c), up), 1.0f, 1e-5f);

    // The same grab-the-model directions as the turntable: right turns the front to the right (the eye goes to
    // -x), down tips the top towards the viewer (the eye rises).
    c.setPreset(ViewPreset::Front);
    c.orbit({400.0f, 300.0f}, {420.0f, 300.0f}, kView);
    EXPECT_LT(c.eye().x - c.target().x, 0.0f);
    c.setPreset(ViewPreset::Front);
    c.orbit({400.0f, 300.0f}, {400.0f, 320.0f}, kView);
    EXPECT_GT(c.eye().y - c.target().y, 0.0f);

    // Not clamped: a long vertical drag carries the eye over the pole.
    c.setPreset(ViewPreset::Front);
    for (int i = 0; i < 6; ++i)
        c.orbit({400.0f, 250.0f}, {400.0f, 350.0f}, kView);
    EXPECT_LT(upOf(c).y, 0.0f);
    EXPECT_NEAR(glm::length(c.eye() - c.target()), c.distance(), 1e-4f * c.distance());
}

// ---------------------------------------------------------------------------------------------------------------
// Framing and clip planes

// The fraction of the view's height the box's projected corners span, and whether all of them are visible.
float heightFraction(const Camera& c, const glm::vec3& lo, const glm::vec3& hi, bool* allVisible)
{
    float top = 1e30f, bottom = -1e30f;
    *allVisible = true;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
        bool visible = false;
        const glm::vec3 s = c.worldToScreen(p, kView, &visible);
        *allVisible = *allVisible && visible && s.x >= 0.0f && s.x <= 800.0f && s.y >= 0.0f && s.y <= 600.0f;
        top = std::min(top, s.y);
        bottom = std::max(bottom, s.y);
    }
    return (bottom - top) / 600.0f;
}

TEST_P(CameraProjection, FrameFillsTheSameFractionOfTheViewAtAnyScale)
{
    const glm::vec3 lo(-0.5f, -0.6f, -0.4f), hi(0.5f, 0.4f, 0.6f), offset(3.0f, -2.0f, 1.0f);
    std::vector<float> fractions;
    for (const float scale : {0.02f, 2.0f}) {
        for (const ViewPreset preset : {ViewPreset::Front, ViewPreset::Left, ViewPreset::Top}) {
            Camera c;
            c.setProjection(GetParam());
            c.setPreset(preset);
            const glm::vec3 a = (lo + offset) * scale, b = (hi + offset) * scale;
            c.frame(a, b);
            EXPECT_NEAR(c.sceneSize(), 0.5f * glm::length(b - a), 1e-6f * scale);
            bool allVisible = false;
            const float fraction = heightFraction(c, a, b, &allVisible);
            EXPECT_TRUE(allVisible) << "scale " << scale;
            EXPECT_GT(fraction, 0.4f);
            EXPECT_LT(fraction, 1.0f);
            if (preset == ViewPreset::Front)
                fractions.push_back(fraction);
        }
    }
    ASSERT_EQ(fractions.size(), 2u);
    EXPECT_NEAR(fractions[0], fractions[1], 1e-4f);
}

TEST_P(CameraProjection, NearAndFarBracketTheFramedBox)
{
    for (const float scale : {0.02f, 2.0f}) {
        const glm::vec3 lo = glm::vec3(-0.08f, -0.12f, -0.1f) * (scale / 0.2f);
        const glm::vec3 hi = glm::vec3(0.08f, 0.12f, 0.1f) * (scale / 0.2f);
        Camera c;
        c.setProjection(GetParam());
        c.frame(lo, hi);
        for (int turn = 0; turn < 4; ++turn) {
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
                const float viewDepth = glm::dot(p - c.eye(), forwardOf(c));
                EXPECT_GT(viewDepth, c.nearPlane());
                EXPECT_LT(viewDepth, c.farPlane());
                bool visible = false;
                const glm::vec3 s = c.worldToScreen(p, kView, &visible);
                EXPECT_TRUE(visible);
                EXPECT_GT(s.z, 0.0f);
                EXPECT_LT(s.z, 1.0f);
            }
            if (GetParam() == Projection::Perspective) {
                EXPECT_GT(c.nearPlane(), 0.0f);
                // Tight: the near plane is not far in front of the sphere (precision), the far not far behind.
                EXPECT_GT(c.nearPlane(), c.distance() - 1.1f * c.sceneSize());
            }
            EXPECT_LT(c.farPlane(), c.distance() + 1.1f * c.sceneSize());
            c.orbit({400.0f, 300.0f}, {480.0f, 340.0f}, kView);
        }
    }
}

TEST(Camera, DepthResolvesAtTheTargetForSmallAndLargeModels)
{
    // Two points a ten-thousandth of the model apart in depth, at the target, land on different 24-bit depth
    // values, framed and zoomed all the way in; the same for a 2 cm and a 2 m model.
    for (const float scale : {0.02f, 2.0f}) {
        Camera c;
        c.frame(glm::vec3(-0.5f * scale), glm::vec3(0.5f * scale));
        for (int zoomed = 0; zoomed < 2; ++zoomed) {
            const float step = 1e-4f * c.sceneSize();
            const float a = c.worldToScreen(c.target(), kView).z;
            const float b = c.worldToScreen(c.target() + forwardOf(c) * step, kView).z;
            EXPECT_GT(std::floor(double(b) * 16777215.0) - std::floor(double(a) * 16777215.0), 10.0)
                << "scale " << scale << " zoomed " << zoomed;
            for (int i = 0; i < 100; ++i)
                c.zoom(1.0f, {400.0f, 300.0f}, kView);
        }
    }
}

TEST(Camera, FrameIgnoresAnEmptyBoxAndHandlesAPoint)
{
    Camera c;
    c.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    const float distance = c.distance();
    c.frame(glm::vec3(1.0f), glm::vec3(-1.0f));
    EXPECT_EQ(c.distance(), distance);
    EXPECT_FLOAT_EQ(c.sceneSize(), std::sqrt(3.0f));
    c.frame(glm::vec3(0.0f, 0.0f, NAN), glm::vec3(1.0f));
    EXPECT_EQ(c.distance(), distance);
    c.frame(glm::vec3(2.0f, 3.0f, 4.0f), glm::vec3(2.0f, 3.0f, 4.0f));
    EXPECT_GT(c.sceneSize(), 0.0f);
    EXPECT_EQ(c.target(), glm::vec3(2.0f, 3.0f, 4.0f));
    EXPECT_GT(c.nearPlane(), 0.0f);
    EXPECT_GT(c.farPlane(), c.distance());
}

TEST_P(CameraProjection, FocusFillsAboutAThirdOfTheView)
{
    Camera c = obliqueCamera(GetParam());
    const glm::vec3 point = c.sceneCentre() + 0.3f * c.sceneSize() * glm::vec3(1.0f, -0.5f, 0.2f);
    const float radius = 0.01f * c.sceneSize();
    c.focus(point, radius);
    const glm::vec2 centre = screen(c, point);
    EXPECT_NEAR(centre.x, 400.0f, 1e-2f);
    EXPECT_NEAR(centre.y, 300.0f, 1e-2f);
    const glm::vec2 edge = screen(c, point + radius * upOf(c));
    EXPECT_NEAR((centre.y - edge.y) * 2.0f / 600.0f, 1.0f / 3.0f, 0.01f);
    // Focusing on nothing in particular still comes no closer than the minimum.
    c.focus(point, 0.0f);
    EXPECT_GE(c.distance(), c.minimumDistance());
}

}  // namespace
}  // namespace fdp::render

namespace fdp::render {
namespace {

TEST(CameraLookAlong, LooksAlongTheDirectionWithUpOnTop)
{
    Camera camera;
    camera.frame({-1, -1, -1}, {1, 1, 1});
    // A z-up face looking along -y: the camera looks along +y at it, z is up on screen.
    camera.lookAlong({0, 1, 0}, {0, 0, 1});
    const glm::vec3 eye = camera.eye(), target = camera.target();
    const glm::vec3 along = glm::normalize(target - eye);
    EXPECT_NEAR(along.x, 0.0f, 1e-5f);
    EXPECT_NEAR(along.y, 1.0f, 1e-5f);
    EXPECT_NEAR(along.z, 0.0f, 1e-5f);
    const Viewport vp{400, 300, 1.0f};
    const glm::vec3 above = camera.worldToScreen(target + glm::vec3(0, 0, 0.5f), vp);
    const glm::vec3 centre = camera.worldToScreen(target, vp);
    EXPECT_LT(above.y, centre.y) << "+z is up on the screen";
    const glm::vec3 right = camera.worldToScreen(target + glm::vec3(0.5f, 0, 0), vp);
    EXPECT_GT(right.x, centre.x) << "looking along +y with z up, +x is on the right (right-handed)";
}

TEST(CameraLookAlong, DegenerateInputLeavesTheCamera)
{
    Camera camera;
    const glm::quat before = camera.orientation();
    camera.lookAlong({0, 0, 0}, {0, 1, 0});
    camera.lookAlong({0, 1, 0}, {0, 2, 0});
    EXPECT_EQ(camera.orientation(), before);
}

}  // namespace
}  // namespace fdp::render
