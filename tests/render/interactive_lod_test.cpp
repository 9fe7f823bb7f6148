// While the camera moves over a heavy scene, textured and solid frames draw the surfaces' coarse triangles
// (src/render/mesh_lod.h): the picture must stay the same shape, the frame at rest must be the full one bit for
// bit, and the modes that show the real vertices and edges must never be coarsened.
#include "heavy_sphere_fixture.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

class InteractiveLodTest : public test::HeavySphereTest {
protected:
    // Without progressive frames at rest: the frame at rest is drawn whole.
    std::unique_ptr<Renderer> rendererWithBudget(std::size_t budget) { return heavyRenderer(budget); }
    std::vector<std::uint8_t> frame(Renderer& r, bool interactive)
    {
        settings.interactive = interactive;
        r.render(camera, viewport, settings, {});
        return r.readPixels(viewport);
    }
};

// Pixels where any channel differs by more than `tolerance`.
int differingPixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int tolerance)
{
    int n = 0;
    for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4) {
        bool differs = false;
        for (int c = 0; c < 3; ++c)
            differs = differs || std::abs(int(a[i + std::size_t(c)]) - int(b[i + std::size_t(c)])) > tolerance;
        n += differs;
    }
    return n;
}

TEST_F(InteractiveLodTest, MovingFramesDrawTheCoarseTrianglesAndLookTheSame)
{
    auto coarse = rendererWithBudget(4'000);
    auto full = rendererWithBudget(0);
    ASSERT_TRUE(coarse && full);
    const std::vector<std::uint8_t> moving = frame(*coarse, true);
    const std::vector<std::uint8_t> reference = frame(*full, true);  // single-sampled, every triangle
    EXPECT_EQ(coarse->frameStats().coarseFrames, 1u);
    EXPECT_EQ(full->frameStats().coarseFrames, 0u);
    ASSERT_EQ(moving.size(), reference.size());
    EXPECT_GT(differingPixels(moving, reference, 0), 0) << "the coarse triangles were not drawn";
    // The shading of a coarse triangle is interpolated from fewer normals, and the outline moves by up to a cell:
    // a few percent of the pixels may differ visibly, no more.
    EXPECT_LT(differingPixels(moving, reference, 24), kSize * kSize / 25);
}

TEST_F(InteractiveLodTest, TheFrameAtRestIsTheFullFrame)
{
    auto coarse = rendererWithBudget(4'000);
    auto full = rendererWithBudget(0);
    ASSERT_TRUE(coarse && full);
    frame(*coarse, true);
    const std::vector<std::uint8_t> rested = frame(*coarse, false);
    EXPECT_TRUE(rested == frame(*full, false)) << "at rest every triangle is drawn, multisampled";
    EXPECT_EQ(coarse->frameStats().coarseFrames, 1u);
}

TEST_F(InteractiveLodTest, WireframeAndPointsModesAreNeverCoarsened)
{
    auto coarse = rendererWithBudget(4'000);
    auto full = rendererWithBudget(0);
    ASSERT_TRUE(coarse && full);
    for (const RenderMode mode : {RenderMode::SolidWireframe, RenderMode::Wireframe, RenderMode::Points}) {
        settings.mode = mode;
        EXPECT_TRUE(frame(*coarse, true) == frame(*full, true)) << int(mode);
    }
    EXPECT_EQ(coarse->frameStats().coarseFrames, 0u);
    EXPECT_EQ(coarse->frameStats().interactiveFrames, 3u);
}

TEST_F(InteractiveLodTest, ScenesWithinTwiceTheBudgetAreDrawnInFullWhileMoving)
{
    auto r = rendererWithBudget(50'000);  // 89,400 triangles: less than twice that
    ASSERT_TRUE(r);
    frame(*r, true);
    EXPECT_EQ(r->frameStats().interactiveFrames, 1u);
    EXPECT_EQ(r->frameStats().coarseFrames, 0u);
}

}  // namespace
}  // namespace fdp::render
