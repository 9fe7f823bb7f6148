#pragma once

// The high-level FAPs as combinations of low-level ones: the 14 visemes of FAP 1 and the 6 expressions of FAP 2
// (ISO/IEC 14496-2), as fdpedit defines them (docs/motion-cloning.md, "Presets"), and the editor's test sequence.

#include "motion_set.h"

#include <span>
#include <string_view>

namespace fdp::motion {

struct Preset {
    std::string_view name;  // "joy", "viseme p b m"
    Pose pose;
};

std::span<const Preset> expressions();  // joy, sadness, anger, fear, disgust, surprise
std::span<const Preset> visemes();      // 1 "p b m" .. 14 "U"

// The test sequence Play runs: open the jaw, smile, blink, raise the brows, a few visemes; keyframes `step`
// seconds apart, blended linearly.
struct Keyframe {
    float time = 0.0f;  // seconds from the start
    Pose pose;
};
std::span<const Keyframe> testSequence();
float testSequenceDuration();
// The pose at `time` (clamped to the sequence), blended between its keyframes.
Pose poseAt(std::span<const Keyframe> keyframes, float time);

}  // namespace fdp::motion
