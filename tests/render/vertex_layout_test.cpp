// The triangles' vertex buffer carries the texture coordinate and the colour only when a surface has them
// (src/render/gpu_mesh.cpp): these render a square facing the camera with a Color node, a texture, or both, in
// textured mode, and check the colour that reaches its middle, so an attribute read from the wrong offset shows.
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace fdp::render {
namespace {

constexpr int kSize = 64;

// A unit square in the z = 0 plane, two triangles, with the given appearance and extra IndexedFaceSet fields.
std::string square(const std::string& appearance, const std::string& fields)
{
    return "#VRML V2.0 utf8\nShape {\n  appearance Appearance { " + appearance +
           " }\n  geometry IndexedFaceSet {\n    solid FALSE\n"
           "    coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
           "    coordIndex [ 0 1 2 -1 0 2 3 -1 ]\n" +
           fields + "  }\n}\n";
}

const std::string kRed = "color Color { color [ 1 0 0, 1 0 0, 1 0 0, 1 0 0 ] }\n";
const std::string kTexCoords = "texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] }\n";
const std::string kMaterial = "material Material { diffuseColor 1 1 1 }";

// The RGBA of the middle pixel of the scene rendered lit and textured, front view.
std::vector<int> middlePixel(const std::string& text)
{
    std::string error;
    auto context = OsMesaContext::create(kSize, kSize, &error);
    EXPECT_TRUE(context) << error;
    if (!context)
        return {};
    auto renderer = Renderer::create(OsMesaContext::procAddress(), &error);
    EXPECT_TRUE(renderer) << error;
    if (!renderer)
        return {};
    const vrml::LoadResult loaded = vrml::loadText(text, "square.wrl");
    EXPECT_TRUE(loaded.ok()) << loaded.errorMessage();
    if (!loaded.ok())
        return {};
    renderer->setScene(&*loaded.scene);
    Camera camera;
    camera.frame(glm::vec3(-1.0f, -1.0f, -0.1f), glm::vec3(1.0f, 1.0f, 0.1f));
    const Viewport viewport{kSize, kSize, 1.0f};
    RenderSettings settings;
    settings.mode = RenderMode::Textured;
    renderer->render(camera, viewport, settings, {});
    const std::vector<std::uint8_t> rgba = renderer->readPixels(viewport);
    EXPECT_EQ(rgba.size(), std::size_t(kSize * kSize * 4));
    if (rgba.size() != std::size_t(kSize * kSize * 4))
        return {};
    const std::size_t at = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
    return {rgba[at], rgba[at + 1], rgba[at + 2], rgba[at + 3]};
}

TEST(VertexLayout, ColorNodeWithoutTextureColoursTheSurface)
{
    const std::vector<int> p = middlePixel(square(kMaterial, kRed));
    ASSERT_EQ(p.size(), 4u);
    EXPECT_GT(p[0], 100);
    EXPECT_LT(p[1], p[0] / 3);
    EXPECT_LT(p[2], p[0] / 3);
}

TEST(VertexLayout, GreyTextureModulatesTheColorNode)
{
    // A 1x1 light grey intensity texture: VRML97 multiplies it with the vertex colours, which then sit after the
    // texture coordinate in the buffer.
    const std::string grey = kMaterial + " texture PixelTexture { image 1 1 1 0xE0 }";
    const std::vector<int> p = middlePixel(square(grey, kRed + kTexCoords));
    ASSERT_EQ(p.size(), 4u);
    EXPECT_GT(p[0], 80);
    EXPECT_LT(p[1], p[0] / 3);
    EXPECT_LT(p[2], p[0] / 3);
}

TEST(VertexLayout, RgbTextureReplacesTheColorNode)
{
    // Left half blue, right half green (8 texels, so linear filtering keeps a quarter of the square pure on each
    // side): green on the right only if the texture coordinates are read from their place.
    const std::string texture = kMaterial +
                                " texture PixelTexture { image 8 1 3 0x0000FF 0x0000FF 0x0000FF "
                                "0x0000FF 0x00FF00 0x00FF00 0x00FF00 0x00FF00 }";
    const std::string text = square(texture, kRed + kTexCoords);
    std::string error;
    auto context = OsMesaContext::create(kSize, kSize, &error);
    ASSERT_TRUE(context) << error;
    auto renderer = Renderer::create(OsMesaContext::procAddress(), &error);
    ASSERT_TRUE(renderer) << error;
    const vrml::LoadResult loaded = vrml::loadText(text, "square.wrl");
    ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
    renderer->setScene(&*loaded.scene);
    Camera camera;
    camera.frame(glm::vec3(-1.0f, -1.0f, -0.1f), glm::vec3(1.0f, 1.0f, 0.1f));
    const Viewport viewport{kSize, kSize, 1.0f};
    RenderSettings settings;
    settings.mode = RenderMode::Textured;
    renderer->render(camera, viewport, settings, {});
    const std::vector<std::uint8_t> rgba = renderer->readPixels(viewport);
    ASSERT_EQ(rgba.size(), std::size_t(kSize * kSize * 4));
    const auto pixel = [&](int x, int y) { return &rgba[(std::size_t(y) * kSize + std::size_t(x)) * 4]; };
    const std::uint8_t* left = pixel(kSize / 2 - 10, kSize / 2);
    const std::uint8_t* right = pixel(kSize / 2 + 10, kSize / 2);
    EXPECT_GT(left[2], 100);
    EXPECT_LT(left[0], 60);
    EXPECT_LT(left[1], 60);
    EXPECT_GT(right[1], 100);
    EXPECT_LT(right[0], 60);
    EXPECT_LT(right[2], 60);
}

}  // namespace
}  // namespace fdp::render
