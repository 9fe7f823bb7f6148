#include "appearance.h"

#include "builder_support.h"
#include "url.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <vector>

namespace fdp::vrml {

namespace {

void readMaterial(const Node& m, Material& material)
{
    auto color = [&](std::string_view name, glm::vec3 fallback) {
        const std::vector<float>* f = m.getFloats(name);
        return f && f->size() == 3 ? glm::clamp(glm::vec3((*f)[0], (*f)[1], (*f)[2]), 0.0f, 1.0f) : fallback;
    };
    material.diffuseColor = color("diffuseColor", material.diffuseColor);
    material.emissiveColor = color("emissiveColor", material.emissiveColor);
    material.specularColor = color("specularColor", material.specularColor);
    material.ambientIntensity = std::clamp(m.getFloat("ambientIntensity", material.ambientIntensity), 0.0f, 1.0f);
    material.shininess = std::clamp(m.getFloat("shininess", material.shininess), 0.0f, 1.0f);
    material.transparency = std::clamp(m.getFloat("transparency", material.transparency), 0.0f, 1.0f);
}

// The first local file of the ImageTexture's urls that exists; remote urls are never fetched.
void readImageTexture(const Node& t, const std::string& modelFile, Texture& texture, Diagnostics& diagnostics)
{
    if (const std::vector<std::string>* urls = t.getStrings("url"))
        texture.urls = *urls;
    bool anyLocal = false;
    for (const std::string& url : texture.urls) {
        const ResolvedUrl r = resolveUrl(url, modelFile);
        anyLocal |= !r.remote;
        if (r.remote) {
            diagnostics.push_back({Severity::Warning, t.file, fieldPos(t, "url"),
                                   "texture url '" + url + "' is not fetched: fdpedit never reads from the network"});
            continue;
        }
        if (!r.path.empty()) {
            texture.path = r.path;
            break;
        }
    }
    if (texture.path.empty() && (anyLocal || texture.urls.empty())) {
        std::string tried;
        for (const std::string& url : texture.urls)
            tried += (tried.empty() ? "'" : ", '") + url + "'";
        diagnostics.push_back({Severity::Warning, t.file, fieldPos(t, "url"),
                               "texture not found: " + (tried.empty() ? std::string("no url given") : tried)});
    }
}

// One SFImage pixel of `comps` components (intensity, intensity and alpha, RGB or RGBA) as RGBA bytes.
void pixelToRgba(std::uint32_t p, int comps, std::uint8_t* out)
{
    switch (comps) {
        case 1:
            out[0] = out[1] = out[2] = std::uint8_t(p);
            out[3] = 255;
            break;
        case 2:
            out[0] = out[1] = out[2] = std::uint8_t(p >> 8);
            out[3] = std::uint8_t(p);
            break;
        case 3:
            out[0] = std::uint8_t(p >> 16);
            out[1] = std::uint8_t(p >> 8);
            out[2] = std::uint8_t(p);
            out[3] = 255;
            break;
        default:
            out[0] = std::uint8_t(p >> 24);
            out[1] = std::uint8_t(p >> 16);
            out[2] = std::uint8_t(p >> 8);
            out[3] = std::uint8_t(p);
            break;
    }
}

// The pixels of a PixelTexture as RGBA; false (texture unchanged) when its image has no valid size.
bool readPixelTexture(const Node& t, Texture& texture)
{
    const std::vector<std::int32_t>* image = t.getInts("image");
    if (!image || image->size() < 3)
        return false;
    const int w = (*image)[0], h = (*image)[1], comps = (*image)[2];
    if (w <= 0 || h <= 0 || comps <= 0)
        return false;
    texture.width = w;
    texture.height = h;
    texture.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
    for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i)
        pixelToRgba(std::uint32_t((*image)[3 + i]), comps, &texture.pixels[4 * i]);
    return true;
}

}  // namespace

void readAppearance(const Node* appearance, const std::string& modelFile, Material& material, bool& hasMaterial,
                    Texture& texture, bool& hasTexture, Diagnostics& diagnostics)
{
    hasMaterial = false;
    hasTexture = false;
    if (!appearance || appearance->type != "Appearance")
        return;
    if (NodePtr m = typedNode(*appearance, "material", "Material", diagnostics)) {
        hasMaterial = true;
        readMaterial(*m, material);
    }
    NodePtr t = appearance->getNode("texture");
    if (!t)
        return;
    texture.repeatS = t->getBool("repeatS", true);
    texture.repeatT = t->getBool("repeatT", true);
    if (t->type == "ImageTexture") {
        hasTexture = true;
        readImageTexture(*t, modelFile, texture, diagnostics);
    } else if (t->type == "PixelTexture") {
        hasTexture = readPixelTexture(*t, texture);
    } else {
        diagnostics.push_back({Severity::Warning, t->file, t->pos, t->type + " is not displayed"});
    }
}

}  // namespace fdp::vrml
