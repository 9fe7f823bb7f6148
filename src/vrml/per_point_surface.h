#pragma once

#include "builder_support.h"
#include "node.h"
#include "scene.h"
#include "surface_builder.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace fdp::vrml {

// The attribute nodes of an IndexedFaceSet whose every attribute is indexed like its points (the common export),
// or nothing when one is not. Then render vertex i is point i and shares the surface's triangles, which
// buildPerPointSurface builds without any per-corner table. Decided before the faces are read, from what cannot
// fail later: given per-vertex normals, texture coordinates and colours (each optional but the normals) of the
// right node types with at least one entry per point and an index that is empty or equal to coordIndex.
struct PerPointAttributes {
    const Node* normal = nullptr;
    const Node* texCoord = nullptr;  // null: none given (the default mapping when the Shape is textured)
    const Node* color = nullptr;     // null: no colours
};

// The attributes of `ifs`, whose Coordinate has `n` points, when they are all indexed like its points.
std::optional<PerPointAttributes> perPointAttributes(const Node& ifs, std::size_t n,
                                                     const std::vector<std::int32_t>& coordIndex);

// The surface of an IndexedFaceSet whose attributes are all indexed like its points (perPointAttributes): the
// triangles straight from coordIndex, render vertex i for point i, and no render triangles of its own
// (Surface::renderTriangles gives the surface's). `surface` holds the positions already; each parsed array is
// released (when the instance may) as soon as it has been read.
void buildPerPointSurface(const ShapeInstance& instance, const PerPointAttributes& a, const Node* coordNode,
                          const std::vector<std::int32_t>& coordIndex, const std::vector<bool>& finite,
                          Surface& surface, WarningSink& warn);

}  // namespace fdp::vrml
