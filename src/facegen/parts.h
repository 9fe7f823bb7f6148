#pragma once

// Internal to fdp_facegen: the builders of the individual surfaces. They work in head centimetres (see
// anatomy.h) and leave normals to the caller, which computes them after the pose.

#include "anatomy.h"
#include "face_generator.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace fdp::facegen::detail {

// A feature point as a builder knows it, before scaling, pose and the nearest-vertex search.
struct RawLandmark {
    std::string id;
    glm::vec3 position;  // head centimetres
    int surface = 0;
    // +1: the point is on the upper lip's side of the mouth cut, -1: the lower lip's side, 0: either. The
    // nearest-vertex search skips the other lip's copy of the mouth line.
    int lipSide = 0;
    // The vertex of `surface` the builder put exactly at `position`, or -1: generateFace then moves the nearest
    // free vertex onto `position`.
    int vertex = -1;
    // The vertex that moves onto the point must already lie in this band of heights: keeps an eyelid point on
    // its own lid and a lip border point on its own lip at coarse densities.
    float minY = -INFINITY;
    float maxY = INFINITY;
};

struct SkinMesh {
    FaceSurface surface;
    // The vertices of the mouth line between the inner lip corners, one list per lip: each lip has its own copy.
    std::vector<std::uint32_t> upperLipCut;
    std::vector<std::uint32_t> lowerLipCut;
    // The vertices of both ears (each ear is a connected component of its own, its root buried in the head).
    std::vector<std::uint32_t> earVertices;
    std::vector<SkinPart> parts;  // one per vertex of `surface`
};

// Indices into FaceModel::surfaces, in the order generateFace builds them.
enum SurfaceIndex : int { kSkin = 0, kLeftEye, kRightEye, kUpperTeeth, kLowerTeeth, kTongue, kHair, kSurfaceCount };

class SkinShape;

// The head's skin with its ears (about 3% of the budget each).
SkinMesh buildSkin(const SkinShape& shape, std::size_t vertexBudget, bool texCoords,
                   std::vector<RawLandmark>& landmarks);

// A short-hair cap a few millimetres over the skull, its front edge on the hair line (11.1-11.3), tucked under
// the skin along its edge. Places 11.5 over 11.4.
FaceSurface buildHair(const SkinShape& shape, std::size_t vertexBudget, bool texCoords,
                      std::vector<RawLandmark>& landmarks);

// `left` picks the eye at +x. The gaze is +z; the pupil is the front pole vertex.
FaceSurface buildEye(const Anatomy& anatomy, bool left, std::size_t vertexBudget, bool texCoords,
                     std::vector<RawLandmark>& landmarks);

FaceSurface buildTeeth(const Anatomy& anatomy, bool upper, std::size_t vertexBudget, bool texCoords,
                       std::vector<RawLandmark>& landmarks);

FaceSurface buildTongue(const Anatomy& anatomy, std::size_t vertexBudget, bool texCoords,
                        std::vector<RawLandmark>& landmarks);

// Why a skin vertex may not carry a landmark (a bit set per vertex, see assignLandmarkVertices).
enum SkinVertexFlag : std::uint8_t { kUnderEyeball = 1, kUpperLipCut = 2, kLowerLipCut = 4, kEar = 8 };

// Gives each landmark its own vertex and moves that vertex exactly onto the landmark's point (head
// centimetres, before scale and pose). A landmark with `vertex` set keeps it. Otherwise the vertex is the
// nearest free one on the landmark's surface that is allowed: on the skin not under an eyeball, not on an ear
// (unless it is an ear point), on the mouth cut only for a point of that lip; on the same side of the midline
// (a midline point prefers a midline vertex); within [minY, maxY]. Nearest pairs are settled first, so a crowded
// region at a coarse density moves each vertex as little as it can. Returns the vertex of each landmark.
std::vector<int> assignLandmarkVertices(std::vector<FaceSurface>& surfaces, const std::vector<RawLandmark>& landmarks,
                                        const std::vector<std::uint8_t>& skinFlags);

}  // namespace fdp::facegen::detail
