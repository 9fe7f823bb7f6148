#pragma once

// Whether a connected part of the guide (an ear, the tongue) has a counterpart on the target, seen from the
// target's side: every sampled target vertex is claimed by the nearest part of the registered guide within reach,
// and a part that claims a far smaller share of the target than it holds of the guide is missing there. A guide
// ear over a face mask without ears claims almost nothing, since the registered skin lies on the mask's skin; an
// ear of another shape, or a tongue the registration fitted loosely, still claims the target's own. Plain C++20 +
// GLM.

#include "assist/mesh_index.h"

#include <glm/vec3.hpp>

#include <functional>
#include <map>
#include <span>
#include <utility>
#include <vector>

namespace fdp::assist {

class PartPresence {
public:
    // `parts[s][v]`: the connected part of guide vertex v of surface s; `surfaces`: the guide surfaces that take
    // part; `map`: guide to target (the registration); `reach`: how far a target vertex may be from the part that
    // claims it, in target units.
    PartPresence(const MeshIndex& guide, const std::vector<std::vector<int>>& parts, std::span<const int> surfaces,
                 const MeshIndex& target, const std::function<glm::dvec3(const glm::dvec3&)>& map, float reach);

    // The part's share of the claimed target over its share of the guide's samples: about 1 where the target
    // has the part, near 0 where it lacks it; 1 for a part it does not know.
    float ratio(int surface, int part) const;

private:
    std::map<std::pair<int, int>, int> m_guideCount, m_claims;
    int m_guideTotal = 0, m_claimTotal = 0;
};

// The share of the guide's surface around its vertex `at` (within `reach` of it, guide units) that `map` puts
// farther than `within` (target units) from any target surface: about half for a point on a face mask's cut edge
// where the guide goes on, near 0 where the target has the guide's surface (the mouth's rim included).
float shareOffTarget(const MeshIndex& guide, const VertexRef& at, const MeshIndex& target,
                     const std::function<glm::dvec3(const glm::dvec3&)>& map, float reach, float within);

// Per surface, per vertex, the connected part (by shared triangle corners) it belongs to; one part per surface
// without triangles. An ear modelled apart from the head is a part of the skin of its own.
std::vector<std::vector<int>> connectedParts(const ModelGeometry& model);

}  // namespace fdp::assist
