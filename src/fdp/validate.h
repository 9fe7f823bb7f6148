#pragma once

// What FMC needs of a point set, checked against the model: every required point defined, no vertex used for
// two points, each point on a plausible surface (pupils on the eyeballs, group 6 on the tongue, 9.8-9.11 on the
// teeth, the rest on the skin), left points on the face's left of its midline (in a face frame built from the
// points, so a rotated or z-up model is judged correctly), and vertical order (upper lip above lower lip, upper
// eyelid above lower, ...). Rules and their evidence: docs/validation.md.

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/profile.h"

#include <optional>
#include <string>
#include <vector>

namespace fdp {

struct ValidationIssue {
    enum class Severity { Error, Warning };

    Severity severity = Severity::Error;
    std::optional<FeaturePointId> point;  // the point it is about, when there is one
    std::string rule;     // "missing", "index", "shared-vertex", "surface", "side", "order", "frame" (no point)
    std::string message;  // one sentence for the artist: "8.3 (left corner...) is on the right"
};

struct ValidationReport {
    std::vector<ValidationIssue> issues;  // errors first, then by point in catalogue order

    bool passed() const;  // no errors (warnings allowed)
    int errorCount() const;
    int warningCount() const;
    std::vector<const ValidationIssue*> issuesFor(FeaturePointId id) const;
};

ValidationReport validate(const FdpFile& file, const ModelGeometry& model, const PointProfile& profile);

}  // namespace fdp
