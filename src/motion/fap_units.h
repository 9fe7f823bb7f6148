#pragma once

// FAP units of one face, measured on its neutral feature points (ISO/IEC 14496-2; shared/mpeg4-feature-points.md
// section 2): IRISD0 = 3.1-3.3, ES0 = 3.5-3.6, ENS0 = 3.5-9.15, MNS0 = 9.15-2.2, MW0 = 8.3-8.4, each / 1024.
// Distances are taken along the face's own axes (fdp/face_frame.h), so a turned or Z-up model measures as the
// neutral face would; a unit whose points are missing falls back to a proportion of the others and is named in
// `estimated`.

#include "fap_table.h"
#include "fdp/fdp_file.h"

#include <string>
#include <vector>

namespace fdp::motion {

struct FapUnits {
    // Model units per FAP unit (the neutral distance / 1024); AU in radians.
    double mns = 0.0, mw = 0.0, es = 0.0, ens = 0.0, irisd = 0.0;
    double au = 1e-5;
    // Units that could not be measured from their own points and were estimated (e.g. "IRISD: 3.1 or 3.3
    // undefined, taken as ES / 3"). Empty when all were measured.
    std::vector<std::string> estimated;
    bool valid = false;  // false: not even one unit could be measured (too few points); every unit is then 0

    double of(FapUnit unit) const;
};

FapUnits measureFapUnits(const FdpFile& points);

}  // namespace fdp::motion
