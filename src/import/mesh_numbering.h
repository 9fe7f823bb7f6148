#pragma once

// How a mesh from another format becomes a numbered surface (docs/surface-numbering.md, "Other formats").
// Formats such as OBJ, glTF and FBX split a vertex at every uv or normal seam, so one point of the artist's
// mesh arrives as several vertices. The numbered vertices (what `surface.vertex` means) are the distinct
// positions, compared exactly, in the order they first appear in the vertex list; the split vertices stay as
// render vertices that point at their position through RenderMesh::positionOf.

#include "vrml/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <span>

namespace fdp::import {

// One mesh in world space as the importer delivers it: a vertex list with optional per-vertex attributes
// (each either empty or as long as `positions`) and triangles over that list.
struct MeshVertices {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::vec2> texCoords;
    std::span<const glm::vec4> colors;
    std::span<const vrml::Triangle> triangles;
};

// Fills `surface.positions`, `surface.triangles` and `surface.render` from `mesh`. Vertices with the same
// position and bit-identical attributes become one render vertex; triangles that index past the vertex list
// are dropped and counted in the return value. Positions must be finite (the caller checks).
std::size_t numberSurface(const MeshVertices& mesh, vrml::Surface& surface);

}  // namespace fdp::import
