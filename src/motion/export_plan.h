#pragma once

// What the animated exports (animated_vrml.h, gltf_export.h) share: which FAPs are exported and at what value,
// which surfaces each moves, the test sequence to play, and the posed positions. Plain C++20 + GLM, no Qt.

#include "expressions.h"
#include "motion_set.h"
#include "vrml/scene.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::motion {

// A keyframed sequence (expressions.h testSequence()) and how long one loop lasts, in seconds.
struct Sequence {
    std::span<const Keyframe> keyframes;
    float duration = 0.0f;  // at least the last keyframe's time; 0: the last keyframe's time
};

// The test sequence of expressions.h.
Sequence standardSequence();

struct ExportedFap {
    int fap = 0;
    std::string_view name;                // "open_jaw"
    float value = 0.0f;                   // the FAP value the exported target is posed at: the table's full value
    const MorphTarget* target = nullptr;  // its offsets are at target->value; scaled by value / target->value
    float scale() const { return value / target->value; }
};

struct ExportPlan {
    std::vector<ExportedFap> faps;  // ascending FAP number
    // Per surface of the scene: indices into `faps` of those that move it (some offset non-zero).
    std::vector<std::vector<std::size_t>> fapsOfSurface;
    std::vector<std::string> warnings;  // FAPs asked for that the motion has no target for

    bool moves(std::size_t surface) const { return surface < fapsOfSurface.size() && !fapsOfSurface[surface].empty(); }
    // Index into `faps` of `fap`, or -1.
    int indexOf(int fap) const;
};

// What an export wrote, or why it wrote nothing.
struct ExportResult {
    bool ok = false;
    std::string error;                  // why nothing was written; empty when ok
    std::vector<std::string> warnings;  // what the file leaves out, one sentence each
    std::size_t morphTargets = 0;       // FAPs written as morph targets
    std::size_t movingSurfaces = 0;     // surfaces that move in the file (morph targets, sequence or pose)
    std::size_t keyframes = 0;          // keyframes of the test sequence written; 0: no animation
};

// `faps` empty: every target of `motion` (FAPs 3..68 only). Targets with value 0 or naming no known FAP are left
// out with a warning.
ExportPlan planExport(const vrml::Scene& scene, const MotionSet& motion, std::span<const int> faps = {});

// The displacement of every vertex of `surface` (vertexCount of them) when exported FAP `fap` alone has its
// exported value.
std::vector<glm::vec3> denseOffsets(const ExportedFap& fap, int surface, std::size_t vertexCount);

// `pose` restricted to the plan's FAPs (the others 0), so every export plays the same motion.
Pose restrictedPose(const ExportPlan& plan, const Pose& pose);

// The posed positions of every surface (neutral where nothing moves): motion_set.h applyPose over the scene.
std::vector<std::vector<glm::vec3>> posedPositions(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose);

// The creaseAngle of normals computed for moved points (animated_vrml.h writes it; gltf_export.h and
// posedScene() compute with it), smooth over a face's curvature.
inline constexpr float kMovedCreaseAngle = 1.5708f;

// Normals for `surface` drawn at `positions` (its points, moved), as a VRML97 browser computes them for a Shape
// without normals (creaseAngle kMovedCreaseAngle): one per render vertex when the surface's render mesh runs
// parallel to its triangles (each takes one of its corners' normals), else one per position.
std::vector<glm::vec3> computedNormals(const vrml::Surface& surface, std::span<const glm::vec3> positions);

// `scene` with its surfaces at `pose`: positions moved, and the render normals of the surfaces that moved
// recomputed (computedNormals). For drawing a posed face (fdptool render --pose).
vrml::Scene posedScene(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose);

// Keyframes with strictly increasing times in [0, duration] (later ones at an equal or earlier time are dropped,
// with a warning), and the loop's duration; empty when the sequence has fewer than 2 keyframes.
struct CleanSequence {
    std::vector<const Keyframe*> keyframes;
    float duration = 0.0f;
    std::vector<std::string> warnings;
};
CleanSequence cleanSequence(const Sequence& sequence);

}  // namespace fdp::motion
