#pragma once

// Assisted placement (issue 6): from a guide face whose feature points are known and the points the artist has
// accepted on the target, a suggestion for every other point. The guide is laid over the target by a similarity
// (fitted to the accepted pairs, or to the two meshes' shapes when fewer than 3 pairs fit one), bent through the
// accepted pairs by a thin-plate spline, and each predicted point is snapped to the nearest free vertex of the
// target surface its guide surface matches by position (a pupil on an eyeball, the tongue points on the tongue).
// Plain C++20 + GLM, no Qt: the editor, fdptool suggest and the tests share it.

#include "assist/ear_fit.h"
#include "assist/mesh_index.h"
#include "assist/shape_alignment.h"
#include "assist/similarity.h"
#include "assist/surface_matching.h"
#include "assist/surface_registration.h"
#include "assist/warp.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <glm/vec3.hpp>

#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

namespace fdp::assist {

// A face whose points are known: its geometry (views into the caller's scene, which must outlive every user)
// and its .fdp. Points whose surface.vertex the geometry lacks are used at the position the file stores.
struct GuideFace {
    ModelGeometry geometry;
    FdpFile points;
};

struct SuggestOptions {
    WarpOptions warp{.smoothing = 0.0, .affine = false};
    // Rounds of ICP that refine the similarity fitted to the accepted points, held to them with
    // `acceptedShare` of the weight; 0: the accepted points alone.
    int refineIterations = 8;
    double acceptedShare = 0.5;
    // Below this confidence a suggestion is flagged lowConfidence.
    float lowConfidenceBelow = 0.5f;
    // Empty: every standard point the guide defines and `accepted` does not. Otherwise only these (still
    // skipping accepted ones).
    std::vector<FeaturePointId> only;
    // Registers the guide's surfaces to the target's after the similarity (surface_registration.h: an affine
    // then a non-rigid fit), so heads of other proportions are fitted away from the anchors too. The warp then
    // passes through the anchors of weight 1 from where the registration put them.
    bool registerSurfaces = true;
    RegistrationOptions registration;  // its guideSurfaces are set to the surfaces that hold points
    // Registrations run from as many sample phases (RegistrationOptions::samplePhase), in parallel; a point is
    // where they put it on average. On a coarse mesh one run's points jump between neighbouring vertices with
    // the samples taken (the realistic head's median error ranged 3.4-4.2% over sample counts 2800-3200).
    int registrationRuns = 1;
    // With the registration, a point whose registered place lies farther than this (in face sizes) from every
    // target surface does not exist on the target (ears on a face mask): it goes to Suggestions::absent.
    float absentBeyond = 0.08f;
    // With the registration, the warp through the exact anchors is local: a Gaussian of this width (face
    // sizes); 0 keeps the thin-plate spline. Measured on the placement and detection benchmarks: 0.3 lowered the
    // p90 with 6 accepted from 3.68% to 3.40%, with 3 given (detection) from 6.19% to 5.72%.
    float correctionWidth = 0.3f;
    // With the registration, each ear present on the target is fitted to the target's ear by a local ICP from
    // where the registration put it (ear_fit.h); a fit that does not convince leaves it there.
    EarFitOptions earFit;
};

// A point known on the target with some certainty, e.g. from a landmark detector: it steers the alignment and
// the registration with `weight` (0..1) but is still suggested like any point not accepted. Weight 1 holds the
// registration exactly at it, as an accepted point does; below 1 it pulls in proportion and may be overruled by
// the surfaces. A position off the target's vertices is fine.
struct WeightedAnchor {
    FeaturePointId id;
    glm::vec3 position{0.0f};  // on the target
    double weight = 1.0;
};

// The factor that lowered a suggestion's confidence most (Suggestion::doubt).
enum class Doubt {
    None,             // confidence is not low
    SurfaceMatch,     // the point's guide surface matched its target surface by few votes
    Snap,             // no target vertex near the predicted place
    WarpShift,        // the anchors bent the guide far from where the surfaces put it (a misplaced anchor?)
    ShapeResidual,    // aligned from shapes alone, and they fit badly
    FarFromAnchors,   // no anchor near the point
    SurfaceMismatch,  // the registered guide does not lie on the target near the point
    VertexShared,     // no free vertex left on the surface
};

struct Suggestion {
    FeaturePointId id;
    VertexRef vertex;           // on the target
    glm::vec3 position{0.0f};   // of `vertex`
    glm::vec3 predicted{0.0f};  // where the aligned and warped guide point landed, before snapping
    // 0..1, the product of the factors below; lowConfidence when under SuggestOptions::lowConfidenceBelow.
    float confidence = 0.0f;
    bool lowConfidence = true;
    // What went into the confidence, distances in units of Suggestions::faceSize:
    float warpShift = 0.0f;     // how far the warp moved the aligned guide point
    float snapDistance = 0.0f;  // from `predicted` to `position`
    float surfaceMatch = 0.0f;  // SurfaceMatch::score of the point's guide surface, 0..1
    bool vertexShared = false;  // no free vertex was left on the surface: `vertex` is used by another point
    // From `predicted` to the nearest anchor (accepted or weighted); -1 with none.
    float anchorDistance = -1.0f;
    // Root mean square distance between the registered guide and the target around the point (within 0.15
    // face sizes); -1 without the registration or with no pair there.
    float surfaceResidual = -1.0f;
    Doubt doubt = Doubt::None;  // when lowConfidence: the factor that lowered it most
    // Why the confidence is what it is, for the artist, when the maker of the suggestion says (a detection:
    // "landmark on the silhouette"); suggest() leaves it empty.
    std::string reason;

    // As a .fdp point at `position` on `vertex`.
    FeaturePoint toFeaturePoint() const;
};

enum class AlignmentSource {
    AcceptedPoints,  // a similarity fitted to 3 or more accepted pairs
    Shapes,          // from the two meshes (alignShapes), fewer usable pairs
    Failed,          // nothing to align (empty model); Suggestions::points is empty
};

// A point whose place does not exist on the target; it has no Suggestion.
struct AbsentPoint {
    FeaturePointId id;
    glm::vec3 predicted{0.0f};     // where the registered guide point landed (before the anchors' warp)
    float surfaceDistance = 0.0f;  // from there to the nearest target surface, in face sizes
    const char* reason = "";       // for the UI: "no target surface near its place"
};

struct Suggestions {
    std::vector<Suggestion> points;   // catalogue order
    std::vector<AbsentPoint> absent;  // catalogue order; never in `points`
    AlignmentSource alignedFrom = AlignmentSource::Failed;
    Similarity alignment;                // guide -> target, before the warp
    int warpPairs = 0;                   // anchor pairs of weight 1 the warp passes through
    bool registered = false;             // the guide was registered to the target (SuggestOptions::registerSurfaces)
    float faceSize = 0.0f;               // |3.5 - 2.1| of the guide carried to the target: the unit above
    std::vector<SurfaceMatch> surfaces;  // per guide surface, its target surface (only those points use)

    // nullptr when `id` has no suggestion.
    const Suggestion* find(FeaturePointId id) const;
    std::size_t lowConfidenceCount() const;
};

// Holds what does not depend on the accepted points: nearest-vertex trees of both models and, computed on first
// need and kept, the shape alignment. Construct it once per (guide, target) pair, then call suggest() after
// every accepted point: that costs about 180 ms at 100k target vertices with the surface registration, 30 ms
// without it (bench/suggest_bench.cpp), while
// the first call without 3 accepted points adds the shape alignment (about 1 s at 100k). suggest() is const
// and safe to call from several threads. The engine keeps its own copies of `guide` and `target` (views), so
// they may be temporaries; the scenes they view must outlive the engine.
class SuggestionEngine {
public:
    SuggestionEngine(const GuideFace& guide, const ModelGeometry& target);
    ~SuggestionEngine();

    // Never throws on bad input: accepted points on vertices the target lacks are used at their stored
    // position; ids the guide lacks are ignored. alignedFrom is Failed only when a model has no vertices.
    Suggestions suggest(const FdpFile& accepted, const SuggestOptions& options = {}) const;
    // The same, steered also by weighted anchors (a landmark detector's points; see WeightedAnchor). Anchors of
    // accepted ids, of ids the guide lacks, of weight <= 0 or non-finite positions are ignored.
    Suggestions suggest(const FdpFile& accepted, std::span<const WeightedAnchor> anchors,
                        const SuggestOptions& options = {}) const;

    const MeshIndex& target() const;
    const MeshIndex& guide() const;
    const GuideFace& guideFace() const;
    // The guide-to-target alignment from shapes alone; computed on the first call, then kept.
    const ShapeAlignment& shapeAlignment() const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

// One-off form: builds an engine and asks it once.
Suggestions suggest(const GuideFace& guide, const ModelGeometry& target, const FdpFile& accepted,
                    const SuggestOptions& options = {});

}  // namespace fdp::assist
