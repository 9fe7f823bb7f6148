#include "mesh_numbering.h"

#include <bit>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace fdp::import {

namespace {

// Exact comparison, except that -0 and +0 are one position (they are the same point to an artist).
std::uint32_t bitsOf(float f) { return f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f); }

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
    std::size_t operator()(const PositionKey& k) const
    {
        std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 29) + k.y * 0xBF58476D1CE4E5B9ull;
        h ^= (h >> 31) + k.z * 0x94D049BB133111EBull;
        return std::size_t(h ^ (h >> 32));
    }
};

PositionKey keyOf(const glm::vec3& p) { return {bitsOf(p.x), bitsOf(p.y), bitsOf(p.z)}; }

template <typename T>
bool sameBits(std::span<const T> values, std::size_t a, std::size_t b)
{
    return values.empty() || std::memcmp(&values[a], &values[b], sizeof(T)) == 0;
}

}  // namespace

std::size_t numberSurface(const MeshVertices& mesh, vrml::Surface& surface)
{
    const std::size_t n = mesh.positions.size();
    const bool hasNormals = mesh.normals.size() == n;
    const bool hasUv = mesh.texCoords.size() == n && n > 0;
    const bool hasColor = mesh.colors.size() == n && n > 0;

    // Input vertex -> numbered position, in first-appearance order.
    std::vector<std::uint32_t> positionOfInput(n);
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> positionIndex;
    positionIndex.reserve(n);
    surface.positions.clear();
    for (std::size_t i = 0; i < n; ++i) {
        const auto [it, added] =
            positionIndex.try_emplace(keyOf(mesh.positions[i]), std::uint32_t(surface.positions.size()));
        if (added)
            surface.positions.push_back(mesh.positions[i]);
        positionOfInput[i] = it->second;
    }

    // Input vertex -> render vertex: the first input vertex of its position with the same attributes. The
    // candidates of a position are chained, so the search stays local.
    const std::span<const glm::vec3> normals = hasNormals ? mesh.normals : std::span<const glm::vec3>();
    const std::span<const glm::vec2> uvs = hasUv ? mesh.texCoords : std::span<const glm::vec2>();
    const std::span<const glm::vec4> colors = hasColor ? mesh.colors : std::span<const glm::vec4>();
    constexpr std::uint32_t kNone = ~0u;
    std::vector<std::uint32_t> head(surface.positions.size(), kNone), next, firstInput;
    std::vector<std::uint32_t> renderOfInput(n, kNone);
    vrml::RenderMesh& r = surface.render;
    r = vrml::RenderMesh{};
    const auto renderVertex = [&](std::uint32_t input) {
        if (renderOfInput[input] != kNone)
            return renderOfInput[input];
        const std::uint32_t pos = positionOfInput[input];
        std::uint32_t found = kNone;
        for (std::uint32_t rv = head[pos]; rv != kNone && found == kNone; rv = next[rv]) {
            const std::uint32_t other = firstInput[rv];
            if (sameBits(normals, input, other) && sameBits(uvs, input, other) && sameBits(colors, input, other))
                found = rv;
        }
        if (found == kNone) {
            found = std::uint32_t(r.positionOf.size());
            r.positionOf.push_back(pos);
            firstInput.push_back(input);
            next.push_back(head[pos]);
            head[pos] = found;
            r.normals.push_back(hasNormals ? mesh.normals[input] : glm::vec3(0.0f, 0.0f, 1.0f));
            if (hasUv)
                r.texCoords.push_back(mesh.texCoords[input]);
            if (hasColor)
                r.colors.push_back(mesh.colors[input]);
        }
        return renderOfInput[input] = found;
    };

    std::size_t dropped = 0;
    surface.triangles.clear();
    surface.triangles.reserve(mesh.triangles.size());
    r.triangles.reserve(mesh.triangles.size());
    for (const vrml::Triangle& t : mesh.triangles) {
        if (t.v[0] >= n || t.v[1] >= n || t.v[2] >= n) {
            ++dropped;
            continue;
        }
        vrml::Triangle numbered{}, rendered{};
        for (int c = 0; c < 3; ++c) {
            numbered.v[c] = positionOfInput[t.v[c]];
            rendered.v[c] = renderVertex(t.v[c]);
        }
        surface.triangles.push_back(numbered);
        r.triangles.push_back(rendered);
    }
    return dropped;
}

}  // namespace fdp::import
