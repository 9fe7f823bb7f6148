#include "mesh_index.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace fdp::assist {
namespace {

struct PositionHash {
    std::size_t operator()(const std::array<float, 3>& p) const
    {
        std::size_t h = 0;
        for (float c : p)
            h = h * 1000003u ^ std::hash<float>()(c);
        return h;
    }
};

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

// The point of triangle abc closest to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::vec3 closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f)
        return a;
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3)
        return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
        return a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6)
        return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
        return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float denom = va + vb + vc;
    if (!(std::abs(denom) > 0.0f))
        return a;  // degenerate
    const float v = vb / denom, w = vc / denom;
    return a + ab * v + ac * w;
}

// Per vertex, 1 when it lies on an open border: an edge of it that only one triangle uses. Vertices at the same
// position count as one, so a triangle soup (an STL file) or a seam an exporter split is not taken for a border.
std::vector<std::uint8_t> borderFlags(const SurfaceGeometry& g)
{
    const std::size_t n = g.positions.size();
    std::vector<std::uint8_t> border(n, 0);
    if (g.triangles.empty())
        return border;
    std::vector<std::uint32_t> same(n);  // the first vertex at each one's position
    std::unordered_map<std::array<float, 3>, std::uint32_t, PositionHash> first;
    first.reserve(n);
    for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3& p = g.positions[v];
        same[v] = first.try_emplace({p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}, std::uint32_t(v)).first->second;  // -0 is 0
    }
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * g.triangles.size());
    for (std::size_t t = 0; t < g.triangles.size(); ++t) {
        const auto tri = g.triangles[t];
        if (std::max({tri[0], tri[1], tri[2]}) >= n)
            continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t a = same[tri[k]], b = same[tri[(k + 1) % 3]];
            if (a != b)
                edges.push_back(std::min(a, b) << 32 | std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    std::vector<std::uint8_t> open(n, 0);  // per first vertex
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i + 1;
        while (j < edges.size() && edges[j] == edges[i])
            ++j;
        if (j - i == 1)
            open[edges[i] >> 32] = open[edges[i] & 0xffffffffu] = 1;
        i = j;
    }
    for (std::size_t v = 0; v < n; ++v)
        border[v] = open[same[v]];
    return border;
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
    for (const SurfaceGeometry& surface : model) {
        Box box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
        for (const glm::vec3& p : surface.positions)
            if (finite(p)) {
                box.lo = glm::min(box.lo, p);
                box.hi = glm::max(box.hi, p);
            }
        m_boxes.push_back(box);
        std::vector<float> gaps;
        const PointTree& tree = m_surfaces[m_boxes.size() - 1];
        const std::size_t step = std::max<std::size_t>(1, surface.positions.size() / 101);
        for (std::size_t v = step / 2; v < surface.positions.size(); v += step) {
            const PointTree::Hit hit = tree.nearest(surface.positions[v], [v](int i) { return std::size_t(i) != v; });
            if (hit.found())
                gaps.push_back(hit.distance);
        }
        std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
        m_spacing.push_back(gaps.empty() ? 0.0f : gaps[gaps.size() / 2]);
        // Counting sort of the corners by vertex.
        const std::size_t n = surface.positions.size();
        std::vector<std::uint32_t> first, triangles;
        if (!surface.triangles.empty()) {
            first.assign(n + 1, 0);
            for (std::size_t t = 0; t < surface.triangles.size(); ++t)
                for (std::uint32_t v : surface.triangles[t])
                    if (v < n)
                        ++first[v + 1];
            for (std::size_t v = 0; v < n; ++v)
                first[v + 1] += first[v];
            triangles.resize(first[n]);
            std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
            for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
                const auto tri = surface.triangles[t];
                if (tri[0] < n && tri[1] < n && tri[2] < n)
                    for (std::uint32_t v : tri)
                        triangles[fill[v]++] = std::uint32_t(t);
            }
        }
        m_border.push_back(borderFlags(surface));
        m_firstTriangle.push_back(std::move(first));
        m_triangles.push_back(std::move(triangles));
    }
}

bool MeshIndex::onBorder(const VertexRef& v) const
{
    const std::vector<std::uint8_t>& border = m_border[std::size_t(v.surface)];
    return std::size_t(v.vertex) < border.size() && border[std::size_t(v.vertex)] != 0;
}

float MeshIndex::surfaceDistance(int surface, int near, const glm::vec3& p) const
{
    return glm::length(closestPoint(surface, near, p) - p);
}

glm::vec3 MeshIndex::closestPoint(int surface, int near, const glm::vec3& p) const
{
    const SurfaceGeometry& g = m_model[std::size_t(surface)];
    glm::vec3 best = g.positions[std::size_t(near)];
    float bestDistance = glm::length(best - p);
    const std::vector<std::uint32_t>& first = m_firstTriangle[std::size_t(surface)];
    if (first.empty())
        return best;
    const std::vector<std::uint32_t>& triangles = m_triangles[std::size_t(surface)];
    for (std::uint32_t i = first[std::size_t(near)]; i < first[std::size_t(near) + 1]; ++i) {
        const auto t = g.triangles[triangles[i]];
        if (t[0] >= g.positions.size() || t[1] >= g.positions.size() || t[2] >= g.positions.size())
            continue;
        const glm::vec3 q = closestOnTriangle(p, g.positions[t[0]], g.positions[t[1]], g.positions[t[2]]);
        const float d = glm::length(q - p);
        if (d < bestDistance) {
            bestDistance = d;
            best = q;
        }
    }
    return best;
}

glm::vec3 MeshIndex::normal(const VertexRef& v) const
{
    const SurfaceGeometry& g = m_model[std::size_t(v.surface)];
    const std::vector<std::uint32_t>& first = m_firstTriangle[std::size_t(v.surface)];
    if (first.empty())
        return glm::vec3(0.0f);
    const std::vector<std::uint32_t>& triangles = m_triangles[std::size_t(v.surface)];
    glm::vec3 sum(0.0f);
    for (std::uint32_t i = first[std::size_t(v.vertex)]; i < first[std::size_t(v.vertex) + 1]; ++i) {
        const auto t = g.triangles[triangles[i]];
        if (t[0] < g.positions.size() && t[1] < g.positions.size() && t[2] < g.positions.size())
            sum += glm::cross(g.positions[t[1]] - g.positions[t[0]], g.positions[t[2]] - g.positions[t[0]]);
    }
    const float length = glm::length(sum);
    return length > 0.0f && std::isfinite(length) ? sum / length : glm::vec3(0.0f);
}

std::vector<int> MeshIndex::surfacesWithin(const glm::vec3& p, float radius) const
{
    std::vector<int> out;
    for (std::size_t s = 0; s < m_boxes.size(); ++s) {
        const glm::vec3 d = glm::max(glm::vec3(0.0f), glm::max(m_boxes[s].lo - p, p - m_boxes[s].hi));
        if (glm::length(d) <= radius)
            out.push_back(int(s));
    }
    return out;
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
