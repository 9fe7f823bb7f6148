#pragma once

// The face's mirror plane and mirroring points across it (issue 6, "Symmetry"): "mirror this point" puts 8.4 at
// the target vertex nearest to 8.3 reflected, on the mirrored surface (LeftEye <-> RightEye, the skin onto
// itself). Plain C++20 + GLM.

#include "assist/mesh_index.h"
#include "assist/similarity.h"
#include "fdp/fdp_file.h"

#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <vector>

namespace fdp::assist {

struct MirrorPlane {
    enum class Source {
        Points,  // from accepted midline points and left/right pairs
        Mesh,    // from the model's own symmetry (reflect and match), started from a guess
    };

    glm::dvec3 normal{1.0, 0.0, 0.0};  // unit, towards the face's left (+x of the MPEG-4 neutral face)
    double offset = 0.0;               // the plane is dot(normal, p) == offset
    Source source = Source::Points;
    // Root mean square distance between the reflected points and their partners, in model units.
    double residual = 0.0;

    double signedDistance(const glm::dvec3& p) const { return glm::dot(normal, p) - offset; }
    glm::dvec3 reflect(const glm::dvec3& p) const { return p - 2.0 * signedDistance(p) * normal; }
    glm::vec3 reflect(const glm::vec3& p) const { return glm::vec3(reflect(glm::dvec3(p))); }
};

// From feature point positions: the normal from the left-minus-right directions of complete pairs, the offset
// from the pairs' midpoints and the midline points. Needs at least one pair; with none, three or more midline
// points that are not collinear give the plane through them, its normal turned towards `leftHint` (when that is
// not zero; else the sign is arbitrary). Empty when neither is available.
std::optional<MirrorPlane> mirrorPlaneFromPoints(const std::map<FeaturePointId, glm::dvec3>& points,
                                                 const glm::dvec3& leftHint = glm::dvec3(0.0));

// Improves `start` from the mesh's own symmetry: vertices are reflected, matched to their nearest vertex, and
// the plane is refitted to those pairs (trimmed), `iterations` times. Keeps `start`'s side as the left.
MirrorPlane refineMirrorPlane(const MeshIndex& model, const MirrorPlane& start, int iterations = 40);

// The target's plane: from the accepted points when at least 2 pairs or 1 pair and 2 midline points are
// accepted; otherwise from the mesh, started from the guide's own plane (from all its points) carried over by
// `guideToTarget` (a shape alignment). `guidePoints` may be empty, then the start is the plane x = centroid.x.
MirrorPlane estimateMirrorPlane(const MeshIndex& target, const FdpFile& accepted, const FdpFile& guidePoints,
                                const Similarity& guideToTarget);

// The surface that `surface` becomes when mirrored: the one most of its reflected vertices land nearest to
// (itself for the skin, RightEye for LeftEye). -1 when the surface has no finite vertex.
int mirroredSurface(const MeshIndex& model, const MirrorPlane& plane, int surface);

// The vertex for the mirror partner of a point on `from`: the nearest vertex of the mirrored surface to the
// reflected position, skipping `used` vertices when another is left. Empty when `from` is not a vertex of the
// model or the mirrored surface has no vertex.
std::optional<VertexRef> mirrorPoint(const MeshIndex& model, const MirrorPlane& plane, const VertexRef& from,
                                     const std::vector<VertexRef>& used = {});

// "Mirror all on this side": for every point of `points` on `side` (Left or Right) whose partner is not
// defined, the partner at its mirrored vertex, avoiding vertices already used by `points` or by each other.
// Points whose vertex the model lacks are skipped.
std::vector<FeaturePoint> mirrorSide(const MeshIndex& model, const MirrorPlane& plane, const FdpFile& points,
                                     FaceSide side);

}  // namespace fdp::assist
