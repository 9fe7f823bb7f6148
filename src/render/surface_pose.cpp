#include "surface_pose.h"

#include "vrml/scene.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace fdp::render {

namespace {

std::span<const std::uint32_t> cornersOf(const std::vector<vrml::Triangle>& triangles)
{
    static_assert(sizeof(vrml::Triangle) == 3 * sizeof(std::uint32_t));
    return {triangles.empty() ? nullptr : triangles.front().v, triangles.size() * 3};
}

}  // namespace

void smoothNormals(std::span<const glm::vec3> positions, std::span<const std::uint32_t> corners,
                   std::vector<glm::vec3>& out)
{
    out.assign(positions.size(), glm::vec3(0.0f));
    const std::size_t n = positions.size();
    for (std::size_t t = 0; t + 2 < corners.size(); t += 3) {
        const std::uint32_t a = corners[t], b = corners[t + 1], c = corners[t + 2];
        if (a >= n || b >= n || c >= n)
            continue;
        // The cross product's length is twice the triangle's area: summing it weights by area.
        const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        out[a] += face;
        out[b] += face;
        out[c] += face;
    }
    for (glm::vec3& v : out) {
        const float length = glm::length(v);
        v = length > 0.0f ? v / length : glm::vec3(0.0f);
    }
}

bool SurfacePoses::set(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface, std::size_t index,
                       std::span<const glm::vec3> positions)
{
    if (positions.size() != surface.positions.size())
        return false;
    if (m_posed.size() <= index) {
        m_posed.resize(index + 1, false);
        m_neutralNormals.resize(index + 1);
    }
    const vrml::RenderMesh& r = surface.render;
    if (r.normals.size() != r.positionOf.size()) {
        // No normals of its own: the shader takes each fragment's from the triangle it lies on, posed or not.
        rewriteSurfaceVertices(gl, mesh, surface, positions, {});
        m_posed[index] = true;
        return true;
    }
    const std::span<const std::uint32_t> corners = cornersOf(surface.triangles);
    std::vector<glm::vec3>& neutral = m_neutralNormals[index];
    if (neutral.size() != positions.size())
        smoothNormals(surface.positions, corners, neutral);
    smoothNormals(positions, corners, m_posedNormals);
    // Each render vertex keeps its own normal (a crease or a seam stays as modelled) turned by how the smooth
    // normal at its vertex turned: exact for a smooth surface, close for a crease under the small turns of a pose.
    m_renderNormals.resize(r.positionOf.size());
    for (std::size_t i = 0; i < r.positionOf.size(); ++i) {
        const std::uint32_t p = r.positionOf[i];
        if (p >= positions.size()) {
            m_renderNormals[i] = glm::vec3(0.0f);
            continue;
        }
        const glm::vec3 turned = r.normals[i] + m_posedNormals[p] - neutral[p];
        const float length = glm::length(turned);
        m_renderNormals[i] = length > 1e-6f ? turned / length : m_posedNormals[p];
    }
    rewriteSurfaceVertices(gl, mesh, surface, positions, m_renderNormals);
    m_posed[index] = true;
    return true;
}

bool SurfacePoses::reset(const GladGLContext& gl, std::vector<GpuMesh>& meshes, const vrml::Scene& scene)
{
    bool any = false;
    for (std::size_t i = 0; i < m_posed.size(); ++i) {
        if (!m_posed[i] || i >= meshes.size() || i >= scene.surfaces.size())
            continue;
        rewriteSurfaceVertices(gl, meshes[i], scene.surfaces[i], scene.surfaces[i].positions, {});
        m_posed[i] = false;
        any = true;
    }
    return any;
}

void SurfacePoses::clear()
{
    m_posed.clear();
    m_neutralNormals.clear();
}

bool SurfacePoses::any() const { return std::find(m_posed.begin(), m_posed.end(), true) != m_posed.end(); }

}  // namespace fdp::render
