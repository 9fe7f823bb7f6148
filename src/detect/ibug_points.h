#pragma once

// Which MPEG-4 feature points the 68 iBUG landmarks give, and how far to trust each (from
// ../shared/ibug68-to-mpeg4.md, checked on the generated faces and the realistic head). No Qt.

#include "fdp/feature_points.h"

#include <span>
#include <string_view>
#include <vector>

namespace fdp::detect {

enum class LandmarkTag {
    Definition,  // the landmark is the feature point by both definitions
    Near,        // the nearest landmark, or the mean of two: close, not exact
    Silhouette,  // drawn on the image's outline (the jaw line): where it lands on the mesh depends on the view
};

struct LandmarkPoint {
    FeaturePointId id;
    std::vector<int> landmarks;  // the point is at the mean of these (0-based iBUG indices)
    LandmarkTag tag = LandmarkTag::Definition;
    bool pupil = false;  // the eye's centre, taken onto the eyeball behind the lids
};

// Every point the markup gives, in catalogue order.
std::span<const LandmarkPoint> landmarkPoints();
// 0..1: how much a landmark of this tag is trusted, as an anchor and in the confidence.
float tagWeight(LandmarkTag tag);
// "landmark", "near a landmark", "landmark on the silhouette".
std::string_view tagText(LandmarkTag tag);

}  // namespace fdp::detect
