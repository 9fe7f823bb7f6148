#pragma once

// MPEG-4 motion for a generated face: a morph target for each low-level FAP the face can express, built from the
// generator's own anatomy (the jaw's hinge, the lips on either side of the mouth cut, the lids round each eyeball,
// the ears, the tongue, the top of the spine). Plain C++20 + GLM, no Qt.

#include "facegen/face_generator.h"
#include "motion/motion_set.h"

#include <vector>

namespace fdp::facegen {

// Every FAP of motion::lowLevelFaps() but those in unexpressedFaps(), each target at the FAP's fullValue in the
// face's own FAP units (motion::measureFapUnits on toFdpFile(model)), its offsets in model units and world space
// (worked out in the unposed head, then turned and scaled with the face's pose), sparse: only the vertices that
// move by more than 1e-7 of the head's height. `model` must be what generateFace returned (its skinParts and
// landmarks intact); a model without them gives an empty set. Deterministic; about 0.1 s at 100k vertices.
motion::MotionSet generateMotion(const FaceModel& model);

// The FAPs generateMotion leaves out: 29 and 30 (dilate_l_pupil, dilate_r_pupil), since the pupil is a texture
// (or the eyeball's front pole), not geometry that could widen.
std::vector<int> unexpressedFaps();

}  // namespace fdp::facegen
