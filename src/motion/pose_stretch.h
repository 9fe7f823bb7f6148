#pragma once

// The triangles a pose stretches: for the editor's "Open the mouth" (lip mode), where a vertex in the wrong lip list
// visibly tears. One pose, not every FAP as the motion check (motion_check.h) does. Plain C++20 + GLM, no Qt.

#include "motion_check.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::motion {

struct PoseStretch {
    StretchedTriangle triangle;  // fap as given
    glm::vec3 centroid{0.0f};    // of the posed triangle, world space
};

// The triangles of `model` whose longest edge in `posed` (per surface, as the model's positions; a surface whose
// count differs is skipped) is more than `maxStretch` times its neutral length, leaving out those `mask` (when
// given) says lie across the mouth opening or an eyelid slit; `fap` is copied into each. Surface order, then
// triangle order. Degenerate neutral triangles (longest edge 0) are skipped.
std::vector<PoseStretch> stretchedTriangles(const ModelGeometry& model, std::span<const std::vector<glm::vec3>> posed,
                                            float maxStretch, const OpeningMask* mask = nullptr, int fap = 0);

}  // namespace fdp::motion
