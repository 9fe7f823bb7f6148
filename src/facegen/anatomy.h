#pragma once

// Internal to fdp_facegen: the proportions of one face. Everything here is in "head centimetres": a 23.3 cm
// head (chin to crown) with y = 0 at the eye line, z = 0 about at the ear canals, +x the face's left. The
// generator scales to model units at the very end.

#include <glm/vec3.hpp>

#include <cstdint>

namespace fdp::facegen::detail {

struct Anatomy {
    // Proportion factors, all 1 for variant 0.
    float faceWidth = 1.0f;   // x of the whole head
    float faceHeight = 1.0f;  // y of the whole head
    float noseLength = 1.0f;
    float mouthWidth = 1.0f;
    float eyeSpacing = 1.0f;
    float jawWidth = 1.0f;

    // The skin is a star-shaped surface seen from here: every grid vertex lies on a ray from this point.
    glm::vec3 rayOrigin{0.0f, -2.0f, -2.0f};
    float neckPhi = 2.83f;  // polar angle (from +y) of the last ray row, where the neck is cut open

    glm::vec3 leftEye{3.05f, 0.0f, 7.25f};  // eyeball centre; the right eye mirrors it
    float eyeRadius = 1.2f;
    float lidThickness = 0.18f;

    float mouthY = -7.8f;        // the lip line (stomion)
    float mouthCornerX = 2.45f;  // outer lip corner (8.3)
    float lipGap = 0.1f;         // opening between the lips at the middle; 0 is closed
    float mouthDip = 0.0f;       // how far the middle of the mouth is lowered (FaceOptions::upperLipDip)

    float occlusalY = -7.95f;     // where the upper teeth meet the lower teeth
    float incisorZ = 8.6f;        // front face of the upper incisors
    float archHalfWidth = 2.35f;  // at the last molars

    glm::vec3 spineTop{0.0f, -5.5f, -3.2f};  // MPEG-4 7.1, the pose pivot

    // Canonical field coordinates from head coordinates: the face width and height factors act as a scale.
    glm::vec3 toCanonical(const glm::vec3& p) const { return {p.x / faceWidth, p.y / faceHeight, p.z}; }
    glm::vec3 fromCanonical(const glm::vec3& p) const { return {p.x * faceWidth, p.y * faceHeight, p.z}; }
};

// The proportions for `variant` (0: the reference face). Deterministic.
Anatomy makeAnatomy(int variant);

constexpr float kHeadHeightCm = 23.3f;

}  // namespace fdp::facegen::detail
