#include "mesh_lod.h"

#include "vrml/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace fdp::render {

namespace {

// What groups render vertices into one cluster: the grid cell (20 bits an axis), the normal's direction class and
// the texture-space bin.
struct ClusterKey {
    std::uint64_t cell = 0;
    std::uint32_t group = 0;
    bool operator==(const ClusterKey&) const = default;
};

// Open addressing with linear probing: cluster keys to cluster numbers. A face scan has hundreds of thousands of
// clusters, where std::unordered_map's node per entry would cost more than the clustering itself.
class ClusterTable {
public:
    explicit ClusterTable(std::size_t expected) { resize(std::bit_ceil(std::max<std::size_t>(expected * 2, 1024))); }

    // The key's cluster number, a new one (`size()` before the call) when the key was not there.
    std::uint32_t find(const ClusterKey& key)
    {
        if (2 * (m_size + 1) > m_slots.size())
            resize(m_slots.size() * 2);
        std::size_t i = slot(key);
        while (m_slots[i].value != kEmpty) {
            if (m_slots[i].key == key)
                return m_slots[i].value;
            i = (i + 1) & m_mask;
        }
        m_slots[i] = {key, std::uint32_t(m_size)};
        return std::uint32_t(m_size++);
    }
    std::size_t size() const { return m_size; }

private:
    static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
    struct Slot {
        ClusterKey key;
        std::uint32_t value = kEmpty;
    };

    std::size_t slot(const ClusterKey& key) const
    {
        std::uint64_t h = key.cell * 0x9E3779B97F4A7C15ull ^ (std::uint64_t(key.group) * 0xC2B2AE3D27D4EB4Full);
        h ^= h >> 29;
        return std::size_t(h) & m_mask;
    }
    void resize(std::size_t slots)
    {
        std::vector<Slot> old = std::move(m_slots);
        m_slots.assign(slots, Slot{});
        m_mask = slots - 1;
        for (const Slot& s : old) {
            if (s.value == kEmpty)
                continue;
            std::size_t i = slot(s.key);
            while (m_slots[i].value != kEmpty)
                i = (i + 1) & m_mask;
            m_slots[i] = s;
        }
    }

    std::vector<Slot> m_slots;
    std::size_t m_mask = 0;
    std::size_t m_size = 0;
};

// One of six: the axis the normal leans on most, and its sign. Sheets facing apart (upper and lower lip, an
// eyelid and the eyeball under it) never share a class where they lie close.
std::uint32_t normalClass(const glm::vec3& n)
{
    const glm::vec3 a = glm::abs(n);
    if (a.x >= a.y && a.x >= a.z)
        return n.x < 0.0f ? 1u : 0u;
    if (a.y >= a.z)
        return n.y < 0.0f ? 3u : 2u;
    return n.z < 0.0f ? 5u : 4u;
}

// Texture space in bins of a sixteenth: the two sides of a seam lie far apart in it.
std::uint32_t uvBin(const glm::vec2& uv)
{
    const auto bin = [](float t) {
        const float scaled = std::clamp(t * 16.0f, -2048.0f, 2047.0f);
        return std::uint32_t(std::int32_t(std::floor(scaled)) & 0xFFF);
    };
    return bin(uv.x) | (bin(uv.y) << 12);
}

struct Clustering {
    std::vector<std::uint32_t> clusterOf;       // per render vertex; kNone when it has no valid position
    std::vector<std::uint32_t> representative;  // per cluster: the render vertex nearest its cell's centre
};
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

Clustering cluster(const vrml::Surface& s, const glm::vec3& origin, float cellSize, std::size_t expectedClusters,
                   bool textured)
{
    const vrml::RenderMesh& r = s.render;
    const std::size_t n = r.positionOf.size();
    const bool normals = r.normals.size() == n;
    const bool uvs = textured && r.texCoords.size() == n;
    constexpr float kMaxCell = float((1u << 20) - 1);
    Clustering c;
    c.clusterOf.assign(n, kNone);
    std::vector<float> nearest;
    c.representative.reserve(expectedClusters);
    nearest.reserve(expectedClusters);
    ClusterTable table(expectedClusters);
    const float inverse = 1.0f / cellSize;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t p = r.positionOf[i];
        if (p >= s.positions.size())
            continue;
        const glm::vec3 g = glm::clamp((s.positions[p] - origin) * inverse, glm::vec3(0.0f), glm::vec3(kMaxCell));
        const glm::vec3 cell = glm::floor(g);
        ClusterKey key;
        key.cell = std::uint64_t(cell.x) | (std::uint64_t(cell.y) << 20) | (std::uint64_t(cell.z) << 40);
        key.group = (normals ? normalClass(r.normals[i]) : 0u) | (uvs ? uvBin(r.texCoords[i]) << 3 : 0u);
        const std::uint32_t id = table.find(key);
        const glm::vec3 offset = g - cell - glm::vec3(0.5f);
        const float distance = glm::dot(offset, offset);
        if (id == c.representative.size()) {
            c.representative.push_back(std::uint32_t(i));
            nearest.push_back(distance);
        } else if (distance < nearest[id]) {
            c.representative[id] = std::uint32_t(i);
            nearest[id] = distance;
        }
        c.clusterOf[i] = id;
    }
    return c;
}

// The triangles whose corners lie in three different clusters, on the clusters' representatives. A collapsed
// triangle that turned over (its corners' normals face away from its own) is a fold where clusters meet: it is
// dropped, as the triangles around it cover the place.
std::vector<std::uint32_t> collapse(const vrml::Surface& s, const Clustering& c)
{
    const vrml::RenderMesh& r = s.render;
    std::vector<std::uint32_t> out;
    const std::size_t n = c.clusterOf.size();
    const bool normals = r.normals.size() == n;
    for (const vrml::Triangle& t : s.renderTriangles()) {
        if (t.v[0] >= n || t.v[1] >= n || t.v[2] >= n)
            continue;
        const std::uint32_t a = c.clusterOf[t.v[0]], b = c.clusterOf[t.v[1]], d = c.clusterOf[t.v[2]];
        if (a == kNone || b == kNone || d == kNone || a == b || b == d || a == d)
            continue;
        const std::uint32_t ra = c.representative[a], rb = c.representative[b], rd = c.representative[d];
        if (normals) {
            const glm::vec3& pa = s.positions[r.positionOf[ra]];
            const glm::vec3 facing = glm::cross(s.positions[r.positionOf[rb]] - pa, s.positions[r.positionOf[rd]] - pa);
            if (glm::dot(facing, r.normals[ra] + r.normals[rb] + r.normals[rd]) < 0.0f)
                continue;
        }
        out.insert(out.end(), {ra, rb, rd});
    }
    return out;
}

}  // namespace

CoarseTriangles clusterSurface(const vrml::Surface& s, std::size_t targetTriangles, bool textured)
{
    const vrml::RenderMesh& r = s.render;
    const std::size_t n = r.positionOf.size();
    if (targetTriangles == 0 || s.renderTriangles().size() <= 2 * targetTriangles)
        return {};

    // The grid from the surface's area: a surface crosses about 1.5 cells of edge c per c^2 of its area (a plane
    // at a random angle), and a cluster keeps about two triangles, so c^2 = 3 * area / target.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    double area = 0.0;
    const auto position = [&](std::uint32_t v) -> const glm::vec3* {
        if (v >= n || r.positionOf[v] >= s.positions.size())
            return nullptr;
        return &s.positions[r.positionOf[v]];
    };
    for (const vrml::Triangle& t : s.renderTriangles()) {
        const glm::vec3 *a = position(t.v[0]), *b = position(t.v[1]), *c = position(t.v[2]);
        if (!a || !b || !c)
            continue;
        area += 0.5 * double(glm::length(glm::cross(*b - *a, *c - *a)));
        lo = glm::min(lo, glm::min(*a, glm::min(*b, *c)));
        hi = glm::max(hi, glm::max(*a, glm::max(*b, *c)));
    }
    if (!(area > 0.0) || !std::isfinite(area))
        return {};
    const float extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    float cellSize = float(std::sqrt(3.0 * area / double(targetTriangles)));
    cellSize = std::max(cellSize, extent / float((1u << 20) - 2));

    // The estimate holds within a few tens of percent on a smooth scan; a folded or very uneven surface can miss
    // by more, so correct the cell and cluster again, a few times at most.
    CoarseTriangles result;
    for (int attempt = 0; attempt < 4; ++attempt) {
        const Clustering c = cluster(s, lo, cellSize, targetTriangles, textured);
        std::vector<std::uint32_t> indices = collapse(s, c);
        const double ratio = double(indices.size() / 3) / double(targetTriangles);
        result.indices = std::move(indices);
        result.cellSize = cellSize;
        if (ratio >= 0.5 && ratio <= 2.0)
            break;
        cellSize *= float(std::sqrt(std::clamp(ratio, 0.05, 20.0)));
    }
    if (result.indices.size() / 3 * 2 > s.renderTriangles().size())
        return {};  // no real saving: draw the surface itself
    return result;
}

}  // namespace fdp::render
