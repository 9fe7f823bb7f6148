#include "assimp_material.h"

#include "image/png_io.h"
#include "vrml/url.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/texture.h>
#include <glm/common.hpp>

#include <algorithm>
#include <cstring>

namespace fdp::import {

namespace {

glm::vec3 colorOr(const aiMaterial& m, const char* key, unsigned type, unsigned index, glm::vec3 fallback)
{
    aiColor4D c;
    if (m.Get(key, type, index, c) != AI_SUCCESS)
        return fallback;
    return glm::clamp(glm::vec3(c.r, c.g, c.b), glm::vec3(0.0f), glm::vec3(1.0f));
}

// Embedded textures are stored top row first (PNG, aiTexel arrays); PixelTexture wants the bottom row first.
void flipInto(const image::TextureImage& image, vrml::Texture& texture)
{
    texture.width = image.width;
    texture.height = image.height;
    texture.pixels.resize(image.rgba.size());
    const std::size_t row = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        std::memcpy(texture.pixels.data() + std::size_t(image.height - 1 - y) * row,
                    image.rgba.data() + std::size_t(y) * row, row);
}

bool decodeEmbedded(const aiTexture& embedded, image::TextureImage& image, std::string& problem)
{
    if (embedded.mHeight == 0) {
        const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(embedded.pcData),
                                                  embedded.mWidth);
        if (!image::looksLikePng(bytes)) {
            problem = std::string("the embedded texture is ") +
                      (embedded.achFormatHint[0] ? embedded.achFormatHint : "not PNG") +
                      "; fdpedit decodes embedded PNG only (save the texture as a file beside the model)";
            return false;
        }
        return image::decodePng(bytes, image, &problem);
    }
    constexpr unsigned kMaxSide = 16384;
    if (embedded.mWidth > kMaxSide || embedded.mHeight > kMaxSide) {
        problem = "the embedded texture is larger than 16384x16384";
        return false;
    }
    image.width = int(embedded.mWidth);
    image.height = int(embedded.mHeight);
    image.rgba.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
    for (std::size_t i = 0; i < std::size_t(image.width) * std::size_t(image.height); ++i) {
        const aiTexel& t = embedded.pcData[i];
        std::uint8_t* out = &image.rgba[4 * i];
        out[0] = t.r;
        out[1] = t.g;
        out[2] = t.b;
        out[3] = t.a;
    }
    return true;
}

}  // namespace

vrml::Material materialOf(const aiMaterial& m)
{
    vrml::Material out;
    out.diffuseColor = colorOr(m, AI_MATKEY_COLOR_DIFFUSE, colorOr(m, AI_MATKEY_BASE_COLOR, out.diffuseColor));
    out.specularColor = colorOr(m, AI_MATKEY_COLOR_SPECULAR, out.specularColor);
    out.emissiveColor = colorOr(m, AI_MATKEY_COLOR_EMISSIVE, out.emissiveColor);
    float shininess = 0.0f;
    if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS)
        out.shininess = std::clamp(shininess / 128.0f, 0.0f, 1.0f);
    float opacity = 1.0f;
    if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS)
        out.transparency = std::clamp(1.0f - opacity, 0.0f, 1.0f);
    return out;
}

bool textureOf(const aiScene& scene, const aiMaterial& material, const std::string& modelPath, vrml::Texture& texture,
               vrml::Diagnostics& diagnostics)
{
    aiTextureType type = aiTextureType_DIFFUSE;
    if (material.GetTextureCount(type) == 0)
        type = aiTextureType_BASE_COLOR;
    if (material.GetTextureCount(type) == 0)
        return false;
    aiString name;
    aiTextureMapMode modes[2] = {aiTextureMapMode_Wrap, aiTextureMapMode_Wrap};
    if (material.GetTexture(type, 0, &name, nullptr, nullptr, nullptr, nullptr, modes) != AI_SUCCESS)
        return false;
    texture = vrml::Texture{};
    texture.repeatS = modes[0] != aiTextureMapMode_Clamp && modes[0] != aiTextureMapMode_Decal;
    texture.repeatT = modes[1] != aiTextureMapMode_Clamp && modes[1] != aiTextureMapMode_Decal;
    const std::string url = name.C_Str();
    if (const aiTexture* embedded = scene.GetEmbeddedTexture(name.C_Str())) {
        std::string problem;
        image::TextureImage image;
        if (!decodeEmbedded(*embedded, image, problem)) {
            diagnostics.push_back({vrml::Severity::Warning,
                                   modelPath,
                                   {},
                                   "texture '" + url + "' not used: " + problem + "; the surface is drawn untextured"});
            return false;
        }
        flipInto(image, texture);
        return true;
    }
    texture.urls = {url};
    const vrml::ResolvedUrl resolved = vrml::resolveUrl(url, modelPath);
    if (resolved.remote)
        diagnostics.push_back({vrml::Severity::Warning,
                               modelPath,
                               {},
                               "texture url '" + url + "' is not fetched: fdpedit never reads from the network"});
    else if (resolved.path.empty())
        diagnostics.push_back({vrml::Severity::Warning, modelPath, {}, "texture not found: '" + url + "'"});
    texture.path = resolved.path;
    return true;
}

}  // namespace fdp::import
