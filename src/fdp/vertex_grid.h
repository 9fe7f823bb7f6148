#pragma once

// A uniform grid over every finite vertex of a model, for "which vertices lie within `radius` of p" without
// scanning the whole model. Built once (a sort of N entries), each query looks at 27 cells.

#include "fdp/model_geometry.h"
#include "fdp/vertex_ref.h"

#include <cstdint>
#include <vector>

namespace fdp {

class VertexGrid {
public:
    // `radius` is the largest query radius; must be finite and >= 0. Non-finite vertices are left out.
    VertexGrid(const ModelGeometry& model, float radius);

    // Every vertex within `radius` (the constructor's) of `p`, ordered by surface then vertex. Empty for a
    // non-finite `p`.
    std::vector<VertexRef> near(const glm::vec3& p) const;

private:
    struct Entry {
        std::int32_t cx, cy, cz;
        VertexRef ref;
    };
    bool cellOf(const glm::vec3& p, std::int64_t out[3]) const;

    const ModelGeometry& m_model;
    std::vector<Entry> m_entries;  // sorted by cell, then surface, then vertex
    glm::dvec3 m_origin{0.0};
    double m_cell = 1.0;
    double m_radius = 0.0;
};

// The bounding box diagonal of every finite vertex; 0 for an empty model.
float boundingDiagonal(const ModelGeometry& model);

}  // namespace fdp
