// The renderer keeps the scene layer (background and meshes) of heavy scenes between frames: a frame that only
// changes the markers (the current point's pulse, the hover ring) copies it back instead of drawing every
// triangle. These check that a reused frame is the image a fresh one would be, and that everything that changes
// the meshes' picture draws them again.
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

constexpr int kSize = 96;

// Two overlapping squares, a red one in front of a grey one, so depth matters to the markers.
const char* kScene = R"(#VRML V2.0 utf8
Shape {
  appearance Appearance { material Material { diffuseColor 0.8 0.8 0.8 } }
  geometry IndexedFaceSet { solid FALSE
    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] } coordIndex [ 0 1 2 -1 0 2 3 -1 ] }
}
Shape {
  appearance Appearance { material Material { diffuseColor 1 0 0 } }
  geometry IndexedFaceSet { solid FALSE
    coord Coordinate { point [ -0.5 -0.5 0.3, 0.5 -0.5 0.3, 0.5 0.5 0.3, -0.5 0.5 0.3 ] } coordIndex [ 0 1 2 -1 0 2 3 -1 ] }
}
)";

class SceneCacheTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        std::string error;
        context = OsMesaContext::create(kSize, kSize, &error);
        ASSERT_TRUE(context) << error;
        renderer = Renderer::create(OsMesaContext::procAddress(), &error);
        ASSERT_TRUE(renderer) << error;
        loaded = vrml::loadText(kScene, "squares.wrl");
        ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
        renderer->setScene(&*loaded.scene);
        renderer->setSceneCacheThreshold(0);  // keep the layer even of this small scene
        camera.frame(glm::vec3(-1.0f, -1.0f, -0.1f), glm::vec3(1.0f, 1.0f, 0.4f));
        settings.mode = RenderMode::Solid;
        markers = {{{0.0f, 0.0f, 0.3f}, MarkerKind::Current, ""}, {{0.8f, 0.8f, 0.0f}, MarkerKind::Defined, ""}};
    }

    std::vector<std::uint8_t> frame()
    {
        renderer->render(camera, viewport, settings, markers);
        return renderer->readPixels(viewport);
    }
    // The same inputs drawn without the cache: what the reused frame must equal.
    std::vector<std::uint8_t> freshFrame()
    {
        renderer->setSceneCacheThreshold(std::numeric_limits<std::size_t>::max());
        std::vector<std::uint8_t> image = frame();
        renderer->setSceneCacheThreshold(0);
        return image;
    }
    std::uint64_t draws() const { return renderer->frameStats().sceneDraws; }
    std::uint64_t reused() const { return renderer->frameStats().reusedFrames; }

    std::unique_ptr<OsMesaContext> context;
    std::unique_ptr<Renderer> renderer;
    vrml::LoadResult loaded;
    Camera camera;
    const Viewport viewport{kSize, kSize, 1.0f};
    RenderSettings settings;
    std::vector<Marker> markers;
};

TEST_F(SceneCacheTest, AFrameThatOnlyChangesTheMarkersReusesTheLayerAndLooksTheSame)
{
    frame();
    ASSERT_EQ(draws(), 1u);
    settings.pulsePhase = 0.4f;
    markers.push_back({{-0.8f, -0.8f, 0.0f}, MarkerKind::Hover, ""});
    markers[1].kind = MarkerKind::Attention;
    const std::vector<std::uint8_t> reusedImage = frame();
    EXPECT_EQ(draws(), 1u);
    EXPECT_EQ(reused(), 1u);
    const std::vector<std::uint8_t> fresh = freshFrame();
    EXPECT_EQ(draws(), 2u);
    ASSERT_EQ(reusedImage.size(), fresh.size());
    EXPECT_TRUE(reusedImage == fresh) << "a reused frame differs from the frame drawn afresh";
}

TEST_F(SceneCacheTest, ReusedDepthStillHidesMarkersBehindTheMesh)
{
    settings.mode = RenderMode::Textured;                        // materials' colours: the red square reads as red
    markers = {{{0.0f, 0.0f, -0.2f}, MarkerKind::Defined, ""}};  // behind the red square
    const std::vector<std::uint8_t> first = frame();
    const std::vector<std::uint8_t> second = frame();
    EXPECT_EQ(reused(), 1u);
    EXPECT_TRUE(first == second);
    const std::size_t middle = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
    EXPECT_GT(int(second[middle]), 150) << "the middle shows the red square, not the hidden green marker";
    EXPECT_LT(int(second[middle + 1]), 80)
        << int(second[middle]) << " " << int(second[middle + 1]) << " " << int(second[middle + 2]);
}

TEST_F(SceneCacheTest, EverythingThatChangesTheMeshesDrawsThemAgain)
{
    frame();
    std::uint64_t expected = draws();
    const auto expectDrawn = [&](const char* what) {
        frame();
        EXPECT_EQ(draws(), ++expected) << what << " did not draw the meshes again";
        frame();
        EXPECT_EQ(draws(), expected) << what << ": the next, unchanged frame reuses again";
    };
    camera.orbit({40.0f, 40.0f}, {50.0f, 40.0f}, viewport);
    expectDrawn("orbiting");
    settings.mode = RenderMode::SolidWireframe;
    expectDrawn("another mode");
    settings.hiddenSurfaces = {false, true};
    expectDrawn("hiding a surface");
    settings.isolatedSurface = 0;
    expectDrawn("isolating a surface");
    settings.clipPlane = {0.0f, 1.0f, 0.0f, 0.0f};
    expectDrawn("a clip plane");
    settings.backgroundTop = {0.5f, 0.1f, 0.1f};
    expectDrawn("the background");
    renderer->setScene(&*loaded.scene);
    expectDrawn("a new scene");
}

TEST_F(SceneCacheTest, LightScenesAreDrawnEveryFrameByDefault)
{
    renderer->setSceneCacheThreshold(Renderer::kDefaultSceneCacheTriangles);
    frame();
    frame();
    EXPECT_EQ(draws(), 2u) << "four triangles are cheaper to draw than to keep";
    EXPECT_EQ(reused(), 0u);
}

}  // namespace
}  // namespace fdp::render

namespace fdp::render {
namespace {

// Counts the channels that differ by more than `tolerance` between two images of the same size.
int differingChannels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int tolerance)
{
    int n = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
        n += std::abs(int(a[i]) - int(b[i])) > tolerance;
    return n;
}

TEST_F(SceneCacheTest, WhileTheCameraMovesHeavyScenesAreDrawnSingleSampledThenAtFullQuality)
{
    const std::vector<std::uint8_t> full = frame();
    settings.interactive = true;
    const std::vector<std::uint8_t> moving = frame();
    EXPECT_EQ(renderer->frameStats().interactiveFrames, 1u);
    EXPECT_EQ(draws(), 2u) << "an interactive frame never reuses the multisampled layer";
    ASSERT_EQ(moving.size(), full.size());
    EXPECT_GT(differingChannels(moving, full, 8), 0) << "edges are not antialiased while moving";
    EXPECT_LT(differingChannels(moving, full, 8), int(full.size() / 20)) << "but the picture is the same";

    settings.interactive = false;
    const std::vector<std::uint8_t> rested = frame();
    EXPECT_EQ(draws(), 3u) << "the frame at rest draws the layer afresh";
    EXPECT_TRUE(rested == full);
    frame();
    EXPECT_EQ(reused(), 1u) << "and keeps it again";
}

TEST_F(SceneCacheTest, LightScenesIgnoreTheInteractiveFlag)
{
    renderer->setSceneCacheThreshold(Renderer::kDefaultSceneCacheTriangles);
    const std::vector<std::uint8_t> full = frame();
    settings.interactive = true;
    EXPECT_TRUE(frame() == full);
    EXPECT_EQ(renderer->frameStats().interactiveFrames, 0u);
}

}  // namespace
}  // namespace fdp::render
