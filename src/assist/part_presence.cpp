#include "part_presence.h"

#include "assist/point_tree.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <numeric>

namespace fdp::assist {

namespace {

// Guide and target vertices sampled, about this many each.
constexpr std::size_t kSamples = 6000;

}  // namespace

PartPresence::PartPresence(const MeshIndex& guide, const std::vector<std::vector<int>>& parts,
                           std::span<const int> surfaces, const MeshIndex& target,
                           const std::function<glm::dvec3(const glm::dvec3&)>& map, float reach)
{
    std::size_t total = 0;
    for (int s : surfaces)
        total += guide.model()[std::size_t(s)].positions.size();
    const std::size_t step = std::max<std::size_t>(1, total / kSamples);
    std::vector<glm::vec3> registered;
    std::vector<std::pair<int, int>> partOf;
    for (int s : surfaces) {
        const auto positions = guide.model()[std::size_t(s)].positions;
        for (std::size_t v = step / 2; v < positions.size(); v += step) {
            if (!guide.contains({s, int(v)}) || v >= parts[std::size_t(s)].size())
                continue;
            registered.push_back(glm::vec3(map(glm::dvec3(positions[v]))));
            partOf.emplace_back(s, parts[std::size_t(s)][v]);
            ++m_guideCount[partOf.back()];
        }
    }
    m_guideTotal = int(registered.size());
    if (registered.empty())
        return;
    const PointTree tree(registered);
    for (const glm::vec3& q : target.sample(kSamples)) {
        const PointTree::Hit hit = tree.nearest(q);
        if (!hit.found() || hit.distance > reach)
            continue;
        ++m_claims[partOf[std::size_t(hit.index)]];
        ++m_claimTotal;
    }
}

float PartPresence::ratio(int surface, int part) const
{
    const auto g = m_guideCount.find({surface, part});
    if (g == m_guideCount.end() || m_guideTotal == 0 || m_claimTotal == 0)
        return 1.0f;
    const auto c = m_claims.find({surface, part});
    const float claimed = c == m_claims.end() ? 0.0f : float(c->second) / float(m_claimTotal);
    return claimed / (float(g->second) / float(m_guideTotal));
}

float shareOffTarget(const MeshIndex& guide, const VertexRef& at, const MeshIndex& target,
                     const std::function<glm::dvec3(const glm::dvec3&)>& map, float reach, float within)
{
    const std::span<const glm::vec3> positions = guide.model()[std::size_t(at.surface)].positions;
    const glm::vec3 centre = guide.position(at);
    int off = 0, count = 0;
    for (const glm::vec3& g : positions) {
        if (!(glm::length(g - centre) <= reach))
            continue;
        ++count;
        const glm::vec3 q(map(glm::dvec3(g)));
        const VertexRef t = target.nearest(q);
        if (t.surface < 0 || target.surfaceDistance(t.surface, t.vertex, q) > within)
            ++off;
    }
    return count > 0 ? float(off) / float(count) : 0.0f;
}

std::vector<std::vector<int>> connectedParts(const ModelGeometry& model)
{
    std::vector<std::vector<int>> parts(model.size());
    for (std::size_t s = 0; s < model.size(); ++s) {
        const std::size_t n = model[s].positions.size();
        std::vector<int> parent(n);
        std::iota(parent.begin(), parent.end(), 0);
        const auto root = [&](int v) {
            while (parent[std::size_t(v)] != v)
                v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
            return v;
        };
        for (std::size_t t = 0; t < model[s].triangles.size(); ++t) {
            const auto tri = model[s].triangles[t];
            if (tri[0] < n && tri[1] < n && tri[2] < n) {
                parent[std::size_t(root(int(tri[1])))] = root(int(tri[0]));
                parent[std::size_t(root(int(tri[2])))] = root(int(tri[0]));
            }
        }
        parts[s].resize(n);
        for (std::size_t v = 0; v < n; ++v)
            parts[s][v] = model[s].triangles.empty() ? 0 : root(int(v));
    }
    return parts;
}

}  // namespace fdp::assist
