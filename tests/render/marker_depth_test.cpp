// Markers with depth (marker_depth.h): the sizes and the hover cluster's order as pure functions, then on OSMesa,
// measured in the images (near and far, the limits, orthographic, the cluster) and one baseline for the look.
#include "image_compare.h"
#include "osmesa_fixture.h"
#include "render/marker_depth.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

using namespace fdp::render::test;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
const Viewport kViewport{kWidth, kHeight, 1.0f};

// The box [-1, 1]^3 framed from the front: target at the origin, about 6.3 units away.
Camera framedCamera()
{
    Camera c;
    c.setPreset(ViewPreset::Front);
    c.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    return c;
}

MarkerView viewOf(const Camera& c) { return {c.viewMatrix(), c.projectionMatrix(kViewport), c.distance()}; }

// The point on the ray through a device pixel at view depth `depth`.
glm::vec3 atPixel(const Camera& c, glm::vec2 pixel, float depth)
{
    const Ray ray = c.screenRay(pixel, kViewport);
    const glm::vec3 forward = glm::normalize(c.target() - c.eye());
    if (c.projection() == Projection::Orthographic)
        return c.eye() + forward * depth + (ray.origin - c.eye() - forward * glm::dot(ray.origin - c.eye(), forward));
    return ray.origin + ray.direction * (depth / glm::dot(ray.direction, forward));
}

// ---- The sizes and the cluster, as pure functions ----

TEST(MarkerDepth, ReferenceIsTheDepthOfTheMarkersInTheMiddleOfTheView)
{
    const Camera c = framedCamera();
    const float d = c.distance();
    // One marker at the centre, one in a corner far behind: the centre one decides.
    const std::vector<Marker> markers = {{atPixel(c, {160, 120}, d - 1.0f), MarkerKind::Defined, ""},
                                         {atPixel(c, {10, 10}, d + 3.0f), MarkerKind::Defined, ""}};
    EXPECT_NEAR(markerReferenceDepth(markers, viewOf(c), kViewport), d - 1.0f, 0.1f);
    // The hover ring and the candidate follow the cursor: they never move the reference.
    std::vector<Marker> withHover = markers;
    withHover.push_back({atPixel(c, {161, 120}, d - 3.0f), MarkerKind::Hover, ""});
    withHover.push_back({atPixel(c, {159, 120}, d - 3.0f), MarkerKind::Candidate, ""});
    EXPECT_FLOAT_EQ(markerReferenceDepth(withHover, viewOf(c), kViewport),
                    markerReferenceDepth(markers, viewOf(c), kViewport));
    // Nothing near the middle: the centre of rotation.
    EXPECT_FLOAT_EQ(markerReferenceDepth({}, viewOf(c), kViewport), d);
}

TEST(MarkerDepth, NearMarkersGrowAndFarOnesShrinkWithinTheLimits)
{
    const Camera c = framedCamera();
    const float d = c.distance();
    // Three near the middle, which set the reference; three in the corners, which barely count, to hit the limits.
    const std::vector<Marker> markers = {{atPixel(c, {160, 120}, d), MarkerKind::Defined, ""},
                                         {atPixel(c, {120, 120}, 0.9f * d), MarkerKind::Defined, ""},
                                         {atPixel(c, {200, 120}, 1.15f * d), MarkerKind::Ghost, ""},
                                         {atPixel(c, {10, 10}, 0.2f * d), MarkerKind::Attention, ""},
                                         {atPixel(c, {310, 230}, 5.0f * d), MarkerKind::Defined, ""},
                                         {atPixel(c, {310, 10}, 5.0f * d), MarkerKind::Current, ""}};
    MarkerStyle style;
    const std::vector<MarkerLook> looks = markerLooks(markers, viewOf(c), kViewport, style);
    const float ref = markerReferenceDepth(markers, viewOf(c), kViewport);
    EXPECT_NEAR(looks[0].scale, ref / d, 1e-4f);
    EXPECT_NEAR(ref, d, 0.05f * d);
    EXPECT_NEAR(looks[1].scale, ref / (0.9f * d), 1e-4f);
    EXPECT_NEAR(looks[2].scale, ref / (1.15f * d), 1e-4f);
    EXPECT_GT(looks[1].scale, looks[0].scale);
    EXPECT_LT(looks[2].scale, looks[0].scale);
    EXPECT_FLOAT_EQ(looks[3].scale, style.nearestScale);
    EXPECT_FLOAT_EQ(looks[4].scale, style.farthestScale);
    EXPECT_FLOAT_EQ(looks[5].scale, 1.0f) << "the current point never shrinks";

    style.nearestScale = 1.1f;
    style.farthestScale = 0.9f;
    const std::vector<MarkerLook> tight = markerLooks(markers, viewOf(c), kViewport, style);
    EXPECT_FLOAT_EQ(tight[1].scale, 1.1f);
    EXPECT_FLOAT_EQ(tight[2].scale, 0.9f);
    style.depthScaling = false;
    for (const MarkerLook& l : markerLooks(markers, viewOf(c), kViewport, style))
        EXPECT_FLOAT_EQ(l.scale, 1.0f);

    Camera ortho = c;
    ortho.setProjection(Projection::Orthographic);
    for (const MarkerLook& l : markerLooks(markers, viewOf(ortho), kViewport, MarkerStyle{}))
        EXPECT_FLOAT_EQ(l.scale, 1.0f);
}

TEST(MarkerDepth, TheNearestMarkerUnderTheHoverRingIsInFrontAndTheOthersDimmed)
{
    const Camera c = framedCamera();
    const float d = c.distance();
    struct Row {
        const char* what;
        MarkerKind nearKind;
        glm::vec2 hoverPixel;
        bool front, halo;
        bool farDimmed;
    };
    const Row rows[] = {
        {"ring on the near marker", MarkerKind::Defined, {150, 120}, true, false, true},
        {"ring between them", MarkerKind::Defined, {153, 120}, true, true, true},
        {"ring on the far marker", MarkerKind::Attention, {156, 120}, true, true, true},
        {"the current point in front keeps its look", MarkerKind::Current, {150, 120}, false, false, true},
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(row.what);
        const std::vector<Marker> markers = {{atPixel(c, {156, 120}, d + 0.5f), MarkerKind::Defined, ""},
                                             {atPixel(c, {150, 120}, d - 0.5f), row.nearKind, ""},
                                             {atPixel(c, {190, 120}, d + 1.0f), MarkerKind::Defined, ""},
                                             {atPixel(c, row.hoverPixel, d - 0.5f), MarkerKind::Hover, ""}};
        const std::vector<MarkerLook> looks = markerLooks(markers, viewOf(c), kViewport, MarkerStyle{});
        EXPECT_EQ(looks[1].front, row.front);
        EXPECT_EQ(looks[1].halo, row.halo);
        EXPECT_FLOAT_EQ(looks[1].dim, 0.0f);
        EXPECT_EQ(looks[0].dim > 0.0f, row.farDimmed);
        EXPECT_GE(looks[0].dim, row.farDimmed ? 0.5f : 0.0f);
        EXPECT_FALSE(looks[0].front);
        // Out of the ring's reach: untouched.
        EXPECT_FALSE(looks[2].front);
        EXPECT_FLOAT_EQ(looks[2].dim, 0.0f);
        EXPECT_FALSE(looks[3].front);
        EXPECT_FLOAT_EQ(looks[3].dim, 0.0f);
    }
    // One marker under the ring is no cluster; the current point is never dimmed; orthographic orders too.
    const std::vector<Marker> single = {{atPixel(c, {150, 120}, d), MarkerKind::Defined, ""},
                                        {atPixel(c, {150, 120}, d), MarkerKind::Hover, ""}};
    const std::vector<MarkerLook> alone = markerLooks(single, viewOf(c), kViewport, MarkerStyle{});
    EXPECT_FALSE(alone[0].front);
    EXPECT_FLOAT_EQ(alone[0].dim, 0.0f);
    const std::vector<Marker> current = {{atPixel(c, {150, 120}, d - 0.5f), MarkerKind::Defined, ""},
                                         {atPixel(c, {153, 120}, d + 0.5f), MarkerKind::Current, ""},
                                         {atPixel(c, {151, 120}, d - 0.5f), MarkerKind::Hover, ""}};
    const std::vector<MarkerLook> cur = markerLooks(current, viewOf(c), kViewport, MarkerStyle{});
    EXPECT_TRUE(cur[0].front);
    EXPECT_FLOAT_EQ(cur[1].dim, 0.0f);
    Camera ortho = c;
    ortho.setProjection(Projection::Orthographic);
    const std::vector<Marker> flat = {{atPixel(ortho, {156, 120}, d + 0.5f), MarkerKind::Defined, ""},
                                      {atPixel(ortho, {150, 120}, d - 0.5f), MarkerKind::Defined, ""},
                                      {atPixel(ortho, {150, 120}, d - 0.5f), MarkerKind::Hover, ""}};
    const std::vector<MarkerLook> o = markerLooks(flat, viewOf(ortho), kViewport, MarkerStyle{});
    EXPECT_TRUE(o[1].front);
    EXPECT_GE(o[0].dim, 0.5f);
}

// ---- On OSMesa ----

class MarkerDepthImageTest : public OsMesaRendererTest<kWidth, kHeight> {
protected:
    void SetUp() override
    {
        OsMesaRendererTest::SetUp();
        if (HasFatalFailure())
            return;
        m_renderer->setScene(nullptr);
        m_camera = framedCamera();
        m_settings.mode = RenderMode::Solid;
    }

    Image render(std::span<const Marker> markers)
    {
        m_renderer->render(m_camera, kViewport, m_settings, markers);
        return {kWidth, kHeight, m_renderer->readPixels(kViewport)};
    }
    glm::ivec2 pixelOf(const glm::vec3& p) const
    {
        const glm::vec3 s = m_camera.worldToScreen(p, kViewport);
        return {int(std::floor(s.x)), int(std::floor(s.y))};
    }
    // The width a disc marker is drawn at, outline included, as the renderer should draw it.
    float expectedWidth(std::span<const Marker> markers, std::size_t i) const
    {
        const float scale = markerLooks(markers, viewOf(m_camera), kViewport, m_settings.markers)[i].scale;
        return 2.0f * (0.5f * m_settings.markers.size * scale + 1.25f);
    }
    // A near and a far defined marker, apart on screen: the near one left of the centre, the far one right.
    std::vector<Marker> nearAndFar() const
    {
        const float d = m_camera.distance();
        return {{atPixel(m_camera, {110.5f, 120.5f}, d - 2.0f), MarkerKind::Defined, ""},
                {atPixel(m_camera, {210.5f, 120.5f}, d + 2.5f), MarkerKind::Defined, ""}};
    }
    // Measured widths of the two markers of `markers`, along their centre row.
    std::pair<int, int> widths(std::span<const Marker> markers)
    {
        const Image plain = render({});
        const Image image = render(markers);
        const glm::ivec2 a = pixelOf(markers[0].position), b = pixelOf(markers[1].position);
        return {runThrough(image, plain, a.x, a.y), runThrough(image, plain, b.x, b.y)};
    }

    Camera m_camera;
    RenderSettings m_settings;
};

TEST_F(MarkerDepthImageTest, NearAndFarMarkersOfOneStyleAreDrawnAtDifferentSizes)
{
    const std::vector<Marker> markers = nearAndFar();
    const auto [nearWidth, farWidth] = widths(markers);
    EXPECT_NEAR(nearWidth, expectedWidth(markers, 0), 1.5f);
    EXPECT_NEAR(farWidth, expectedWidth(markers, 1), 1.5f);
    EXPECT_GE(nearWidth, farWidth + 4) << nearWidth << " vs " << farWidth << " pixels";
    // In proportion to depth (the outline keeps its width).
    const float d = m_camera.distance();
    EXPECT_NEAR((float(nearWidth) - 2.5f) / (float(farWidth) - 2.5f), (d + 2.5f) / (d - 2.0f), 0.3f);
}

TEST_F(MarkerDepthImageTest, TheLimitsOfTheSettingsClampTheSize)
{
    const std::vector<Marker> markers = nearAndFar();
    m_settings.markers.nearestScale = 1.1f;
    m_settings.markers.farthestScale = 0.9f;
    const auto [nearWidth, farWidth] = widths(markers);
    EXPECT_NEAR(nearWidth, 2.0f * (0.5f * 9.0f * 1.1f + 1.25f), 1.5f);
    EXPECT_NEAR(farWidth, 2.0f * (0.5f * 9.0f * 0.9f + 1.25f), 1.5f);
    m_settings.markers.size = 20.0f;
    m_settings.markers.nearestScale = 1.25f;
    m_settings.markers.farthestScale = 1.0f;
    const auto [bigNear, bigFar] = widths(markers);
    EXPECT_NEAR(bigNear, 2.0f * (10.0f * 1.25f + 1.25f), 1.5f);
    EXPECT_NEAR(bigFar, 2.0f * (10.0f + 1.25f), 1.5f);
    m_settings.markers.depthScaling = false;
    const auto [offNear, offFar] = widths(markers);
    EXPECT_NEAR(offNear, 22.5f, 1.5f);
    EXPECT_EQ(offNear, offFar);
}

TEST_F(MarkerDepthImageTest, OrthographicKeepsTheSize)
{
    m_camera.setProjection(Projection::Orthographic);
    const std::vector<Marker> markers = nearAndFar();
    const auto [nearWidth, farWidth] = widths(markers);
    EXPECT_NEAR(nearWidth, 2.0f * (4.5f + 1.25f), 1.5f);
    EXPECT_NEAR(farWidth, nearWidth, 1.0f);
}

// The saturation of a pixel: how far its channels spread.
int spread(glm::ivec4 c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}); }

TEST_F(MarkerDepthImageTest, TheNearerMarkerOfAnOverlappingClusterIsInFront)
{
    const float d = m_camera.distance();
    // A warning marker just behind a defined one, half covering it: by kind alone the warning is drawn on top.
    const glm::vec3 nearAt = atPixel(m_camera, {158.5f, 120.5f}, d - 0.6f);
    const glm::vec3 farAt = atPixel(m_camera, {162.5f, 120.5f}, d + 0.6f);
    const std::vector<Marker> apart = {{farAt, MarkerKind::Attention, ""}, {nearAt, MarkerKind::Defined, ""}};
    std::vector<Marker> hovered = apart;
    hovered.push_back({farAt, MarkerKind::Hover, ""});  // the cursor on the far one: the near one gets the halo
    const Image plain = render({});
    const Image before = render(apart);
    const Image after = render(hovered);
    expectMatchesBaseline("markers_depth_cluster", after);

    const glm::ivec2 overlap = pixelOf(farAt) - glm::ivec2(1, 0);  // inside both shapes
    const glm::ivec4 under = before.at(overlap.x, overlap.y), front = after.at(overlap.x, overlap.y);
    EXPECT_GT(under.r, under.g + 100) << "by kind, the warning is on top";
    EXPECT_GT(front.g, front.r + 100) << "hovered, the nearer defined marker is on top";
    EXPECT_NEAR(front.g, 255.0f * MarkerStyle{}.defined.g, 24.0f) << "and not dimmed";
    // What still shows of the far one is dimmed: of the pixels red before and not covered by the near marker now,
    // every one is greyer.
    const glm::ivec2 far = pixelOf(farAt);
    int red = 0;
    for (int y = far.y - 8; y <= far.y + 8; ++y)
        for (int x = far.x - 8; x <= far.x + 8; ++x) {
            const glm::ivec4 b = before.at(x, y), a = after.at(x, y);
            if (b.r < b.g + 120 || a.g > a.r)
                continue;
            ++red;
            EXPECT_LT(spread(a), spread(b) - 60) << x << "," << y;
        }
    EXPECT_GT(red, 5) << "the far marker is hidden altogether";
    // The halo: light pixels just left of the near marker, where before there was background.
    const float r = 0.5f * 9.0f * markerLooks(hovered, viewOf(m_camera), kViewport, m_settings.markers)[1].scale;
    const glm::ivec2 rim = pixelOf(nearAt) - glm::ivec2(int(std::round(r + 1.25f + 1.0f)), 0);
    EXPECT_EQ(before.at(rim.x, rim.y), plain.at(rim.x, rim.y));
    const glm::ivec4 halo = after.at(rim.x, rim.y);
    EXPECT_GT(std::min({halo.r, halo.g, halo.b}), 150) << halo.r << " " << halo.g << " " << halo.b;
}

// The look: a floor seen at a low angle with a grid of defined points on it and their labels, from the front
// rows at the largest size the limits allow to the back rows at the smallest, the current point in the middle,
// and the cursor on the back rows, where markers overlap: the nearest of them haloed, those behind it greyed.
TEST_F(MarkerDepthImageTest, MarkersOnAFloorBaseline)
{
    vrml::Scene scene;
    scene.surfaces.emplace_back();
    appendSheet(scene.surfaces.back(), 8, 0.0f, true);
    scene.surfaces.back().hasMaterial = true;
    m_renderer->setScene(&scene);
    m_camera.frame(glm::vec3(-1.0f, 0.0f, -1.0f), glm::vec3(1.0f, 0.0f, 1.0f));
    m_camera.orbit({160.0f, 120.0f}, {160.0f, 150.0f}, kViewport);
    m_camera.zoom(2.0f, {160.0f, 120.0f}, kViewport);
    m_settings.markers.labels = true;
    m_settings.pulsePhase = 0.25f;
    std::vector<Marker> markers;
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j)
            markers.push_back({{-0.9f + 0.3f * float(j), 0.0f, -0.9f + 0.3f * float(i)},
                               MarkerKind::Defined,
                               std::to_string(i + 1) + "." + std::to_string(j + 1)});
    markers[24].kind = MarkerKind::Current;
    markers.push_back({markers[3].position, MarkerKind::Hover, ""});
    expectMatchesBaseline("markers_depth", render(markers));
    m_renderer->setScene(nullptr);
}

}  // namespace
}  // namespace fdp::render
