// The progressive frame at rest (RenderSettings::progressive): a heavy scene's full-quality frame is drawn in
// slices over several frames, the coarse single-sampled layer shown meanwhile with the markers over it. What the
// artist ends up looking at must be the frame drawn whole, bit for bit, whatever the slicing; a change of view
// while it is drawn starts it again; and callers that need a whole frame at once (images, the command line) get
// one.
#include "render/draw_window.h"

#include "heavy_sphere_fixture.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

TEST(DrawWindow, ConsecutiveWindowsDrawEveryPrimitiveOnceInOrder)
{
    const std::vector<std::size_t> calls = {7, 0, 3, 12, 1, 5};  // primitives of the layer's draw calls
    std::vector<int> drawn(28, 0);
    std::size_t begin = 0;
    int windows = 0;
    for (bool finished = false; !finished; ++windows) {
        DrawWindow w(begin, begin + 4);
        std::size_t offset = 0;
        for (const std::size_t n : calls) {
            const DrawWindow::Range r = w.take(n);
            EXPECT_LE(r.first + r.count, n);
            for (std::size_t i = 0; i < r.count; ++i)
                ++drawn[offset + r.first + i];
            offset += n;
        }
        finished = w.finishesLayer();
        EXPECT_EQ(w.startsLayer(), begin == 0);
        begin = w.end();
        ASSERT_LT(windows, 20);
    }
    EXPECT_EQ(windows, 7);  // 28 primitives, 4 a window
    for (const int n : drawn)
        EXPECT_EQ(n, 1);
    DrawWindow all;
    EXPECT_EQ(all.take(1'000'000).count, 1'000'000u);
    EXPECT_TRUE(all.finishesLayer());
}

class ProgressiveFrameTest : public test::HeavySphereTest {
protected:
    void SetUp() override
    {
        HeavySphereTest::SetUp();
        markers.push_back({glm::vec3(0.0f, 0.0f, 1.0f), MarkerKind::Current, {}});
        markers.push_back({glm::vec3(0.6f, 0.6f, 0.5f), MarkerKind::Defined, {}});
    }

    // A renderer drawing `slice` triangles a frame at rest when progressive (coarse triangles of 4,000 for the
    // preview).
    std::unique_ptr<Renderer> makeRenderer(std::size_t slice, double milliseconds = 0.0)
    {
        return heavyRenderer(4'000, slice, milliseconds);
    }
    std::vector<std::uint8_t> frame(Renderer& r, bool interactive, bool progressive = true)
    {
        settings.interactive = interactive;
        settings.progressive = progressive;
        r.render(camera, viewport, settings, markers);
        return r.readPixels(viewport);
    }
    // Frames at rest until the renderer has finished; returns the last one and how many it took.
    std::vector<std::uint8_t> frameUntilRefined(Renderer& r, int* frames)
    {
        std::vector<std::uint8_t> image;
        *frames = 0;
        do {
            image = frame(r, false);
            ++*frames;
        } while (r.refining() && *frames < 1000);
        return image;
    }

    std::vector<Marker> markers;
};

TEST_F(ProgressiveFrameTest, AfterADragTheFrameAtRestIsBuiltInSlicesAndEndsAsTheWholeFrame)
{
    auto progressive = makeRenderer(5'000);
    auto whole = makeRenderer(0);
    ASSERT_TRUE(progressive && whole);
    const std::vector<std::uint8_t> reference = frame(*whole, false, false);
    EXPECT_FALSE(whole->refining());

    const std::vector<std::uint8_t> moving = frame(*progressive, true);
    EXPECT_FALSE(progressive->refining());
    int frames = 0;
    const std::vector<std::uint8_t> rested = frameUntilRefined(*progressive, &frames);
    // 89,400 triangles in slices of 5,000: 18 frames draw them, the 19th shows the finished layer.
    EXPECT_EQ(frames, 19);
    EXPECT_EQ(progressive->frameStats().refineSteps, 18u);
    EXPECT_EQ(progressive->frameStats().previewFrames, 18u);
    EXPECT_TRUE(rested == reference) << "the frame built in slices is not the frame drawn whole";
    EXPECT_FALSE(rested == moving);

    // Once finished, the frames at rest reuse it, as after a whole frame.
    const std::uint64_t reused = progressive->frameStats().reusedFrames;
    EXPECT_TRUE(frame(*progressive, false) == reference);
    EXPECT_EQ(progressive->frameStats().reusedFrames, reused + 1);
    EXPECT_FALSE(progressive->refining());
}

TEST_F(ProgressiveFrameTest, WhileItIsBuiltFramesShowTheLastMovingFrameWithTheMarkers)
{
    auto r = makeRenderer(20'000);
    ASSERT_TRUE(r);
    const std::vector<std::uint8_t> moving = frame(*r, true);
    const std::vector<std::uint8_t> first = frame(*r, false);
    ASSERT_TRUE(r->refining());
    EXPECT_TRUE(first == moving) << "the preview is the coarse layer of the same view, markers drawn over it";
    // The markers are drawn afresh over the preview each frame: a moved marker shows at once.
    markers[1].position = glm::vec3(-0.6f, 0.6f, 0.5f);
    const std::vector<std::uint8_t> moved = frame(*r, false);
    ASSERT_TRUE(r->refining());
    EXPECT_FALSE(moved == first);
    // After a drag elsewhere, the markers are hidden behind the new view's depth, not the last one's.
    camera.pan(glm::vec2(80.0f, 80.0f), glm::vec2(100.0f, 60.0f), viewport);
    const std::vector<std::uint8_t> movedCamera = frame(*r, true);
    const std::vector<std::uint8_t> restedThere = frame(*r, false);
    ASSERT_TRUE(r->refining());
    EXPECT_TRUE(restedThere == movedCamera);
    EXPECT_TRUE(frame(*r, false) == movedCamera) << "and in the frames after";
    // A whole frame of another view in between (a screenshot, say) leaves its depth in the resolve target; back at
    // this view, a marker on the far side of the sphere is hidden behind the preview's depth again.
    // One size for every marker here: with depth scaling a new marker moves the reference depth and resizes the
    // others (marker_depth.h), which is not what this compares.
    settings.markers.depthScaling = false;
    const std::vector<std::uint8_t> fixedSize = frame(*r, true);
    markers.push_back({glm::vec3(0.0f, 0.0f, -1.0f), MarkerKind::Defined, {}});
    const std::vector<std::uint8_t> withHidden = frame(*r, true);
    ASSERT_TRUE(withHidden == fixedSize) << "the far marker is hidden";
    const Camera here = camera;
    camera.pan(glm::vec2(80.0f, 80.0f), glm::vec2(20.0f, 130.0f), viewport);  // the sphere moves off the markers
    frame(*r, false, false);
    camera = here;
    EXPECT_TRUE(frame(*r, false) == withHidden);
}

TEST_F(ProgressiveFrameTest, WithoutAMovingFrameTheCoarseLayerIsDrawnFirst)
{
    auto r = makeRenderer(30'000);
    ASSERT_TRUE(r);
    frame(*r, false);  // a view never seen moving (a camera preset, a mode change): a preview first
    EXPECT_TRUE(r->refining());
    EXPECT_EQ(r->frameStats().previewFrames, 1u);
    EXPECT_EQ(r->frameStats().refineSteps, 0u);
    EXPECT_EQ(r->frameStats().coarseFrames, 0u);
    int frames = 0;
    frameUntilRefined(*r, &frames);
    EXPECT_EQ(frames, 3 + 1);  // 89,400 triangles: three slices, then the finished frame
}

TEST_F(ProgressiveFrameTest, ACameraChangeWhileItIsBuiltStartsAgainForTheNewView)
{
    auto r = makeRenderer(10'000);
    auto whole = makeRenderer(0);
    ASSERT_TRUE(r && whole);
    frame(*r, true);
    frame(*r, false);
    frame(*r, false);
    ASSERT_TRUE(r->refining());
    camera.orbit(glm::vec2(80.0f, 80.0f), glm::vec2(60.0f, 90.0f), viewport);
    const std::uint64_t steps = r->frameStats().refineSteps;
    frame(*r, false);
    EXPECT_EQ(r->frameStats().refineSteps, steps) << "the new view's preview comes first";
    int frames = 0;
    const std::vector<std::uint8_t> rested = frameUntilRefined(*r, &frames);
    EXPECT_EQ(frames, 9 + 1);
    EXPECT_TRUE(rested == frame(*whole, false, false));
}

TEST_F(ProgressiveFrameTest, ATimeBudgetDrawsSeveralSlicesAFrame)
{
    auto r = makeRenderer(5'000, 60'000.0);  // a minute a frame: every slice in the first
    ASSERT_TRUE(r);
    frame(*r, true);
    int frames = 0;
    frameUntilRefined(*r, &frames);
    EXPECT_EQ(frames, 2);
    EXPECT_EQ(r->frameStats().refineSteps, 1u);
}

TEST_F(ProgressiveFrameTest, TranslucentSurfacesEndAsTheWholeFrameToo)
{
    scene.surfaces.push_back(test::sphere(60, 120, 0.7f, glm::vec3(0.4f, 0.3f, 0.9f)));
    scene.surfaces.back().hasMaterial = true;
    scene.surfaces.back().material.transparency = 0.5f;
    auto r = makeRenderer(7'000);
    auto whole = makeRenderer(0);
    ASSERT_TRUE(r && whole);
    frame(*r, true);
    int frames = 0;
    const std::vector<std::uint8_t> rested = frameUntilRefined(*r, &frames);
    EXPECT_GT(frames, 15);
    EXPECT_TRUE(rested == frame(*whole, false, false));
}

TEST_F(ProgressiveFrameTest, WholeFramesWhereProgressiveDoesNotApply)
{
    auto r = makeRenderer(5'000);
    ASSERT_TRUE(r);
    // Not asked for: images and the command line draw every frame whole.
    frame(*r, false, false);
    EXPECT_FALSE(r->refining());
    // Wireframe, solid with wireframe and points show every edge and vertex; they have no coarse preview.
    for (const RenderMode mode : {RenderMode::SolidWireframe, RenderMode::Wireframe, RenderMode::Points}) {
        settings.mode = mode;
        frame(*r, false);
        EXPECT_FALSE(r->refining()) << int(mode);
    }
    // A scene lighter than a slice.
    settings.mode = RenderMode::Solid;
    auto light = makeRenderer(100'000);
    ASSERT_TRUE(light);
    frame(*light, false);
    EXPECT_FALSE(light->refining());
    EXPECT_EQ(r->frameStats().refineSteps + light->frameStats().refineSteps, 0u);
}

TEST_F(ProgressiveFrameTest, ANewSceneDropsAFrameBeingBuilt)
{
    auto r = makeRenderer(5'000);
    ASSERT_TRUE(r);
    frame(*r, true);
    frame(*r, false);
    ASSERT_TRUE(r->refining());
    r->setScene(&scene);
    EXPECT_FALSE(r->refining());
    frame(*r, false);
    EXPECT_TRUE(r->refining());
    EXPECT_EQ(r->frameStats().previewFrames, 2u) << "the new upload's preview is drawn afresh";
}

}  // namespace
}  // namespace fdp::render
