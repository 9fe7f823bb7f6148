#pragma once

// The tongue's points from the tongue itself. A guide's tongue registered onto a model's is pulled along the
// whole of it, and a realistic tongue goes on far back into the throat: the guide's 6.2 (the dorsum's middle) and
// 6.3/6.4 (its borders) slide back with it. Here they are measured from the tip 6.1 instead, at the depth
// behind the tip that the guide has in proportion to its face size: 6.2 the top of the tongue's midline there,
// 6.3/6.4 the vertices nearest the left and right extremes of the tongue's section at 6.2's depth. Plain C++20 +
// GLM.

#include "assist/mesh_index.h"

#include <glm/vec3.hpp>

#include <optional>

namespace fdp::detect {

// |3.5 - 2.1| and |3.6 - 2.1| averaged (the face size the tongue's depth is measured in); 0 when one is missing.
float meanFaceSize(const std::optional<glm::vec3>& leftPupil, const std::optional<glm::vec3>& rightPupil,
                   const std::optional<glm::vec3>& chin);

struct TonguePoints {
    VertexRef middle, left, right;  // 6.2, 6.3, 6.4
};

// On `tongue` (a surface of `target` that holds the tip `tip`, 6.1), for a face whose frame is `front`, `up` and
// `left` (unit), the points `depth` (model units) behind the tip. Empty when the tongue does not reach that deep
// behind the tip.
std::optional<TonguePoints> tonguePointsBehindTip(const assist::MeshIndex& target, int tongue, const glm::vec3& tip,
                                                  float depth, const glm::vec3& front, const glm::vec3& up,
                                                  const glm::vec3& left);

}  // namespace fdp::detect
