#pragma once

// A point profile: which feature points an FMC build requires. Validation, the progress count and lip-mode
// admission use the active profile. The default requires all 84 standard points (the thesis admits the lip
// editor only when all are defined). The text format is documented in docs/point-profiles.md.

#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"

#include <string>
#include <string_view>
#include <vector>

namespace fdp {

struct PointProfile {
    std::string name;                      // "All 84 MPEG-4 points"
    std::string description;               // one line, may be empty
    std::vector<FeaturePointId> required;  // sorted, unique, catalogue ids only

    bool isRequired(FeaturePointId id) const;

    // All 84 standard points (groups 2 to 11).
    static PointProfile allStandard();
};

// The points FMC uses as correspondences: the facts file's best evidence (section 4.3, visage's normalizing set
// and FAPU inputs). The panel marks them; it is not a requirement by itself. Sorted, unique.
const std::vector<FeaturePointId>& fmcCorrespondencePoints();
bool fmcUses(FeaturePointId id);

struct ProfileReadResult {
    PointProfile profile;
    std::vector<FdpDiagnostic> diagnostics;  // file:line:column, as for .fdp files
    bool ok = false;                         // false: no usable profile (unreadable, or errors)
};

ProfileReadResult readProfile(std::string_view text, const std::string& path);
ProfileReadResult readProfileFile(const std::string& path);

}  // namespace fdp
