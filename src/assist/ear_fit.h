#pragma once

// Local refinement of the ears after the surface registration (issue 17). The registration moves a guide ear
// with the skin around it but does not fit the ear's own shape: on a head whose ears sit lower or are shaped
// otherwise than the guide's, the registered ear floats above the target's (10.1 on the scalp). For each ear (the
// guide's group-10 points of one side) the guide's skin region of that ear (its connected part when the ear is
// one, else the vertices near its points, and a little of the head around it) is carried through the
// registration and fitted to the target's surface near it by a local trimmed two-way ICP (a similarity; pairs
// whose normals disagree are dropped). The fit is kept only when it is convincing: the ear's residual drops
// clearly and the turn, scale change and shift stay plausible; otherwise the ear stays where the registration
// put it. Plain C++20 + GLM.

#include "assist/mesh_index.h"
#include "assist/similarity.h"
#include "assist/surface_matching.h"
#include "assist/surface_registration.h"
#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"

#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace fdp::assist {

struct EarFitOptions {
    bool enabled = true;
    // What is fitted is the auricle: on the guide, the ear's vertices farther than this from its head (face
    // sizes); on the target, the vertices near the registered guide auricle as far from the registered guide head.
    double standOff = 0.05;
    // How far off (face sizes) the registration may have left the ear: the fit starts from the best translation
    // within this distance, on a grid of this step, mostly along the head's side.
    double searchRadius = 0.2, searchStep = 0.02;
    int iterations = 30;
    // A pair farther apart than this (face sizes, annealed geometrically from the first to the last round) or
    // whose normals are more than about 60 degrees apart is dropped; of the rest the closest `keepShare` count.
    double rejectStart = 0.12, rejectEnd = 0.05;
    double normalCosine = 0.5;
    double keepShare = 0.95;
    // The fit scales the ear by at most `maxScale` either way (a mild change of size; beyond it the rounds are
    // rigid). It is kept when the auricles' distance (each point's to the other's nearest, both ways, capped at
    // `scoreCap` face sizes, the cap where the normals disagree) falls below `minGain` of the registration's, and
    // it turns the ear by at most `maxTurnDegrees` and shifts it by at most `maxShift` face sizes.
    double scoreCap = 0.06;
    double minGain = 0.9;
    double maxTurnDegrees = 30.0;
    double maxScale = 1.1;
    double maxShift = 0.25;
    // The ear moves along the head's side; off the head or into it by at most this (face sizes).
    double maxLift = 0.0;
};

// The outcome of one ear's fit.
struct EarFitResult {
    bool tried = false;     // the side has ear points and a region to fit
    bool accepted = false;  // the fit convinced: `transform` moves the ear's points
    Similarity transform;   // in target space, applied after the registration; identity when not accepted
    double before = 0.0;    // the ear's residual as the registration left it (face sizes)
    double after = 0.0;     // and after the fit (face sizes)
    double turnDegrees = 0.0, scale = 1.0, shift = 0.0;  // of the fitted transform (shift in face sizes)
    const char* why = "";                                // why it was not accepted
};

// What an ear fit needs from a suggestion: the guide (its index, points and connected parts), the target, and the
// registration with the guide-to-target surface matches and the face size (target units) it found.
struct EarFitInput {
    const MeshIndex& guide;
    const FdpFile& guidePoints;
    const std::vector<std::vector<int>>& parts;  // per guide surface, per vertex, its connected part
    const MeshIndex& target;
    const SurfaceRegistration& registration;  // its orientation and affine part (the normals' map)
    // Where the registration puts a guide position (an ensemble's average; registration.apply for one run).
    const std::function<glm::dvec3(const glm::dvec3&)>& map;
    const std::vector<SurfaceMatch>& surfaces;  // per guide surface
    double faceSize = 1.0;                      // target units
    double guideScale = 1.0;                    // target units per guide unit (the similarity's scale)
};

// Fits the ear of `side` (Left or Right).
EarFitResult fitEar(const EarFitInput& input, FaceSide side, const EarFitOptions& options = {});

// The ear fits of a suggestion, made for a side on first need, so an ear that was found absent is never fitted.
class EarFits {
public:
    // `skipped`: ids whose side is not fitted (accepted points hold that ear already).
    EarFits(const EarFitInput& input, std::span<const FeaturePointId> skipped, const EarFitOptions& options)
        : m_input(input), m_skipped(skipped), m_options(options)
    {}

    // `registered` (the point's place after the registration) moved by its side's fit when `id` is an ear point
    // and the fit convinced; else `registered` itself.
    glm::dvec3 refine(FeaturePointId id, const glm::dvec3& registered);
    // The side's fit, if it was made.
    const std::optional<EarFitResult>& of(FaceSide side) const { return m_fits[side == FaceSide::Left ? 0 : 1]; }

private:
    const EarFitInput& m_input;
    std::span<const FeaturePointId> m_skipped;
    const EarFitOptions& m_options;
    std::array<std::optional<EarFitResult>, 2> m_fits;
};

}  // namespace fdp::assist
