#pragma once

// Facial motion cloning (Pandzic, Graphical Models 2003; Fratarcangeli, Schaerf and Forchheimer, Graphical Models
// 2007): the source face's morph targets carried onto the target face through the feature points of both. A
// radial-basis-function volume morph through the point pairs fits the source onto the target; the pairs are
// refined with the fitted surfaces; every target vertex is mapped onto the fitted source surface of its own kind
// (skin to skin, teeth to teeth, an eye to the same eye, the tongue to the tongue), the lips by the target's
// UL/LL lists onto the source's upper or lower lip, the eyelids by side of the eye slit; each displacement is
// carried through the same morph. Method, limits: docs/motion-cloning.md. Plain C++20 + GLM, no Qt.

#include "motion_set.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/feature_points.h"

#include <atomic>
#include <string>
#include <vector>

namespace fdp::motion {

struct CloneOptions {
    // Correspondence refinement rounds after the first morph (0: the feature points only).
    int refinementRounds = 2;
    // Relax the cloned offsets where they would tear the skin (stretch_relaxation.h). Off only to see the raw
    // transfer (tests).
    bool relaxStretch = true;
    // Keep the moved lids outside the face's eyes (eye_clearance.h): the guide's lids slide over spherical eyes,
    // a face's eyes may bulge further (a cornea). Off only to see the raw transfer (tests).
    bool keepLidsOutsideEyes = true;
};

struct CloneReport {
    std::vector<FeaturePointId> missingPoints;  // points the source has and the target does not (or vice versa)
    // Source FAPs left out because no target vertex takes any of their motion (their moving point missing on the
    // target and no surface of it mapped onto the parts they move, e.g. eyeball turns on a face without eyes). A
    // FAP whose point is missing but whose motion the surface mapping carries is cloned, and named in a warning.
    std::vector<int> fapsSkipped;
    std::vector<std::string> warnings;  // human-readable, one sentence each
    int correspondences = 0;            // point pairs the morph went through, after refinement
    bool cancelled = false;
};

struct CloneResult {
    MotionSet motion;  // for the target model; empty when cloning was impossible (then report.warnings says why)
    CloneReport report;
};

struct CloneInput {
    const ModelGeometry* sourceModel = nullptr;  // the animated face (the guide)
    const FdpFile* sourcePoints = nullptr;       // its feature points (and lip lists, else they are estimated)
    const MotionSet* sourceMotion = nullptr;
    const ModelGeometry* targetModel = nullptr;  // the face being edited
    const FdpFile* targetPoints = nullptr;       // its points and UL/LL lists (estimated when empty)
};

// Never throws. `cancel`, when given and set from another thread, stops early with report.cancelled.
CloneResult cloneMotion(const CloneInput& input, const CloneOptions& options = {},
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace fdp::motion
