#include "gltf_document.h"

#include "image/binary_file.h"
#include "image/png_io.h"
#include "image/sgi_image.h"

#include <algorithm>
#include <filesystem>

namespace fdp::motion::gltf {

namespace {

constexpr int kRepeat = 10497;
constexpr int kClampToEdge = 33071;
constexpr int kLinear = 9729;
constexpr int kLinearMipmapLinear = 9987;

struct EncodedImage {
    std::vector<std::uint8_t> bytes;
    const char* mimeType = "image/png";
};

bool isJpeg(std::span<const std::uint8_t> b) { return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF; }

// PixelTexture pixels are stored bottom row first; PNG wants the top row first.
bool encodePixelTexture(const vrml::Texture& t, EncodedImage& out, std::string& error)
{
    image::TextureImage img;
    img.width = t.width;
    img.height = t.height;
    const std::size_t row = std::size_t(t.width) * 4;
    if (t.pixels.size() < row * std::size_t(t.height)) {
        error = "the PixelTexture has fewer pixels than its size";
        return false;
    }
    img.rgba.resize(row * std::size_t(t.height));
    for (int y = 0; y < t.height; ++y)
        std::copy_n(t.pixels.begin() + std::ptrdiff_t(row * std::size_t(t.height - 1 - y)), row,
                    img.rgba.begin() + std::ptrdiff_t(row * std::size_t(y)));
    return image::encodePng(img, out.bytes, &error);
}

// The file's bytes when glTF takes them as they are (PNG, JPEG), else the image decoded and encoded as PNG (SGI).
bool encodeTextureFile(const std::string& path, EncodedImage& out, std::string& error)
{
    std::vector<std::uint8_t> bytes;
    if (!image::readBinaryFile(path, bytes, &error))
        return false;
    if (image::looksLikePng(bytes)) {
        out.bytes = std::move(bytes);
        return true;
    }
    if (isJpeg(bytes)) {
        out.bytes = std::move(bytes);
        out.mimeType = "image/jpeg";
        return true;
    }
    if (image::looksLikeSgi(bytes)) {
        image::TextureImage img;
        return image::decodeSgi(bytes, img, &error) && image::encodePng(img, out.bytes, &error);
    }
    error = "not a PNG, JPEG or SGI image";
    return false;
}

// The glTF texture of `surface`, or -1 (with a warning) when its image cannot be embedded.
int addTexture(Document& d, const vrml::Surface& surface, std::map<std::string, int>& images,
               std::vector<std::string>& warnings)
{
    const vrml::Texture& t = surface.texture;
    const std::string key = t.isPixelTexture() ? std::string() : t.path;
    int image = -1;
    if (auto it = images.find(key); !key.empty() && it != images.end()) {
        image = it->second;
    } else {
        EncodedImage encoded;
        std::string error;
        bool ok = false;
        if (t.isPixelTexture())
            ok = encodePixelTexture(t, encoded, error);
        else if (t.path.empty())
            error = "its file was not found";
        else
            ok = encodeTextureFile(t.path, encoded, error);
        if (!ok) {
            const std::string name = t.urls.empty() ? std::string("PixelTexture") : t.urls.front();
            warnings.push_back("surface '" + surface.name + "': texture " + name + " not embedded: " + error);
            return -1;
        }
        image =
            d.add("images", {{"bufferView", d.bufferView(encoded.bytes, kNoTarget)},
                             {"mimeType", encoded.mimeType},
                             {"name", key.empty() ? surface.name : std::filesystem::path(key).filename().string()}});
        if (!key.empty())
            images[key] = image;
    }
    const int sampler = d.add("samplers", {{"magFilter", kLinear},
                                           {"minFilter", kLinearMipmapLinear},
                                           {"wrapS", t.repeatS ? kRepeat : kClampToEdge},
                                           {"wrapT", t.repeatT ? kRepeat : kClampToEdge}});
    return d.add("textures", {{"sampler", sampler}, {"source", image}});
}

}  // namespace

int addMaterial(Document& d, const vrml::Surface& surface, std::map<std::string, int>& images,
                std::vector<std::string>& warnings)
{
    // A Shape without a Material is drawn unlit white in VRML97: white, not metallic, is the closest lit look.
    vrml::Material m = surface.material;
    if (!surface.hasMaterial)
        m = vrml::Material(), m.diffuseColor = glm::vec3(1.0f);
    const float alpha = 1.0f - std::clamp(m.transparency, 0.0f, 1.0f);
    nlohmann::json pbr = {{"baseColorFactor", {m.diffuseColor.r, m.diffuseColor.g, m.diffuseColor.b, alpha}},
                          {"metallicFactor", 0.0},
                          {"roughnessFactor", std::clamp(1.0f - m.shininess, 0.05f, 1.0f)}};
    if (surface.hasTexture) {
        const int texture = addTexture(d, surface, images, warnings);
        if (texture >= 0) {
            pbr["baseColorTexture"] = {{"index", texture}};
            // VRML97 modulates a texture by the diffuse colour only for one-channel images; RGB ones replace it.
            pbr["baseColorFactor"] = {1.0, 1.0, 1.0, alpha};
        }
    }
    nlohmann::json material = {{"name", surface.name}, {"pbrMetallicRoughness", std::move(pbr)}};
    if (m.emissiveColor != glm::vec3(0.0f))
        material["emissiveFactor"] = {m.emissiveColor.r, m.emissiveColor.g, m.emissiveColor.b};
    if (alpha < 1.0f)
        material["alphaMode"] = "BLEND";
    if (!surface.solid)
        material["doubleSided"] = true;
    return d.add("materials", std::move(material));
}

}  // namespace fdp::motion::gltf
