#pragma once

#include <ostream>
#include <span>
#include <string_view>

namespace fdp::cli {

// Each command takes its own arguments (after the command name) and returns the process exit code:
// 0 success, 1 the input could not be read or processed, 2 the arguments were wrong.
int runInfo(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runMakeFace(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// rematch and validate report their verdict in the exit code instead: see their usage texts.
int runRematch(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runValidate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// lips: 1 when lip mode cannot be admitted (points missing).
int runLips(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// suggest: 1 when nothing could be suggested, 2 for wrong arguments and unreadable inputs.
int runSuggest(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// detect: 1 when no face was found or the model is empty (nothing written), 2 for wrong arguments and
// unreadable inputs.
int runDetect(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// export, import: the points in other tools' formats (docs/point-formats.md).
int runExport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
int runImport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// convert: any model format to VRML97 with the surface numbering kept (docs/model-formats.md).
int runConvert(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);
// clone: the guide face's MPEG-4 motion cloned onto a model, written as animated VRML97 or glTF 2.0 (or a posed
// still); 1 when an input cannot be read or cloning is impossible.
int runClone(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace fdp::cli
