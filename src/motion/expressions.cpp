#include "expressions.h"

namespace fdp::motion {

std::span<const Preset> expressions() { return {}; }
std::span<const Preset> visemes() { return {}; }
std::span<const Keyframe> testSequence() { return {}; }
float testSequenceDuration() { return 0.0f; }
Pose poseAt(std::span<const Keyframe>, float) { return {}; }

}  // namespace fdp::motion
