#pragma once

// Nearest-vertex look-ups over a model, built once per model and reused by every suggestion and mirror call: one
// k-d tree over all its vertices and one per surface. Holds views into the model's positions, which must outlive
// it. Building costs about 15 ms per 100k vertices. Plain C++20 + GLM.

#include "assist/point_tree.h"
#include "fdp/model_geometry.h"
#include "fdp/vertex_grid.h"
#include "fdp/vertex_ref.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace fdp::assist {

class MeshIndex {
public:
    explicit MeshIndex(const ModelGeometry& model);

    const ModelGeometry& model() const { return m_model; }
    std::size_t vertexCount() const { return m_refs.size(); }
    // The finite vertex positions of all surfaces, in surface order, and what each one is.
    const std::vector<glm::vec3>& positions() const { return m_positions; }
    const std::vector<VertexRef>& refs() const { return m_refs; }
    float diagonal() const { return m_diagonal; }

    // Nearest vertex of any surface; surface -1 when the model has no finite vertex.
    VertexRef nearest(const glm::vec3& p, float* distance = nullptr) const;
    // Nearest vertex of `surface` for which `accept` (when given) is true; surface -1 when there is none.
    VertexRef nearestOn(int surface, const glm::vec3& p, const std::function<bool(int vertex)>& accept = {},
                        float* distance = nullptr) const;
    // The position of a vertex; the caller makes sure it exists.
    glm::vec3 position(const VertexRef& v) const
    {
        return m_model[std::size_t(v.surface)].positions[std::size_t(v.vertex)];
    }
    bool contains(const VertexRef& v) const;

    // The distance from `p` to `surface` near its vertex `near` (nearest to p): to the closest of the triangles
    // around `near` when the surface has triangles, else to `near` itself.
    float surfaceDistance(int surface, int near, const glm::vec3& p) const;
    // The point of those triangles (or `near` itself) closest to `p`.
    glm::vec3 closestPoint(int surface, int near, const glm::vec3& p) const;
    // True when the vertex lies on an open border of its surface (an edge only one triangle uses): the cut edge
    // of a face mask, the rim of the mouth opening, a texture seam the exporter split.
    bool onBorder(const VertexRef& v) const;
    // The unit normal at a vertex (area-weighted over its triangles, as wound); 0 without triangles.
    glm::vec3 normal(const VertexRef& v) const;
    // The typical distance between neighbouring vertices of `surface` (the median over a sample of the distance
    // to the nearest other vertex); 0 for a surface with fewer than 2 vertices.
    float spacing(int surface) const { return m_spacing[std::size_t(surface)]; }
    // The surfaces whose bounding box lies within `radius` of `p`.
    std::vector<int> surfacesWithin(const glm::vec3& p, float radius) const;

    // About `count` vertices spread over the model (or one surface), every k-th one; all when there are fewer.
    std::vector<glm::vec3> sample(std::size_t count) const;
    std::vector<glm::vec3> sampleSurface(int surface, std::size_t count) const;

private:
    const ModelGeometry& m_model;
    std::vector<glm::vec3> m_positions;
    std::vector<VertexRef> m_refs;
    PointTree m_all;
    std::vector<PointTree> m_surfaces;
    struct Box {
        glm::vec3 lo, hi;
    };
    std::vector<Box> m_boxes;
    std::vector<float> m_spacing;
    // Per surface, the triangles around each vertex (compressed rows: vertex v's are
    // m_triangles[s][m_firstTriangle[s][v] .. m_firstTriangle[s][v + 1])); empty without triangles.
    std::vector<std::vector<std::uint32_t>> m_firstTriangle;
    std::vector<std::vector<std::uint32_t>> m_triangles;
    std::vector<std::vector<std::uint8_t>> m_border;  // per surface, per vertex: onBorder
    float m_diagonal = 0.0f;
};

}  // namespace fdp::assist
