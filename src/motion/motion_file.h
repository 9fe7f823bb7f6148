#pragma once

// NAME.morphs.json (optionally gzip-compressed, NAME.morphs.json.gz): a MotionSet beside the face it animates.
// The format is documented in docs/motion-cloning.md, "Storage". Reading never throws; bad input gives a message
// with the file, line and column and what was expected.

#include "motion_set.h"

#include <string>
#include <string_view>

namespace fdp::motion {

struct MotionReadResult {
    MotionSet motion;
    bool ok = false;
    std::string error;  // "file:line:column: expected ..." when !ok
};

// `text` is the JSON text (already decompressed); `path` names it in messages.
MotionReadResult readMotion(std::string_view text, const std::string& path);
// Reads `path`, gunzipping when it starts with the gzip magic.
MotionReadResult readMotionFile(const std::string& path);

std::string writeMotion(const MotionSet& motion);
// Atomically (sys::writeFileAtomically); gzip-compressed when `path` ends in ".gz".
bool writeMotionFile(const MotionSet& motion, const std::string& path, std::string* error);

// The motion file beside a model: "face.wrl.gz" -> "face.morphs.json.gz" if it exists, else "face.morphs.json"
// if that exists, else empty.
std::string motionFileBeside(const std::string& modelPath);

}  // namespace fdp::motion
