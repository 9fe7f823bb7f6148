#pragma once

// Non-rigid registration of the guide face's surfaces to the target's (issue 17), so that a head of other
// proportions than the guide (wider, deeper, a longer jaw) is fitted where no anchor is: the ears, the jaw
// corners, the back of the skull. Two stages, both started from the guide-to-target similarity:
//  1. a global affine map by trimmed two-way ICP, held toward the similarity and to the anchor pairs: this is
//     what absorbs a non-uniform scale;
//  2. a coarse-to-fine deformation: Gaussian radial basis functions on control nodes farthest-point sampled on
//     the guide, fitted by iterated non-rigid ICP (guide samples to the closest point of their matched target
//     surface, target samples to the nearest guide sample; pairs too far or whose normals disagree are dropped,
//     so parts one model lacks do not pull), its stiffness annealed from stiff to soft, the anchors held by
//     weight.
// The result maps any guide position to the target. Method and measurements: docs/assisted-placement.md.
// Plain C++20 + GLM.

#include "assist/mesh_index.h"
#include "assist/similarity.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::assist {

// A guide position and where it lies on the target, with a weight 0..1 (1: an accepted point; less: a detected
// landmark one trusts less). Pairs of weight 0 are ignored.
struct WeightedPair {
    glm::dvec3 from{0.0};  // guide
    glm::dvec3 to{0.0};    // target
    double weight = 1.0;
};

struct RegistrationOptions {
    // Guide surfaces that are fitted (those that hold points); empty: all. Each is paired with the target
    // surface it matches by position after the affine stage (matchSurfaces).
    std::vector<int> guideSurfaces;
    std::size_t samples = 1500;  // vertices of each model that take part, spread over them
    // Where in each step of `samples` the vertex taken lies (0..1): another phase is another set of samples, and
    // so another of the nearby fits a coarse mesh allows (SuggestOptions::registrationRuns averages several).
    double samplePhase = 0.5;
    int affineIterations = 12;
    // Pull of the affine stage toward the similarity, relative to the data (the samples' spread).
    double affineStiffness = 0.02;
    // The anchors' share of the total weight in the affine and in the non-rigid stage (at weight 1 each). In the
    // second, anchors of weight 1 count only heldAnchorFactor (0: not at all; 0.1 measured no better): one is
    // met exactly by the warp that SuggestionEngine lays over the registration, and a misplaced one must show there as
    // a warp shift rather than bend the registered surfaces onto itself.
    double anchorShare = 0.5;
    double nonRigidAnchorShare = 0.2;
    double heldAnchorFactor = 0.0;  // what an anchor of weight 1 counts in the non-rigid stage (see above)
    // Coarse-to-fine levels: nodes, kernel width and the distance beyond which a pair is dropped (both in units
    // of the face size |3.5 - 2.1|) per level. The coarse levels reach farther, so a part the similarity left
    // far off (an ear of a wider head) is still pulled in; the fine ones drop what the target lacks.
    struct Level {
        int nodes;
        double width;
        double rejectFar;
    };
    std::vector<Level> levels = {{40, 0.6, 0.15}, {120, 0.3, 0.1}, {300, 0.12, 0.06}};
    int iterationsPerLevel = 4;
    // Stiffness of a level's first and last iteration (annealed geometrically between them).
    double stiffStart = 1.0, stiffEnd = 0.05;
    // A pair farther apart than its level's rejectFar, or than `rejectMedian` times the round's median distance
    // (whichever is larger), is dropped; so is one whose normals are more than about 60 degrees apart.
    double rejectMedian = 3.0;
    double normalCosine = 0.5;
};

class SurfaceRegistration {
public:
    // The identity.
    SurfaceRegistration() = default;

    // Where a guide position lands on the target.
    glm::dvec3 apply(const glm::dvec3& guidePoint) const;
    const glm::dmat3& affineLinear() const { return m_linear; }
    // The affine stage alone.
    glm::dvec3 applyAffine(const glm::dvec3& guidePoint) const { return m_linear * guidePoint + m_translation; }
    // The root mean square distance between the registered guide and the target over the last round's kept
    // pairs, and the same near a registered position (within `radius`; -1 when no pair lies there), in target
    // units.
    double residual() const { return m_residual; }
    double residualNear(const glm::dvec3& registered, double radius) const;
    // The guide surfaces' target surfaces found after the affine stage (-1: none), per guide surface.
    const std::vector<int>& matchedSurfaces() const { return m_matched; }
    // +1 when the two models' triangles are wound alike, -1 when one is wound the other way round.
    double orientation() const { return m_orientation; }
    // False when the registration could not run (too few samples): apply() is then the starting similarity.
    bool ok() const { return m_ok; }

    // One level of the deformation: a displacement sum_j weights[j] exp(-|p - nodes[j]|^2 / (2 width^2)).
    struct Field {
        std::vector<glm::dvec3> nodes;  // in target space, after the affine stage and the coarser levels
        std::vector<glm::dvec3> weights;
        double width = 1.0;
        glm::dvec3 apply(const glm::dvec3& p) const;  // the displacement at p
    };

private:
    friend SurfaceRegistration registerSurfaces(const MeshIndex&, const MeshIndex&, const Similarity&, double,
                                                std::span<const WeightedPair>, const RegistrationOptions&);
    glm::dmat3 m_linear{1.0};
    glm::dvec3 m_translation{0.0};
    std::vector<Field> m_fields;
    std::vector<glm::vec3> m_residualAt;  // registered guide sample positions of the last round's pairs ...
    std::vector<float> m_residualOf;      // ... and their distances to the target
    std::vector<int> m_matched;
    double m_residual = 0.0;
    double m_orientation = 1.0;
    bool m_ok = false;
};

// Registers `guide` to `target` from `start` (guide -> target). `faceSize` is the guide's |3.5 - 2.1| in target
// units (the unit of the options' distances). `anchors` are guide/target pairs in guide and target coordinates.
// Never throws; returns !ok() and the similarity when a model has too few vertices.
SurfaceRegistration registerSurfaces(const MeshIndex& guide, const MeshIndex& target, const Similarity& start,
                                     double faceSize, std::span<const WeightedPair> anchors,
                                     const RegistrationOptions& options = {});

}  // namespace fdp::assist
