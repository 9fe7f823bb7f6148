#pragma once

// Points the registered guide face cannot know, read off the model's own geometry after the placement
// (placement.h): the eyebrows under the model's brow mesh, the chin's bottom and boss on its midline profile, the
// ears' lower and contact points on the auricle.
// Each rule applies only when the geometry shows the part clearly; otherwise it leaves the point as the
// registration put it. Given points are never moved. No Qt.

#include "assist/mesh_index.h"
#include "detect/placement.h"

#include <glm/vec3.hpp>

#include <vector>

namespace fdp::detect {

// The face's frame in the world (FaceSearch::front, up, left): front the way the face looks, left the subject's
// left (+x of the MPEG-4 face). Need not be exactly orthonormal.
struct FaceFrame {
    glm::vec3 front{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f}, left{1.0f, 0.0f, 0.0f};
};

// Lengths in face sizes (|3.5 - 2.1|), angles in degrees.
struct RefinementOptions {
    bool brows = true;
    bool chin = true;
    // The chin's corners 2.11/2.12, when the chin has a flat, level underside (as for 2.1 below): on the chin's
    // lower outline in the frontal plane through 2.1, halfway across between 8.7 and 8.3 (8.8 and 8.4), the
    // middle of the MPEG-4 constraint's band (jaw_corners.cpp). A round chin has no corner there: they stay.
    bool chinCorners = true;
    bool ears = true;
    // The tongue's 6.2-6.4 from its tip 6.1 (tongue_points.h), this far behind it (face sizes, the guide's own:
    // placePoints sets it); 0 leaves them.
    float tongueDepth = 0.0f;
    // A brow mesh: a part of a surface that holds no point, on one side of the midline, whose vertices lie (90th
    // percentile) within `browGap` in front of the skin, at least `browLength` long across the face and at most
    // `browAspect` times that tall, whose mean lies `browAbovePupil` above the pupil (between the values) and
    // that keeps `browEyeClearance` from the eyeball (eyelashes touch it).
    float browGap = 0.06f;
    float browLength = 0.2f;
    float browAspect = 0.6f;
    float browAbovePupil[2] = {0.05f, 0.4f};
    float browEyeClearance = 0.02f;
    // The chin's bottom 2.1, when the chin has a flat, level underside (3 or more midline vertices facing down
    // within 10 degrees, spanning 0.15 face sizes in depth, on a line level within 5 degrees): the most frontward
    // midline vertex below the boss whose normal lies within `chinDownAngle` of the face's down and that lies
    // within `chinOffUnderside` of the underside's line. Otherwise 2.1 stays.
    float chinDownAngle = 20.0f;
    float chinOffUnderside = 0.01f;
    // The chin boss 2.10: moved only when the chin comes this far forward of the hollow under the lower lip.
    float chinProminence = 0.005f;
    // The ears' lower and contact points (10.5-10.10) on the model's auricle: the skin near the placed ear that
    // stands more than `earStandOff` out of a smooth surface fitted to the head around it (ear_points.cpp).
    float earStandOff = 0.03f;
    // The midline: skin vertices within this many vertex spacings of the mirror plane.
    float midlineBand = 0.6f;
};

// Refines `placement`'s points on `target` (the model the placement was made on); returns the ids it moved.
// `faceSize` is |3.5 - 2.1| (Suggestions::faceSize).
std::vector<FeaturePointId> refineFeatures(const assist::MeshIndex& target, const FaceFrame& frame, float faceSize,
                                           Placement& placement, const RefinementOptions& options = {});

}  // namespace fdp::detect
