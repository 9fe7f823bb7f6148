#include "gltf_document.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace fdp::motion::gltf {

namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;

template <typename T>
std::span<const std::uint8_t> bytesOf(std::span<const T> values)
{
    return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size_bytes()};
}

// Component-wise min and max of `n`-component values.
std::pair<nlohmann::json, nlohmann::json> bounds(const float* data, std::size_t count, int n)
{
    std::vector<float> lo(std::size_t(n), std::numeric_limits<float>::max());
    std::vector<float> hi(std::size_t(n), std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < n; ++c) {
            lo[std::size_t(c)] = std::min(lo[std::size_t(c)], data[i * std::size_t(n) + std::size_t(c)]);
            hi[std::size_t(c)] = std::max(hi[std::size_t(c)], data[i * std::size_t(n) + std::size_t(c)]);
        }
    return {nlohmann::json(lo), nlohmann::json(hi)};
}

int accessor(Document& d, std::span<const std::uint8_t> bytes, std::size_t count, const char* type, int component,
             int target, const float* minMaxOf, int n)
{
    nlohmann::json a = {
        {"bufferView", d.bufferView(bytes, target)}, {"componentType", component}, {"count", count}, {"type", type}};
    if (minMaxOf && count > 0) {
        auto [lo, hi] = bounds(minMaxOf, count, n);
        a["min"] = std::move(lo);
        a["max"] = std::move(hi);
    }
    return d.add("accessors", std::move(a));
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out.push_back(std::uint8_t(v >> (8 * i)));
}

std::string base64(std::span<const std::uint8_t> bytes)
{
    static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                                (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0u) |
                                (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0u);
        out += kDigits[(n >> 18) & 63];
        out += kDigits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
    }
    return out;
}

}  // namespace

Document::Document()
{
    json = {{"asset", {{"version", "2.0"}, {"generator", "fdpedit (MPEG-4 motion cloning export)"}}},
            {"scene", 0},
            {"scenes", nlohmann::json::array({{{"nodes", nlohmann::json::array()}}})},
            {"nodes", nlohmann::json::array()},
            {"meshes", nlohmann::json::array()}};
}

int Document::add(const char* name, nlohmann::json item)
{
    nlohmann::json& list = json[name];
    if (!list.is_array())
        list = nlohmann::json::array();
    list.push_back(std::move(item));
    return int(list.size()) - 1;
}

int Document::bufferView(std::span<const std::uint8_t> bytes, int target)
{
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if (target != kNoTarget)
        view["target"] = target;
    bin.insert(bin.end(), bytes.begin(), bytes.end());
    return add("bufferViews", std::move(view));
}

int Document::vec3Accessor(std::span<const glm::vec3> values, int target, bool minMax)
{
    return accessor(*this, bytesOf(values), values.size(), "VEC3", kFloat, target, minMax ? &values.data()->x : nullptr,
                    3);
}

int Document::vec2Accessor(std::span<const glm::vec2> values, int target)
{
    return accessor(*this, bytesOf(values), values.size(), "VEC2", kFloat, target, nullptr, 2);
}

int Document::vec4Accessor(std::span<const glm::vec4> values, int target)
{
    return accessor(*this, bytesOf(values), values.size(), "VEC4", kFloat, target, nullptr, 4);
}

int Document::floatAccessor(std::span<const float> values, bool minMax)
{
    return accessor(*this, bytesOf(values), values.size(), "SCALAR", kFloat, kNoTarget,
                    minMax ? values.data() : nullptr, 1);
}

int Document::indexAccessor(std::span<const std::uint32_t> indices)
{
    return accessor(*this, bytesOf(indices), indices.size(), "SCALAR", kUnsignedInt, kElementArrayBuffer, nullptr, 1);
}

std::vector<std::uint8_t> glb(const Document& document)
{
    nlohmann::json json = document.json;
    std::vector<std::uint8_t> bin = document.bin;
    if (!bin.empty())
        json["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
    std::string text = json.dump();
    text.resize((text.size() + 3) / 4 * 4, ' ');
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    std::vector<std::uint8_t> out;
    out.reserve(12 + 8 + text.size() + 8 + bin.size());
    appendU32(out, 0x46546C67u);  // "glTF"
    appendU32(out, 2);
    appendU32(out, std::uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size())));
    appendU32(out, std::uint32_t(text.size()));
    appendU32(out, 0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (!bin.empty()) {
        appendU32(out, std::uint32_t(bin.size()));
        appendU32(out, 0x004E4942u);  // "BIN\0"
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

std::vector<std::uint8_t> gltfText(const Document& document)
{
    nlohmann::json json = document.json;
    if (!document.bin.empty())
        json["buffers"] =
            nlohmann::json::array({{{"byteLength", document.bin.size()},
                                    {"uri", "data:application/octet-stream;base64," + base64(document.bin)}}});
    const std::string text = json.dump(1) + "\n";
    return {text.begin(), text.end()};
}

}  // namespace fdp::motion::gltf
