#pragma once

// Internal to fdp_facegen: the skin as a parametric surface. A smooth implicit solid (cranium, face, jaw, chin,
// neck, cheek bones, brow ridges, nose) is sampled along rays from one point inside the head; the ray of design
// parameters (theta, phi) (theta around the vertical axis, 0 at the front and positive toward +x; phi from +y
// down) gives the base surface. The lips are a displacement along those rays, cut apart on the row
// phi = mouthPhi(); the eyelids pull the base surface onto a shell around each eyeball, with the eye opening
// sunk inside the eyeball.

#include "anatomy.h"

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace fdp::facegen::detail {

class SkinShape {
public:
    explicit SkinShape(const Anatomy& anatomy);

    const Anatomy& anatomy() const { return m_a; }

    // The implicit solid in head centimetres: negative inside.
    float field(const glm::vec3& p) const;
    // Distance from `origin` along the unit `dir` to the outermost crossing of the solid's surface.
    float castRay(const glm::vec3& origin, const glm::vec3& dir) const;
    // Distance from `origin`, which must be inside, along `dir` to the first crossing.
    float castRayFromInside(const glm::vec3& origin, const glm::vec3& dir) const;

    // The final skin point of design parameters (theta, phi). On the mouth row between the inner lip corners
    // `lipSide` picks the upper (+1) or lower (-1) lip's copy; elsewhere it is ignored.
    glm::vec3 point(float theta, float phi, int lipSide = 0) const;

    // The skin point in eye-local direction (alpha, beta) from the centre of eye `eye` (0 left, 1 right):
    // alpha is the azimuth toward the face's outside (temple), beta the elevation, both in radians.
    glm::vec3 eyePoint(int eye, float alpha, float beta) const;
    glm::vec3 eyeCenter(int eye) const;

    float mouthPhi() const { return m_mouthPhi; }
    float cornerTheta() const { return m_cornerTheta; }  // outer lip corners at +-cornerTheta
    float innerTheta() const { return m_innerTheta; }    // inner lip corners; the lips are cut between them
    // The vermilion border (outer lip contour) of the upper or lower lip at s = theta / cornerTheta in [-1, 1].
    float lipBorderPhi(float s, bool upper) const;

    // Eyelid geometry in eye-local angles (see eyePoint).
    struct Fissure {
        float alpha0, halfWidth, tilt, upper, lower;
    };
    const Fissure& fissure() const { return m_fissure; }
    float upperLidBeta(float alpha) const;
    float lowerLidBeta(float alpha) const;
    // Signed distance (radians) outside the eye opening's outline of the middle of the lid's rim, which stands
    // just proud of the eyeball.
    float marginOffset() const { return m_marginOffset; }

private:
    glm::vec3 rayDir(float theta, float phi) const;
    glm::vec3 rawBasePoint(float theta, float phi) const;  // without the mouth-row warp
    float warp(float theta) const;
    float lipOffset(float theta, float phi) const;
    float lipGapShift(float theta, float phi, int lipSide) const;
    glm::vec3 applyEye(int eye, const glm::vec3& p) const;
    float lidRadius(float alpha, float beta) const;

    Anatomy m_a;
    float m_mouthPhi = 0.0f;
    float m_cornerTheta = 0.0f;
    float m_innerTheta = 0.0f;
    float m_mouthRadius = 1.0f;  // ray length at the middle of the mouth, to turn angles into lengths
    float m_warpTheta = 0.0f;    // the mouth-row warp acts for |theta| < m_warpTheta
    std::array<float, 65> m_warp{};
    Fissure m_fissure{};
    float m_marginOffset = 0.0f;
};

struct RawLandmark;
struct SkinMesh;

// Appends both ears to the skin mesh as connected components of their own (helix rim, concha, tragus, lobe),
// their roots buried in the side of the head, and places 10.1-10.10 on their vertices.
void addEars(const SkinShape& shape, std::size_t vertexBudgetPerEar, bool texCoords, SkinMesh& mesh,
             std::vector<RawLandmark>& landmarks);

// Appends the feature points that lie on the skin (surface kSkin): chin, lips, nose, eyelids, brows, cheeks,
// hairline and skull.
void addSkinLandmarks(const SkinShape& shape, std::vector<RawLandmark>& out);

}  // namespace fdp::facegen::detail
