#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdp::vrml {
struct Surface;
}

namespace fdp::render {

// A coarser version of a surface's triangles, drawn instead of them while the camera moves (a drag or the
// wheel) on scenes too heavy to draw at full detail in time. Vertex clustering (Rossignac and Borrel, 1993) on a
// uniform grid: the render vertices of a cell are represented by the one nearest the cell's centre, and the
// triangles whose corners fall into fewer than three cells are dropped. Every vertex of the result is a render
// vertex of the surface, so the coarse triangles index the surface's own vertex buffer and cost only their
// indices: position, normal, texture coordinate and colour are the vertex's own, never averaged.
//
// So that clustering never joins what the artist must see apart, a cell's vertices are grouped further by the
// direction their normal faces (one of six axis directions: the closed lips' upper and lower sheets, an eyelid
// over the eye) and, on textured surfaces, by where they lie in texture space (the two sides of a uv seam).
struct CoarseTriangles {
    std::vector<std::uint32_t> indices;  // triples of render-vertex indices, front faces as in the surface
    float cellSize = 0.0f;               // the grid's cell edge, in world units; 0 when nothing was built
};

// Clusters `surface`'s render mesh to about `targetTriangles` triangles (within a factor of two either way).
// Returns no indices when the surface already has no more than twice that many: it would gain too little.
// Uses the texture coordinates to keep seams apart only when `textured`.
CoarseTriangles clusterSurface(const vrml::Surface& surface, std::size_t targetTriangles, bool textured);

}  // namespace fdp::render
