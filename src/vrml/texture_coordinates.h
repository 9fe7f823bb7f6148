#pragma once

#include "node.h"

#include <glm/vec2.hpp>

#include <vector>

namespace fdp::vrml {

// The texture coordinates VRML97 assigns when none are given, one per point of `points` (x, y, z each): the
// bounding box's longest side maps to s in [0, 1], the second longest to t, with the same scale (6.23,
// "texCoord").
std::vector<glm::vec2> defaultTexCoords(const std::vector<float>& points);

// Applies a TextureTransform node to `uv` (6.48); does nothing when `tt` is null or of another type.
void applyTextureTransform(const Node* tt, std::vector<glm::vec2>& uv);

}  // namespace fdp::vrml
