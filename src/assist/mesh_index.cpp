#include "mesh_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fdp::assist {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::vector<glm::vec3> strided(std::span<const glm::vec3> points, std::size_t count)
{
    std::vector<glm::vec3> out;
    if (count == 0 || points.empty())
        return out;
    const double step = std::max(1.0, double(points.size()) / double(count));
    out.reserve(std::min(points.size(), count + 1));
    // A deterministic jitter inside each stride, so a regular mesh's rows do not alias with the stride.
    std::uint32_t state = 2463534242u;
    for (double start = 0.0; start < double(points.size()); start += step) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        const double offset = step > 1.0 ? (state / 4294967296.0) * step : 0.0;
        const std::size_t i = std::min(points.size() - 1, std::size_t(start + offset));
        if (finite(points[i]))
            out.push_back(points[i]);
    }
    return out;
}

}  // namespace

MeshIndex::MeshIndex(const ModelGeometry& model) : m_model(model)
{
    for (std::size_t s = 0; s < model.size(); ++s)
        for (std::size_t v = 0; v < model[s].positions.size(); ++v)
            if (finite(model[s].positions[v])) {
                m_positions.push_back(model[s].positions[v]);
                m_refs.push_back({int(s), int(v)});
            }
    m_all = PointTree(m_positions);
    m_surfaces.reserve(model.size());
    for (const SurfaceGeometry& surface : model)
        m_surfaces.emplace_back(surface.positions);
    m_diagonal = boundingDiagonal(model);
}

VertexRef MeshIndex::nearest(const glm::vec3& p, float* distance) const
{
    const PointTree::Hit hit = m_all.nearest(p);
    if (distance)
        *distance = hit.distance;
    return hit.found() ? m_refs[std::size_t(hit.index)] : VertexRef{};
}

VertexRef MeshIndex::nearestOn(int surface, const glm::vec3& p, const std::function<bool(int)>& accept,
                               float* distance) const
{
    if (distance)
        *distance = std::numeric_limits<float>::infinity();
    if (surface < 0 || std::size_t(surface) >= m_surfaces.size())
        return {};
    const PointTree::Hit hit = m_surfaces[std::size_t(surface)].nearest(p, accept);
    if (distance)
        *distance = hit.distance;
    return hit.found() ? VertexRef{surface, hit.index} : VertexRef{};
}

bool MeshIndex::contains(const VertexRef& v) const
{
    return v.surface >= 0 && std::size_t(v.surface) < m_model.size() && v.vertex >= 0 &&
           std::size_t(v.vertex) < m_model[std::size_t(v.surface)].positions.size();
}

std::vector<glm::vec3> MeshIndex::sample(std::size_t count) const { return strided(m_positions, count); }

std::vector<glm::vec3> MeshIndex::sampleSurface(int surface, std::size_t count) const
{
    if (surface < 0 || std::size_t(surface) >= m_model.size())
        return {};
    return strided(m_model[std::size_t(surface)].positions, count);
}

}  // namespace fdp::assist
