#include "vertex_grid.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace fdp {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Cell coordinates stay far inside int32 whatever the radius: the grid never has more than this many cells a side.
constexpr double kMaxCellsPerAxis = 1 << 20;

}  // namespace

float boundingDiagonal(const ModelGeometry& model)
{
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    bool any = false;
    for (const SurfaceGeometry& surface : model)
        for (const glm::vec3& p : surface.positions)
            if (finite(p)) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
                any = true;
            }
    return any ? glm::length(glm::dvec3(hi) - glm::dvec3(lo)) : 0.0f;
}

VertexGrid::VertexGrid(const ModelGeometry& model, float radius) : m_model(model), m_radius(radius)
{
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    std::size_t count = 0;
    for (const SurfaceGeometry& surface : model)
        for (const glm::vec3& p : surface.positions)
            if (finite(p)) {
                lo = glm::min(lo, glm::dvec3(p));
                hi = glm::max(hi, glm::dvec3(p));
                ++count;
            }
    if (count == 0)
        return;
    const glm::dvec3 extent = hi - lo;
    const double largest = std::max({extent.x, extent.y, extent.z});
    // A cell no smaller than the radius keeps every match within the 27 cells around the query.
    m_cell = std::max({double(radius), largest / kMaxCellsPerAxis, 1e-30});
    m_origin = lo;
    m_entries.reserve(count);
    for (std::size_t s = 0; s < model.size(); ++s) {
        const auto& positions = model[s].positions;
        for (std::size_t v = 0; v < positions.size(); ++v) {
            std::int64_t c[3];
            if (finite(positions[v]) && cellOf(positions[v], c))
                m_entries.push_back({std::int32_t(c[0]),
                                     std::int32_t(c[1]),
                                     std::int32_t(c[2]),
                                     {static_cast<int>(s), static_cast<int>(v)}});
        }
    }
    std::sort(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) {
        return std::tie(a.cx, a.cy, a.cz, a.ref.surface, a.ref.vertex) <
               std::tie(b.cx, b.cy, b.cz, b.ref.surface, b.ref.vertex);
    });
}

bool VertexGrid::cellOf(const glm::vec3& p, std::int64_t out[3]) const
{
    const glm::dvec3 q = (glm::dvec3(p) - m_origin) / m_cell;
    for (int k = 0; k < 3; ++k) {
        // Outside the grid by more than a cell: no vertex can be within the radius.
        if (!(q[k] > -2.0 && q[k] < kMaxCellsPerAxis + 2.0))
            return false;
        out[k] = static_cast<std::int64_t>(std::floor(q[k]));
    }
    return true;
}

std::vector<VertexRef> VertexGrid::near(const glm::vec3& p) const
{
    std::vector<VertexRef> found;
    std::int64_t c[3];
    if (m_entries.empty() || !finite(p) || !cellOf(p, c))
        return found;
    const glm::dvec3 target(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dz = -1; dz <= 1; ++dz) {
                const std::int32_t key[3] = {std::int32_t(c[0] + dx), std::int32_t(c[1] + dy), std::int32_t(c[2] + dz)};
                auto it = std::lower_bound(m_entries.begin(), m_entries.end(), key, [](const Entry& e, const auto& k) {
                    return std::tie(e.cx, e.cy, e.cz) < std::tie(k[0], k[1], k[2]);
                });
                for (; it != m_entries.end() && it->cx == key[0] && it->cy == key[1] && it->cz == key[2]; ++it) {
                    const glm::vec3& q = m_model[std::size_t(it->ref.surface)].positions[std::size_t(it->ref.vertex)];
                    if (glm::length(glm::dvec3(q) - target) <= m_radius)
                        found.push_back(it->ref);
                }
            }
    std::sort(found.begin(), found.end(), [](const VertexRef& a, const VertexRef& b) {
        return std::tie(a.surface, a.vertex) < std::tie(b.surface, b.vertex);
    });
    return found;
}

}  // namespace fdp
