// Image tests of the renderer on an off-screen OSMesa context: each render mode, transparency, surface
// visibility, markers and labels, compared with the baselines in tests/render/baselines/ with a tolerance.
// FDP_UPDATE_BASELINES=1 writes the baselines instead; look at every one before committing it.
#include "image_compare.h"
#include "osmesa_fixture.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

using namespace fdp::render::test;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

// ---- Scenes, written as VRML text ----

// A UV sphere as an IndexedFaceSet with unique positions (one per pole) and texture coordinates with a seam.
std::string sphere(const std::string& name, glm::vec3 c, float r, const std::string& appearance, int rings = 18,
                   int segments = 28)
{
    std::ostringstream s;
    s << "DEF " << name << " Shape {\n  appearance Appearance { " << appearance << " }\n"
      << "  geometry IndexedFaceSet {\n    creaseAngle 3.14\n    coord Coordinate { point [\n";
    const float pi = 3.14159265f;
    s << c.x << ' ' << c.y + r << ' ' << c.z << ",\n";
    for (int i = 1; i < rings; ++i) {
        const float theta = pi * float(i) / float(rings);
        for (int j = 0; j < segments; ++j) {
            const float phi = 2.0f * pi * float(j) / float(segments);
            s << c.x + r * std::sin(theta) * std::sin(phi) << ' ' << c.y + r * std::cos(theta) << ' '
              << c.z + r * std::sin(theta) * std::cos(phi) << ",\n";
        }
    }
    s << c.x << ' ' << c.y - r << ' ' << c.z << " ] }\n    texCoord TextureCoordinate { point [\n";
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j <= segments; ++j)
            s << float(j) / float(segments) << ' ' << 1.0f - float(i) / float(rings) << ",\n";
    s << "] }\n";
    const auto vertex = [&](int i, int j) {
        j %= segments;
        return i == 0 ? 0 : i == rings ? 1 + (rings - 1) * segments : 1 + (i - 1) * segments + j;
    };
    const auto uv = [&](int i, int j) { return i * (segments + 1) + j; };
    std::ostringstream coords, uvs;
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            if (i == 0) {
                coords << vertex(0, j) << ' ' << vertex(1, j) << ' ' << vertex(1, j + 1) << " -1 ";
                uvs << uv(0, j) << ' ' << uv(1, j) << ' ' << uv(1, j + 1) << " -1 ";
            } else if (i == rings - 1) {
                coords << vertex(i, j) << ' ' << vertex(rings, j) << ' ' << vertex(i, j + 1) << " -1 ";
                uvs << uv(i, j) << ' ' << uv(rings, j) << ' ' << uv(i, j + 1) << " -1 ";
            } else {
                coords << vertex(i, j) << ' ' << vertex(i + 1, j) << ' ' << vertex(i + 1, j + 1) << ' '
                       << vertex(i, j + 1) << " -1 ";
                uvs << uv(i, j) << ' ' << uv(i + 1, j) << ' ' << uv(i + 1, j + 1) << ' ' << uv(i, j + 1) << " -1 ";
            }
        }
    s << "    coordIndex [ " << coords.str() << "]\n    texCoordIndex [ " << uvs.str() << "]\n  }\n}\n";
    return s.str();
}

std::string cube(const std::string& name, glm::vec3 c, float h, const std::string& appearance)
{
    std::ostringstream s;
    s << "DEF " << name << " Shape {\n  appearance Appearance { " << appearance << " }\n"
      << "  geometry IndexedFaceSet {\n    coord Coordinate { point [\n";
    for (int k = 0; k < 8; ++k)
        s << c.x + ((k & 1) ? h : -h) << ' ' << c.y + ((k & 2) ? h : -h) << ' ' << c.z + ((k & 4) ? h : -h) << ",\n";
    s << "] }\n    coordIndex [ 0 2 3 1 -1 4 5 7 6 -1 0 1 5 4 -1 2 6 7 3 -1 0 4 6 2 -1 1 3 7 5 -1 ]\n  }\n}\n";
    return s.str();
}

const std::string kSkin =
    "material Material { diffuseColor 0.85 0.66 0.55 specularColor 0.25 0.22 0.2 shininess 0.25 }";

std::string modesScene()
{
    // A warm checker of 4x4-texel cells whose top rows are a blue band: it replaces the diffuse colour (an RGB
    // texture, VRML97 4.14), and the band at the north pole shows that the texture is not upside down
    // (PixelTexture rows go bottom to top).
    std::string checker = "material Material { diffuseColor 1 1 1 } texture PixelTexture { image 32 32 3 ";
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            checker += y >= 28 ? "0x3A6EA5 " : (x / 4 + y / 4) % 2 ? "0xE0B080 " : "0x7A4A30 ";
    checker += "}";
    return "#VRML V2.0 utf8\n" + sphere("textured", {-0.55f, 0.0f, 0.0f}, 0.5f, checker) +
           sphere("skin", {0.55f, 0.0f, 0.0f}, 0.5f, kSkin) + cube("unlit", {0.0f, 0.45f, -0.6f}, 0.18f, "") +
           cube("blue", {0.0f, -0.45f, -0.3f}, 0.2f,
                "material Material { diffuseColor 0.25 0.4 0.75 specularColor 0.5 0.5 0.5 shininess 0.5 }");
}

std::string transparencyScene()
{
    // The translucent surfaces come first in the file: drawing order must not depend on it.
    return "#VRML V2.0 utf8\n" +
           sphere("glass", {0.0f, 0.0f, 0.4f}, 0.45f,
                  "material Material { diffuseColor 0.3 0.5 1.0 transparency 0.5 }") +
           sphere("mist", {0.45f, 0.2f, 0.1f}, 0.3f,
                  "material Material { diffuseColor 0.3 1.0 0.4 transparency 0.6 }") +
           cube("wall", {0.0f, 0.0f, -0.5f}, 0.6f, "material Material { diffuseColor 0.9 0.2 0.15 }");
}

std::string threeSpheres()
{
    return "#VRML V2.0 utf8\n" + sphere("left", {-0.9f, 0.0f, 0.0f}, 0.4f, kSkin) +
           sphere("middle", {0.0f, 0.0f, 0.0f}, 0.4f, "material Material { diffuseColor 0.4 0.6 0.9 }") +
           sphere("right", {0.9f, 0.0f, 0.0f}, 0.4f, "material Material { diffuseColor 0.5 0.8 0.4 }");
}

std::string headScene() { return "#VRML V2.0 utf8\n" + sphere("head", {0.0f, 0.0f, 0.0f}, 1.0f, kSkin, 24, 36); }

// ---- Fixture ----

class RendererImageTest : public OsMesaRendererTest<kWidth, kHeight> {
protected:
    void load(const std::string& text, std::vector<TextureImage> textures = {})
    {
        vrml::LoadResult result = vrml::loadText(text, "test.wrl");
        ASSERT_TRUE(result.ok()) << result.errorMessage();
        m_scene = std::move(*result.scene);
        m_textures = std::move(textures);
        m_renderer->setScene(&m_scene, m_textures);
        const vrml::Bounds b = m_scene.bounds(true);
        m_camera = Camera();
        m_camera.setPreset(ViewPreset::Front);
        m_camera.frame(b.min, b.max);
    }

    Image render(const RenderSettings& settings, std::span<const Marker> markers = {}, float dpr = 1.0f)
    {
        const Viewport viewport{kWidth, kHeight, dpr};
        m_renderer->render(m_camera, viewport, settings, markers);
        return {kWidth, kHeight, m_renderer->readPixels(viewport)};
    }

    glm::ivec2 project(const glm::vec3& p) const
    {
        const glm::vec3 s = m_camera.worldToScreen(p, Viewport{kWidth, kHeight, 1.0f});
        return {int(std::floor(s.x)), int(std::floor(s.y))};
    }

    vrml::Scene m_scene;
    std::vector<TextureImage> m_textures;
    Camera m_camera;
};

RenderSettings withMode(RenderMode mode)
{
    RenderSettings s;
    s.mode = mode;
    return s;
}

std::vector<Marker> everyKind()
{
    std::vector<Marker> markers;
    const MarkerKind kinds[] = {MarkerKind::Defined,   MarkerKind::Current, MarkerKind::Candidate,
                                MarkerKind::Attention, MarkerKind::Hover,   MarkerKind::Ghost};
    const char* labels[] = {"2.1", "8.3", "3.12", "Ab", "", "9.9"};
    for (int i = 0; i < 6; ++i) {
        const float x = -0.55f + 0.55f * float(i % 3), y = i < 3 ? 0.35f : -0.35f;
        markers.push_back({{x, y, std::sqrt(1.0f - x * x - y * y)}, kinds[i], labels[i]});
    }
    return markers;
}

// ---- Tests ----

TEST_F(RendererImageTest, DescribesItsContext)
{
    EXPECT_NE(m_renderer->glDescription().find("OpenGL"), std::string::npos) << m_renderer->glDescription();
}

TEST_F(RendererImageTest, TexturedModeUsesMaterialsAndPixelTexture)
{
    load(modesScene());
    expectMatchesBaseline("mode_textured", render(withMode(RenderMode::Textured)));
}

TEST_F(RendererImageTest, SolidModeIsClay)
{
    load(modesScene());
    expectMatchesBaseline("mode_solid", render(withMode(RenderMode::Solid)));
}

TEST_F(RendererImageTest, SolidWireframeModeDrawsEdgesOverClay)
{
    load(modesScene());
    expectMatchesBaseline("mode_solid_wireframe", render(withMode(RenderMode::SolidWireframe)));
}

TEST_F(RendererImageTest, WireframeModeShowsHiddenEdges)
{
    load(modesScene());
    expectMatchesBaseline("mode_wireframe", render(withMode(RenderMode::Wireframe)));
}

TEST_F(RendererImageTest, PointsModeDrawsVertices)
{
    load(modesScene());
    expectMatchesBaseline("mode_points", render(withMode(RenderMode::Points)));
}

TEST_F(RendererImageTest, OpaqueSurfaceShowsThroughTransparentOne)
{
    load(transparencyScene());
    const Image image = render(withMode(RenderMode::Textured));
    expectMatchesBaseline("transparency", image);
    // In front of the red wall, the blue glass: both contribute.
    const glm::ivec4 c = image.at(kWidth / 2, kHeight / 2);
    EXPECT_GT(c.r, 60) << "the opaque wall does not show through";
    EXPECT_GT(c.b, 60) << "the transparent sphere is not drawn";
}

TEST_F(RendererImageTest, IsolatedSurfaceIsTheOnlyOneDrawn)
{
    load(threeSpheres());
    RenderSettings s = withMode(RenderMode::Solid);
    const Image background = render([] {
        RenderSettings none;
        none.hiddenSurfaces = {true, true, true};
        return none;
    }());
    s.isolatedSurface = 1;
    const Image image = render(s);
    expectMatchesBaseline("isolated_surface", image);
    const glm::ivec2 left = project({-0.9f, 0.0f, 0.4f}), middle = project({0.0f, 0.0f, 0.4f});
    EXPECT_EQ(image.at(left.x, left.y), background.at(left.x, left.y));
    EXPECT_NE(image.at(middle.x, middle.y), background.at(middle.x, middle.y));
}

TEST_F(RendererImageTest, HiddenSurfacesAreNotDrawn)
{
    load(threeSpheres());
    RenderSettings s = withMode(RenderMode::Textured);
    s.hiddenSurfaces = {true, false};  // the third is missing from the list: visible
    const Image image = render(s);
    expectMatchesBaseline("hidden_surfaces", image);
    RenderSettings none;
    none.hiddenSurfaces = {true, true, true};
    const Image background = render(none);
    const glm::ivec2 left = project({-0.9f, 0.0f, 0.4f}), right = project({0.9f, 0.0f, 0.4f});
    EXPECT_EQ(image.at(left.x, left.y), background.at(left.x, left.y));
    EXPECT_NE(image.at(right.x, right.y), background.at(right.x, right.y));
}

TEST_F(RendererImageTest, MarkersOfEveryKind)
{
    load(headScene());
    RenderSettings s = withMode(RenderMode::Solid);
    s.pulsePhase = 0.25f;
    const std::vector<Marker> markers = everyKind();
    expectMatchesBaseline("markers_kinds", render(s, markers));
}

TEST_F(RendererImageTest, LipMarkersAreSmallAndDoubtfulOnesStandOut)
{
    load(headScene());
    // A row of upper-lip discs, a row of lower-lip discs, doubtful diamonds between them, two of them selected.
    std::vector<Marker> markers;
    for (int i = 0; i < 9; ++i) {
        const float x = -0.4f + 0.1f * float(i);
        const auto at = [x](float y) { return glm::vec3(x, y, std::sqrt(1.0f - x * x - y * y)); };
        markers.push_back({at(0.12f), MarkerKind::LipUpper, ""});
        markers.push_back({at(-0.12f), MarkerKind::LipLower, ""});
        if (i % 3 == 1)
            markers.push_back({at(0.0f), MarkerKind::LipDoubtful, ""});
        if (i == 4 || i == 1)
            markers.push_back({at(0.0f), MarkerKind::Selected, ""});
    }
    expectMatchesBaseline("markers_lips", render(withMode(RenderMode::Solid), markers));
}

TEST_F(RendererImageTest, ClipPlaneCutsAwayTheUpperHalf)
{
    load(headScene());
    RenderSettings s = withMode(RenderMode::SolidWireframe);
    s.clipPlane = {0.0f, -1.0f, 0.0f, 0.1f};  // keeps y < 0.1
    const Image clipped = render(s);
    expectMatchesBaseline("clip_plane", clipped);
}

TEST_F(RendererImageTest, MarkersOnTexturedSkin)
{
    load(headScene());
    const std::vector<Marker> markers = everyKind();
    expectMatchesBaseline("markers_textured", render(withMode(RenderMode::Textured), markers));
}

TEST_F(RendererImageTest, MarkerLabels)
{
    load(headScene());
    RenderSettings s = withMode(RenderMode::Solid);
    s.markers.labels = true;
    const std::vector<Marker> markers = everyKind();
    expectMatchesBaseline("markers_labels", render(s, markers));
}

TEST_F(RendererImageTest, MarkerBehindSurfaceShowsOnlyInXray)
{
    load(headScene());
    const std::vector<Marker> behind = {{{0.0f, 0.0f, -1.0f}, MarkerKind::Defined, "1.1"},
                                        {{0.3f, 0.2f, std::sqrt(1.0f - 0.13f)}, MarkerKind::Defined, "2.2"}};
    RenderSettings s = withMode(RenderMode::Solid);
    s.markers.labels = true;
    const Image plain = render(s);
    const Image hidden = render(s, behind);
    s.xray = true;
    const Image xray = render(s, behind);
    expectMatchesBaseline("markers_no_xray", hidden);
    expectMatchesBaseline("markers_xray", xray);
    const glm::ivec2 centre = project({0.0f, 0.0f, 1.0f});
    EXPECT_EQ(hidden.at(centre.x, centre.y), plain.at(centre.x, centre.y)) << "a hidden marker shows";
    EXPECT_NE(xray.at(centre.x, centre.y), plain.at(centre.x, centre.y)) << "x-ray does not show the marker";
    const glm::ivec2 front = project(behind[1].position);
    EXPECT_NE(hidden.at(front.x, front.y), plain.at(front.x, front.y)) << "a marker on the front is hidden";
}

TEST_F(RendererImageTest, MarkerOnTopShowsBehindSurfaceWithoutXray)
{
    // A posed face's tear: its marker lies where the torn skin folds over it, and is drawn all the same, whole and
    // in its own colour (x-ray would only half show it); a marker beside it that is not on top stays hidden.
    load(headScene());
    const std::vector<Marker> behind = {{{0.0f, 0.0f, -1.0f}, MarkerKind::Attention, {}, true},
                                        {{0.0f, 0.3f, -std::sqrt(1.0f - 0.09f)}, MarkerKind::Attention, {}}};
    const RenderSettings s = withMode(RenderMode::Solid);
    const Image plain = render(s);
    const Image drawn = render(s, behind);
    const glm::ivec2 centre = project({0.0f, 0.0f, 1.0f});
    EXPECT_TRUE(differsAt(drawn, plain, centre.x, centre.y)) << "the marker on top is hidden by the surface";
    const glm::ivec4 at = drawn.at(centre.x, centre.y);
    const glm::vec4 red = s.markers.attention;
    EXPECT_NEAR(float(at.r) / 255.0f, red.r, 0.08f) << "not the attention colour";
    EXPECT_NEAR(float(at.g) / 255.0f, red.g, 0.08f) << "not the attention colour";
    EXPECT_NEAR(float(at.b) / 255.0f, red.b, 0.08f) << "not the attention colour";
    const glm::ivec2 other = project({0.0f, 0.3f, std::sqrt(1.0f - 0.09f)});
    EXPECT_FALSE(differsAt(drawn, plain, other.x, other.y)) << "a marker not on top shows through";
}

TEST_F(RendererImageTest, DevicePixelRatioScalesMarkers)
{
    load(headScene());
    RenderSettings s = withMode(RenderMode::Solid);
    s.markers.size = 10.0f;
    const std::vector<Marker> one = {{{0.0f, 0.0f, 1.0f}, MarkerKind::Defined, ""}};
    const Image plain = render(s);
    const Image single = render(s, one, 1.0f);
    const Image doubled = render(s, one, 2.0f);
    // The picture adds a label and a current marker, both at twice the size.
    s.markers.labels = true;
    const std::vector<Marker> two = {{{0.0f, 0.0f, 1.0f}, MarkerKind::Defined, "8.3"},
                                     {{0.0f, 0.5f, std::sqrt(0.75f)}, MarkerKind::Current, "4.1"}};
    expectMatchesBaseline("markers_dpr2", render(s, two, 2.0f));
    const int y = project(one[0].position).y;
    const int w1 = changedRun(single, plain, y), w2 = changedRun(doubled, plain, y);
    EXPECT_GE(w1, 10);
    EXPECT_LE(w1, 15);
    EXPECT_NEAR(double(w2) / double(w1), 2.0, 0.2) << w1 << " vs " << w2 << " pixels";
}

TEST_F(RendererImageTest, BackFacesAreLitLikeFronts)
{
    // One quad facing +z, seen from the front and from the back: two-sided lighting, no culling.
    load(
        "#VRML V2.0 utf8\nShape { appearance Appearance { material Material { diffuseColor 0.8 0.5 0.3 } }\n"
        "geometry IndexedFaceSet { solid TRUE coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
        "coordIndex [ 0 1 2 3 -1 ] } }\n");
    const Image front = render(withMode(RenderMode::Textured));
    m_camera.setPreset(ViewPreset::Back);
    const Image back = render(withMode(RenderMode::Textured));
    const glm::ivec4 f = front.at(kWidth / 2, kHeight / 2), b = back.at(kWidth / 2, kHeight / 2);
    EXPECT_GT(b.r, 120) << "the back face is dark";
    EXPECT_NEAR(b.r, f.r, 40);
    EXPECT_NEAR(b.g, f.g, 40);
}

TEST_F(RendererImageTest, TextureImageRowsGoFromTheTop)
{
    // An image texture the caller decoded: red top row, blue bottom row; unlit (no Material), so exact.
    TextureImage image{2, 2, {255, 0, 0, 255, 255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255}};
    std::vector<TextureImage> textures;
    textures.push_back(image);
    load(
        "#VRML V2.0 utf8\nShape { appearance Appearance { texture ImageTexture { url \"missing.png\" repeatS FALSE "
        "repeatT FALSE } }\ngeometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
        "coordIndex [ 0 1 2 3 -1 ] texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } }\n",
        textures);
    const Image out = render(withMode(RenderMode::Textured));
    const glm::ivec2 top = project({0.0f, 0.8f, 0.0f}), bottom = project({0.0f, -0.8f, 0.0f});
    EXPECT_GT(out.at(top.x, top.y).r, 200);
    EXPECT_LT(out.at(top.x, top.y).b, 60);
    EXPECT_GT(out.at(bottom.x, bottom.y).b, 200);
    EXPECT_LT(out.at(bottom.x, bottom.y).r, 60);
}

TEST_F(RendererImageTest, ReadDepthAndPixels)
{
    load(headScene());
    const Image image = render(withMode(RenderMode::Solid));
    EXPECT_EQ(image.rgba.size(), std::size_t(kWidth) * kHeight * 4);
    EXPECT_LT(m_renderer->readDepth(kWidth / 2, kHeight / 2), 1.0f);
    EXPECT_GT(m_renderer->readDepth(kWidth / 2, kHeight / 2), 0.0f);
    EXPECT_EQ(m_renderer->readDepth(2, 2), 1.0f);
    EXPECT_EQ(m_renderer->readDepth(-1, 5), 1.0f);
    // Rows from the top: the sphere's top edge is near the top of the image, the background above it.
    const glm::ivec2 top = project({0.0f, 0.9f, 0.3f});
    EXPECT_LT(m_renderer->readDepth(top.x, top.y), 1.0f);
    EXPECT_EQ(m_renderer->readDepth(top.x, 1), 1.0f);
    // Wireframe writes no depth: every vertex can be picked.
    render(withMode(RenderMode::Wireframe));
    EXPECT_EQ(m_renderer->readDepth(kWidth / 2, kHeight / 2), 1.0f);
}

TEST_F(RendererImageTest, ReleaseThenDestroyDoesNotTouchGl)
{
    load(headScene());
    render(withMode(RenderMode::Solid));
    m_renderer->releaseGL();
    EXPECT_TRUE(m_renderer->readPixels(Viewport{kWidth, kHeight, 1.0f}).empty());
    EXPECT_EQ(m_renderer->readDepth(10, 10), 1.0f);
    m_renderer.reset();
}

TEST_F(RendererImageTest, EmptySceneDrawsBackground)
{
    m_renderer->setScene(nullptr);
    const Image image = render(RenderSettings{});
    const glm::ivec4 top = image.at(kWidth / 2, 0), bottom = image.at(kWidth / 2, kHeight - 1);
    EXPECT_GT(top.r, bottom.r) << "the gradient runs from the lighter top to the darker bottom";
    EXPECT_EQ(top.a, 255);
}

}  // namespace
}  // namespace fdp::render
