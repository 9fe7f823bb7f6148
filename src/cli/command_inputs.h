#pragma once

// What most fdptool commands read first: a model and a .fdp file, each with its diagnostics printed to the
// error stream in the file:line:column form. The exit code for a failure is the caller's (see commands.h).

#include "fdp/fdp_file.h"
#include "render/renderer.h"
#include "vrml/loader.h"

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::cli {

// The scene of `path` in any format fdptool reads (import/model_import.h); nullopt, after printing why, when it
// cannot be read.
std::optional<vrml::Scene> loadModel(const std::string& path, std::ostream& err);

// The points of `path`; nullopt when the file cannot be read or has damaged lines (a command never acts on a
// file that silently lost lines): prints the diagnostics and "fdptool COMMAND: PATH has errors; CONSEQUENCE".
std::optional<FdpFile> readPoints(const std::string& path, std::string_view command, std::string_view consequence,
                                  std::ostream& err);

// The standard guide face: installed beside the executable's share folder, else in the source tree it was built
// from (as the editor finds it).
std::string standardGuideFace();
// NAME.fdp beside NAME.wrl or NAME.wrl.gz.
std::string fdpBeside(const std::string& model);

// A guide face: its scene and the points of GUIDE.fdp beside it; nullopt, after printing why, when either cannot be
// read ("fdptool COMMAND: ... has errors; nothing written").
struct GuideInput {
    vrml::Scene scene;
    FdpFile points;
};
std::optional<GuideInput> loadGuide(const std::string& path, std::string_view command, std::ostream& err);

// The texture of each surface that fdptool decodes without Qt (SGI, PNG); the others are left empty, with a
// warning "fdptool COMMAND: warning: ..." each.
std::vector<image::TextureImage> loadTextures(const vrml::Scene& scene, std::string_view command, std::ostream& err);

}  // namespace fdp::cli
