#pragma once

// A guide face with its motion: the model, its feature points (NAME.fdp beside it) and its morph targets
// (NAME.morphs.json[.gz] beside it, motion_file.h), the source that cloning copies from. Plain C++20, no Qt.

#include "motion_set.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "vrml/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace fdp::motion {

struct AnimatedGuide {
    std::string path;
    vrml::Scene scene;
    FdpFile points;
    MotionSet motion;
};

struct AnimatedGuideResult {
    std::optional<AnimatedGuide> guide;  // empty when the model, its points or its motion could not be used
    std::string error;                   // why, naming the file: "standard.morphs.json.gz: ...", when empty
};

// Reads the VRML97 model at `modelPath`, the .fdp beside it and the motion file beside it. Fails, saying which
// file and why, when any is missing or unreadable (a .fdp with damaged lines too), or when the motion does not
// fit the model (motionMismatch).
AnimatedGuideResult loadAnimatedGuide(const std::string& modelPath);

// Why `motion` cannot animate `model`: a different number of surfaces, or a surface with another vertex count
// ("surface 3 'UpperTeeth' has 410 vertices, the motion was made for 388"). Empty when it fits.
std::string motionMismatch(const MotionSet& motion, const ModelGeometry& model);

// The MotionSet's surface records for `model` (names and vertex counts), for a motion made for it.
std::vector<MotionSet::SurfaceRecord> surfaceRecordsOf(const ModelGeometry& model);

}  // namespace fdp::motion
