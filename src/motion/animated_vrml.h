#pragma once

// The face written as VRML97 with its MPEG-4 motion (issue 18, fdptool clone -o OUT.wrl), through
// vrml/scene_writer.h's hooks so the surfaces are written exactly as File > Export VRML97 writes them:
// - every surface that moves gets a DEF'd Coordinate node (NAME_Coord) and loses its Normal node (a browser
//   computes normals for the moving points; creaseAngle is written so they come out smooth);
// - one CoordinateInterpolator per exported FAP and surface it moves, DEF FAP3_open_jaw_NAME, key [0 1], keyValue
//   the neutral points then the points with that FAP alone at its full value (fap_table.h). These are the morph
//   targets: VRML97 cannot add interpolators together, so they are not routed; a script or a tool that reads
//   the file combines them (pose = neutral + sum of (value / full value) * (posed - neutral));
// - the test sequence (expressions.h) baked into one CoordinateInterpolator per moving surface (DEF Play_NAME,
//   one key per keyframe), driven by DEF PlayClock TimeSensor { loop TRUE cycleInterval DURATION } through
//   ROUTE PlayClock.fraction_changed TO Play_NAME.set_fraction and ROUTE Play_NAME.value_changed TO
//   NAME_Coord.set_point, so any VRML97 browser plays it on opening the file.
// The file reads back through vrml::loadFile() as the same surfaces in the same order, at the neutral points.
// Plain C++20 + GLM, no Qt.

#include "export_plan.h"
#include "motion_set.h"
#include "vrml/scene.h"

#include <string>
#include <vector>

namespace fdp::motion {

struct AnimatedVrmlOptions {
    std::vector<int> faps;     // the FAPs written (morph targets and sequence); empty: every target of the motion
    bool morphTargets = true;  // false: the sequence only
    Sequence sequence;         // empty: no TimeSensor, no ROUTEs
    float creaseAngle = kMovedCreaseAngle;
};

// The VRML97 text. `outputPath` anchors relative texture urls; `result` (when given) receives the counts and
// warnings (ok and error are left alone).
std::string animatedVrml(const vrml::Scene& scene, const MotionSet& motion, const AnimatedVrmlOptions& options,
                         const std::string& outputPath, ExportResult* result = nullptr);

// Writes animatedVrml() to `path` atomically (sys::writeFileAtomically), gzip-compressed when `path` ends in
// ".gz". Never throws; on failure an existing file is left as it was.
ExportResult writeAnimatedVrml(const vrml::Scene& scene, const MotionSet& motion, const std::string& path,
                               const AnimatedVrmlOptions& options);

// One posed still: the surfaces at `pose`, no interpolators; moved surfaces without their Normal node, as above.
// A FAP of the pose that the motion has no target for is named in the warnings.
std::string posedVrml(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                      const std::string& outputPath, ExportResult* result = nullptr,
                      float creaseAngle = kMovedCreaseAngle);
ExportResult writePosedVrml(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                            const std::string& path, float creaseAngle = kMovedCreaseAngle);

// The DEF names the file uses for one surface, unique in the file (a surface name that two surfaces share, or
// that would collide, gets "_2", "_3", ... ): NAME of NAME_Coord, Play_NAME and FAP3_open_jaw_NAME.
std::vector<std::string> surfaceIdentifiers(const vrml::Scene& scene);

}  // namespace fdp::motion
