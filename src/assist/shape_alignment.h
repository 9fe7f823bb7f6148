#pragma once

// The similarity that lays one model (the guide face) over another (the target) from their shapes alone, for
// when too few points are accepted to fit it from pairs: the principal axes of both models give 24 candidate
// orientations (every proper matching of axes and their signs, since a head's width and depth are too alike to
// trust the order of the axes), each refined by trimmed, two-way ICP with scale; the one that fits best wins.
// Robust to any pose of either model; about 1 s for a 100k-vertex target (docs/assisted-placement.md). Plain
// C++20 + GLM.

#include "assist/mesh_index.h"
#include "assist/similarity.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::assist {

struct ShapeAlignment {
    Similarity transform;  // guide -> target
    // Root mean square distance of the kept (closest 90%) ICP pairs after the fit, in target units; divide by
    // the target's size for a quality figure.
    double residual = 0.0;
    bool ok = false;  // false: one of the models has fewer than 4 finite vertices
};

ShapeAlignment alignShapes(const MeshIndex& guide, const MeshIndex& target);

// Point pairs that an ICP refinement must honour (the accepted points), with their share of the total weight
// (the ICP pairs have the rest).
struct Anchors {
    std::span<const glm::dvec3> from, to;  // guide, target
    double share = 0.5;
};

// Refines `start` by trimmed two-way ICP with scale, `iterations` rounds over the given vertex samples of each
// model (MeshIndex::sample), held to `anchors` when there are any.
ShapeAlignment refineAlignment(const MeshIndex& guide, const MeshIndex& target,
                               const std::vector<glm::vec3>& guideSamples, const std::vector<glm::vec3>& targetSamples,
                               const Similarity& start, int iterations, const Anchors& anchors = {});

}  // namespace fdp::assist
