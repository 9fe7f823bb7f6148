#pragma once

#include "scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace fdp::vrml {

// Normals for the corners of `triangles` (3 per triangle, in order), computed as VRML97 6.23 says: a corner
// takes the area-weighted average of the face normals of the faces around its vertex whose normal is within
// `creaseAngle` (radians) of its own face's normal. creaseAngle 0 gives flat faces; >= pi fully smooth.
// `faceOf[t]` groups triangles into the polygons they came from (corners of one polygon share its normal);
// empty means each triangle is its own polygon. Degenerate faces get a zero face normal and corners whose sum
// is zero fall back to the face normal, then to +z. Runs in time linear in the triangle count.
std::vector<glm::vec3> computeCornerNormals(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                                            float creaseAngle, std::span<const std::uint32_t> faceOf = {});

}  // namespace fdp::vrml
