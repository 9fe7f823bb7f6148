#pragma once

// The last step of cloning: where a cloned morph target would tear the skin (a triangle's longest edge more than
// `limit` times its neutral length, not across the mouth opening or an eye slit), the offsets around it are
// relaxed towards their neighbours' until it no longer does. Needed where the target's proportions squeeze a
// region of the source's motion into much less skin (brows close above the eyes): nearest-point mapping then
// puts strongly and weakly moving source points next to each other. The lips (the UL/LL lists, the artist's
// decision, whose mistakes the motion check must show) and the feature point vertices (whose motion is the
// FAP's definition) are never changed. Internal to fdp_motion.

#include "clone_mapping.h"
#include "motion_check.h"
#include "motion_set.h"

#include <vector>

namespace fdp::motion::detail {

struct RelaxationFace {
    const FaceParts* parts = nullptr;
    const OpeningMask* mask = nullptr;
    std::vector<std::vector<std::uint8_t>> locked;  // per surface, per vertex: never relaxed
};

// Locks the lip vertices and the feature points' vertices of `parts`.
RelaxationFace relaxationFace(const FaceParts& parts, const FdpFile& points, const OpeningMask& mask);

// Relaxes `target` on the skin surfaces in place. Returns the number of vertices whose offsets changed.
int relaxStretch(MorphTarget& target, const RelaxationFace& face, float limit = 2.9f);

}  // namespace fdp::motion::detail
