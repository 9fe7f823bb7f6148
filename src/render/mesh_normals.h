#pragma once

// Vertex normals of a triangle mesh, as posing recomputes them (surface_pose.h). No GL: the tests use it too.

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace fdp::render {

// Area-weighted vertex normals of the triangles (corner triples) over `positions`: unit, 0 for a vertex of no
// triangle. Into `out`, resized to positions.size(). Corners out of range are skipped.
void smoothNormals(std::span<const glm::vec3> positions, std::span<const std::uint32_t> triangleCorners,
                   std::vector<glm::vec3>& out);

}  // namespace fdp::render
