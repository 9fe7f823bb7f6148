#include "stretch_relaxation.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace fdp::motion::detail {

namespace {

constexpr int kMaxRounds = 200;
// The region around a tear grows by a ring every few rounds, up to this many rings: the relaxation stays local.
constexpr int kMaxRings = 10;

float longestEdge(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return std::max({glm::length(a - b), glm::length(b - c), glm::length(c - a)});
}

// One skin surface of one morph target, offsets dense while it is relaxed.
class SurfaceRelaxation {
public:
    SurfaceRelaxation(const RelaxationFace& face, std::size_t s, float limit)
        : m_parts(*face.parts), m_mask(*face.mask), m_locked(face.locked[s]), m_s(s), m_limit(limit),
          m_neutral((*m_parts.model)[s].positions)
    {}

    // Relaxes `d` in place; the number of vertices changed.
    int run(SurfaceDisplacement& d)
    {
        const std::size_t n = m_neutral.size();
        m_offsets.assign(n, glm::vec3(0.0f));
        for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i)
            if (d.vertices[i] < n)
                m_offsets[d.vertices[i]] = d.offsets[i];
        std::vector<std::uint32_t> active = hotCorners(allTriangles());
        if (active.empty())
            return 0;
        std::vector<std::uint8_t> changed(n, 0);
        for (int round = 0; round < kMaxRounds && !active.empty(); ++round) {
            const std::vector<std::uint32_t> region = grow(active, std::min(2 + round / 5, kMaxRings));
            smooth(region, changed);
            active = hotCorners(trianglesAround(region));
        }
        d.vertices.clear();
        d.offsets.clear();
        for (std::uint32_t v = 0; v < n; ++v)
            if (m_offsets[v] != glm::vec3(0.0f)) {
                d.vertices.push_back(v);
                d.offsets.push_back(m_offsets[v]);
            }
        return int(std::count(changed.begin(), changed.end(), std::uint8_t(1)));
    }

private:
    const std::array<std::uint32_t, 3>& triangle(std::uint32_t t) const { return m_parts.triangles[m_s][t]; }

    std::vector<std::uint32_t> allTriangles() const
    {
        std::vector<std::uint32_t> all(m_parts.triangles[m_s].size());
        for (std::uint32_t t = 0; t < all.size(); ++t)
            all[t] = t;
        return all;
    }

    bool stretched(std::uint32_t t) const
    {
        const auto& tri = triangle(t);
        const glm::vec3 &a = m_neutral[tri[0]], &b = m_neutral[tri[1]], &c = m_neutral[tri[2]];
        const float before = longestEdge(a, b, c);
        const float after = longestEdge(a + m_offsets[tri[0]], b + m_offsets[tri[1]], c + m_offsets[tri[2]]);
        return before > 0.0f && after > m_limit * before && !m_mask.acrossOpening(int(m_s), tri[0], tri[1], tri[2]) &&
               !lockedEdgeTears(tri, before);
    }

    // An edge between two locked vertices (a lip vertex in the wrong list and its neighbour) that tears by itself:
    // nothing relaxation may change can mend it, and the motion check must show it, so it is left alone rather
    // than chased over the face.
    bool lockedEdgeTears(const std::array<std::uint32_t, 3>& tri, float before) const
    {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = tri[std::size_t(k)], v = tri[std::size_t((k + 1) % 3)];
            if (m_locked[u] && m_locked[v] &&
                glm::length(m_neutral[u] + m_offsets[u] - m_neutral[v] - m_offsets[v]) > m_limit * before)
                return true;
        }
        return false;
    }

    // The corners of the stretched triangles among `triangles`, each once.
    std::vector<std::uint32_t> hotCorners(const std::vector<std::uint32_t>& triangles)
    {
        std::vector<std::uint32_t> corners;
        for (std::uint32_t t : triangles)
            if (stretched(t))
                corners.insert(corners.end(), triangle(t).begin(), triangle(t).end());
        std::sort(corners.begin(), corners.end());
        corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
        return corners;
    }

    template <typename F>
    void forEachNeighbour(std::uint32_t v, F&& f) const
    {
        const auto& first = m_parts.firstTriangle[m_s];
        for (std::uint32_t k = first[v]; k < first[v + 1]; ++k)
            for (std::uint32_t u : triangle(m_parts.aroundVertex[m_s][k]))
                if (u != v)
                    f(u);
    }

    // The vertices within `rings` rings of `seeds`: the stretch is spread over some skin, not piled on the next
    // edge, and over more of it the longer it resists (a locked point's motion needs room to fade).
    std::vector<std::uint32_t> grow(std::vector<std::uint32_t> region, int rings) const
    {
        for (int ring = 0; ring < rings; ++ring) {
            const std::size_t count = region.size();
            for (std::size_t i = 0; i < count; ++i)
                forEachNeighbour(region[i], [&](std::uint32_t u) { region.push_back(u); });
            std::sort(region.begin(), region.end());
            region.erase(std::unique(region.begin(), region.end()), region.end());
        }
        return region;
    }

    std::vector<std::uint32_t> trianglesAround(const std::vector<std::uint32_t>& vertices) const
    {
        std::vector<std::uint32_t> out;
        const auto& first = m_parts.firstTriangle[m_s];
        for (std::uint32_t v : vertices)
            for (std::uint32_t k = first[v]; k < first[v + 1]; ++k)
                out.push_back(m_parts.aroundVertex[m_s][k]);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    // One Jacobi step, half way to the neighbours' mean, on the unlocked vertices of `region`.
    void smooth(const std::vector<std::uint32_t>& region, std::vector<std::uint8_t>& changed)
    {
        std::vector<glm::vec3> next(region.size());
        for (std::size_t i = 0; i < region.size(); ++i) {
            const std::uint32_t v = region[i];
            glm::vec3 sum(0.0f);
            int count = 0;
            forEachNeighbour(v, [&](std::uint32_t u) {
                sum += m_offsets[u];
                ++count;
            });
            next[i] = count ? 0.5f * (m_offsets[v] + sum / float(count)) : m_offsets[v];
        }
        for (std::size_t i = 0; i < region.size(); ++i)
            if (!m_locked[region[i]] && next[i] != m_offsets[region[i]]) {
                m_offsets[region[i]] = next[i];
                changed[region[i]] = 1;
            }
    }

    const FaceParts& m_parts;
    const OpeningMask& m_mask;
    const std::vector<std::uint8_t>& m_locked;
    std::size_t m_s;
    float m_limit;
    std::span<const glm::vec3> m_neutral;
    std::vector<glm::vec3> m_offsets;
};

}  // namespace

RelaxationFace relaxationFace(const FaceParts& parts, const FdpFile& points, const OpeningMask& mask)
{
    RelaxationFace face{&parts, &mask, {}};
    face.locked.resize(parts.model->size());
    for (std::size_t s = 0; s < face.locked.size(); ++s) {
        face.locked[s].assign((*parts.model)[s].positions.size(), 0);
        for (std::size_t v = 0; v < face.locked[s].size(); ++v)
            if (s < parts.labels.size() && v < parts.labels[s].size() && (parts.labels[s][v] & (kUpperLip | kLowerLip)))
                face.locked[s][v] = 1;
    }
    for (const FeaturePoint& p : points.points)
        if (p.surface >= 0 && std::size_t(p.surface) < face.locked.size() && p.vertex >= 0 &&
            std::size_t(p.vertex) < face.locked[std::size_t(p.surface)].size())
            face.locked[std::size_t(p.surface)][std::size_t(p.vertex)] = 1;
    return face;
}

int relaxStretch(MorphTarget& target, const RelaxationFace& face, float limit)
{
    int changed = 0;
    for (SurfaceDisplacement& d : target.surfaces) {
        const std::size_t s = std::size_t(d.surface);
        if (d.surface < 0 || s >= face.parts->parts.size() || face.parts->parts[s] != Part::Skin)
            continue;
        changed += SurfaceRelaxation(face, s, limit).run(d);
    }
    return changed;
}

}  // namespace fdp::motion::detail
