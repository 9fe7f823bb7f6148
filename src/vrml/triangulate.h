#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace fdp::vrml {

// Splits one polygon into triangles. `points` are the polygon's corners in order (the winding the file gives).
// Appends triples of corner numbers (0 .. points.size()-1) to `out`, each triangle wound like the polygon.
// `convex` true: a fan from corner 0 (what VRML97 allows for convex TRUE). `convex` false: ear clipping in the
// polygon's best-fit plane (Newell normal), correct for any simple polygon, concave ones included; a
// self-intersecting or degenerate polygon still yields n-2 triangles (never loops forever).
// Returns the number of triangles appended (0 for fewer than 3 corners).
std::size_t triangulatePolygon(std::span<const glm::vec3> points, bool convex,
                               std::vector<std::array<std::uint32_t, 3>>& out);

// The Newell normal of a polygon (not normalised; zero for a degenerate polygon).
glm::vec3 newellNormal(std::span<const glm::vec3> points);

}  // namespace fdp::vrml
