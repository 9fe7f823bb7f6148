// Posing a surface (Renderer::setSurfacePositions, for the editor's Motion panel) draws it where its posed
// positions are, shaded by normals of the posed triangles, as a scene loaded with those positions would be drawn;
// going back to neutral gives the first image back exactly, and a kept scene layer never shows the old shape.
#include "osmesa_fixture.h"
#include "test_meshes.h"

#include "render/mesh_normals.h"
#include "vrml/scene.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

namespace fdp::render {
namespace {

constexpr int kSize = 128;

class SurfacePoseTest : public test::OsMesaRendererTest<kSize, kSize> {
protected:
    void SetUp() override
    {
        test::OsMesaRendererTest<kSize, kSize>::SetUp();
        neutral.surfaces.push_back(test::sphere(24, 32, 0.6f));
        camera.frame(glm::vec3(-1.2f), glm::vec3(1.2f));
        settings.mode = RenderMode::Solid;
        // Keep the layer even of this small scene, so a stale kept layer would show.
        m_renderer->setSceneCacheThreshold(0);
    }

    std::vector<std::uint8_t> frame()
    {
        m_renderer->render(camera, viewport, settings, {});
        return m_renderer->readPixels(viewport);
    }

    // The jaw-like pose: the lower half of the sphere pulled down and forward, the upper half squashed.
    std::vector<glm::vec3> posed() const
    {
        std::vector<glm::vec3> out = neutral.surfaces[0].positions;
        for (glm::vec3& p : out)
            p = p.y < 0.0f ? p + glm::vec3(0.0f, -0.45f, 0.2f) * (-p.y / 0.6f) : glm::vec3(p.x, 0.7f * p.y, p.z);
        return out;
    }

    static int differingPixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int tolerance)
    {
        int count = 0;
        for (std::size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
            for (std::size_t c = 0; c < 3; ++c)
                if (std::abs(int(a[i + c]) - int(b[i + c])) > tolerance) {
                    ++count;
                    break;
                }
        return count;
    }

    // Whether the pixel at (x, y), rows from the top, is the sphere's and not the background's.
    static bool covered(const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& empty, int x, int y)
    {
        const std::size_t i = (std::size_t(y) * kSize + std::size_t(x)) * 4;
        return std::abs(int(image[i]) - int(empty[i])) + std::abs(int(image[i + 1]) - int(empty[i + 1])) > 24;
    }

    vrml::Scene neutral;
    Camera camera;
    const Viewport viewport{kSize, kSize, 1.0f};
    RenderSettings settings;
};

TEST_F(SurfacePoseTest, APosedSurfaceDrawsWhereItsPosedPositionsAre)
{
    m_renderer->setScene(nullptr);
    const std::vector<std::uint8_t> empty = frame();
    m_renderer->setScene(&neutral);
    const std::vector<std::uint8_t> before = frame();
    ASSERT_FALSE(m_renderer->posed());

    const std::vector<glm::vec3> positions = posed();
    ASSERT_TRUE(m_renderer->setSurfacePositions(0, positions));
    EXPECT_TRUE(m_renderer->posed());
    const std::vector<std::uint8_t> after = frame();

    // Below the neutral sphere (bottom y = -0.6), where the lower half moved to (down to -1.05), the posed surface
    // covers the background; near the neutral top (0.6), which the squash pulled down to 0.42, it shows again.
    const auto pixel = [&](glm::vec3 world) {
        bool visible = false;
        const glm::vec3 p = camera.worldToScreen(world, viewport, &visible);
        EXPECT_TRUE(visible);
        return glm::ivec2(int(p.x), int(p.y));
    };
    const glm::ivec2 below = pixel({0.0f, -0.85f, 0.0f}), nearTop = pixel({0.0f, 0.52f, 0.0f});
    EXPECT_FALSE(covered(before, empty, below.x, below.y));
    EXPECT_TRUE(covered(after, empty, below.x, below.y));
    EXPECT_TRUE(covered(before, empty, nearTop.x, nearTop.y));
    EXPECT_FALSE(covered(after, empty, nearTop.x, nearTop.y));
    EXPECT_GT(differingPixels(before, after, 16), 300);
}

TEST_F(SurfacePoseTest, APosedSurfaceLooksAsTheSceneLoadedWithThePosedPositions)
{
    m_renderer->setScene(&neutral);
    frame();
    const std::vector<glm::vec3> positions = posed();
    ASSERT_TRUE(m_renderer->setSurfacePositions(0, positions));
    const std::vector<std::uint8_t> viaPose = frame();

    // The same shape uploaded as a scene of its own, its normals those of its triangles.
    vrml::Scene moved = neutral;
    moved.surfaces[0].positions = positions;
    std::vector<glm::vec3> normals;
    smoothNormals(positions, {moved.surfaces[0].triangles.front().v, moved.surfaces[0].triangles.size() * 3}, normals);
    moved.surfaces[0].render.normals = normals;
    m_renderer->setScene(&moved);
    const std::vector<std::uint8_t> loaded = frame();

    // The normals at the poles differ a little (the neutral sphere's are analytic, not its triangles'), so a
    // few pixels may differ by a shade; a wrong normal or a stale position would differ over hundreds.
    EXPECT_LT(differingPixels(viaPose, loaded, 12), 20);
}

TEST_F(SurfacePoseTest, NeutralGivesTheFirstImageBackExactly)
{
    m_renderer->setScene(&neutral);
    const std::vector<std::uint8_t> before = frame();
    ASSERT_TRUE(m_renderer->setSurfacePositions(0, posed()));
    frame();
    m_renderer->resetSurfacePositions();
    EXPECT_FALSE(m_renderer->posed());
    const std::vector<std::uint8_t> restored = frame();
    EXPECT_EQ(differingPixels(before, restored, 0), 0);
}

TEST_F(SurfacePoseTest, APoseOfTheWrongSizeOrSurfaceChangesNothing)
{
    m_renderer->setScene(&neutral);
    const std::vector<std::uint8_t> before = frame();
    std::vector<glm::vec3> shorter = posed();
    shorter.pop_back();
    EXPECT_FALSE(m_renderer->setSurfacePositions(0, shorter));
    EXPECT_FALSE(m_renderer->setSurfacePositions(1, posed()));
    EXPECT_FALSE(m_renderer->setSurfacePositions(-1, posed()));
    EXPECT_FALSE(m_renderer->posed());
    EXPECT_EQ(differingPixels(before, frame(), 0), 0);
}

TEST_F(SurfacePoseTest, ANewSceneDropsThePose)
{
    m_renderer->setScene(&neutral);
    ASSERT_TRUE(m_renderer->setSurfacePositions(0, posed()));
    m_renderer->setScene(&neutral);
    EXPECT_FALSE(m_renderer->posed());
}

}  // namespace
}  // namespace fdp::render
