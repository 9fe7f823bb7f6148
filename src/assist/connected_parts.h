#pragma once

// The connected parts of a model's surfaces: an eye surface may hold the eyeball and a cornea shell, a skin the
// ears as parts of their own. Plain C++20.

#include "fdp/model_geometry.h"

#include <vector>

namespace fdp::assist {

// Per surface, per vertex, the connected part (by shared triangle corners) it belongs to, named by one of its
// vertices; one part (0) per surface without triangles.
std::vector<std::vector<int>> connectedParts(const ModelGeometry& model);

}  // namespace fdp::assist
