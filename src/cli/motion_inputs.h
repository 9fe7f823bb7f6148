#pragma once

// What fdptool clone and fdptool render --pose share: the guide face with its motion (motion/animated_guide.h),
// cloned onto a model through its points (motion/clone.h), and the clone report printed.

#include "fdp/fdp_file.h"
#include "motion/clone.h"
#include "vrml/scene.h"

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace fdp::cli {

// The guide at `guidePath` (empty: the standard guide face) cloned onto `model` with `points`. Prints the clone
// report to `out`. nullopt, after printing why to `err` ("fdptool COMMAND: ...; CONSEQUENCE"), when the guide or its
// motion cannot be read, the points are empty, or cloning gives no motion.
std::optional<motion::CloneResult> cloneOntoModel(const vrml::Scene& model, const FdpFile& points,
                                                  std::string guidePath, std::string_view command,
                                                  std::string_view consequence, std::ostream& out, std::ostream& err);

// "cloned N FAPs (guide ...)", then the missing points, the skipped FAPs and the warnings, one line each.
void printCloneReport(const motion::CloneResult& result, const std::string& guidePath, std::ostream& out);

}  // namespace fdp::cli
