#pragma once

// Internal to fdp_facegen: the builders of the individual surfaces. They work in head centimetres (see
// anatomy.h) and leave normals to the caller, which computes them after the pose.

#include "anatomy.h"
#include "face_generator.h"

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
};

struct SkinMesh {
    FaceSurface surface;
    // The vertices of the mouth line between the inner lip corners, one list per lip: each lip has its own copy.
    std::vector<std::uint32_t> upperLipCut;
    std::vector<std::uint32_t> lowerLipCut;
};

// Indices into FaceModel::surfaces, in the order generateFace builds them.
enum SurfaceIndex : int { kSkin = 0, kLeftEye, kRightEye, kUpperTeeth, kLowerTeeth, kTongue, kSurfaceCount };

SkinMesh buildSkin(const Anatomy& anatomy, std::size_t vertexBudget, bool texCoords,
                   std::vector<RawLandmark>& landmarks);

// `left` picks the eye at +x. The gaze is +z; the pupil is the front pole vertex.
FaceSurface buildEye(const Anatomy& anatomy, bool left, std::size_t vertexBudget, bool texCoords,
                     std::vector<RawLandmark>& landmarks);

FaceSurface buildTeeth(const Anatomy& anatomy, bool upper, std::size_t vertexBudget, bool texCoords,
                       std::vector<RawLandmark>& landmarks);

FaceSurface buildTongue(const Anatomy& anatomy, std::size_t vertexBudget, bool texCoords,
                        std::vector<RawLandmark>& landmarks);

}  // namespace fdp::facegen::detail
