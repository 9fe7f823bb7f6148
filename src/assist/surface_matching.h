#pragma once

// Which target surface a guide surface corresponds to, judged by position after alignment rather than by name
// (an artist's "Object12" is as good as "LeftEye"): the guide surface's vertices are carried over by the
// alignment and the warp, and each votes for the target surface of its nearest target vertex. Plain C++20 + GLM.

#include "assist/mesh_index.h"

#include <glm/vec3.hpp>

#include <functional>
#include <span>
#include <vector>

namespace fdp::assist {

struct SurfaceMatch {
    int target = -1;     // the target surface, -1 when the guide surface has no finite vertex
    float score = 0.0f;  // the share of the guide surface's votes that went to `target`, 0..1
};

// One entry per guide surface, one to one where the votes allow (see the .cpp); surfaces not listed in `wanted` (when
// it is not empty) are left unmatched. `map` carries a guide position to the target. `samples` vertices vote per
// surface.
std::vector<SurfaceMatch> matchSurfaces(const MeshIndex& guide, const MeshIndex& target,
                                        const std::function<glm::dvec3(const glm::dvec3&)>& map,
                                        std::span<const int> wanted = {}, std::size_t samples = 200);

}  // namespace fdp::assist
