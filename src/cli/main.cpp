#include "commands.h"

#include "sys/memory_tuning.h"

#include <filesystem>
#include <iostream>
#include <string_view>
#include <vector>

namespace {

constexpr const char* kUsage = R"(usage: fdptool COMMAND [ARGS]

commands:
  info MODEL [--json] [--vertices]   surfaces, counts, materials, textures, bounds and warnings of a model
  render MODEL -o OUT.png [--size WxH] [--mode MODE] [--view VIEW] [--ortho] [--surface N] [--fdp F]
         [--pose "3=600,..." [--guide G.wrl]]
                                     draw a model off-screen (OSMesa) into a PNG, posed with --pose
  make-face -o OUT.wrl [--vertices N] [--variant K] [--scale S]
                                     write a generated face model (for tests, benchmarks and demos)
  rematch MODEL FDP -o OUT           re-match a .fdp against a re-modelled face; flags points to place again
  validate MODEL FDP [--profile FILE] [--json]
                                     check a .fdp against its model (missing points, sides, order, surfaces)
  lips MODEL FDP [-o OUT.fdp]        upper and lower lip vertices: counts, the doubtful ones, the NUL/NLL lists
  suggest MODEL [--guide GUIDE.wrl] [--fdp PARTIAL.fdp] -o OUT.fdp
                                     suggest every point not yet placed, from a guide face
  detect MODEL [--guide GUIDE.wrl] [--fdp PARTIAL.fdp] -o OUT.fdp [--image DEBUG.png]
                                     find every point with no clicks: landmarks on renders, guide registered
  export MODEL FDP --format json|csv|pp|ljson|xface -o OUT
                                     the points in a format other tools read (docs/point-formats.md)
  import MODEL IN --format json|csv|pp -o OUT.fdp
                                     points from another tool, snapped to MODEL's vertices
  convert IN -o OUT.wrl [--gzip]     any model (.wrl, .obj, .ply, .stl, .gltf, .glb, .fbx, .dae) to VRML97,
                                     surface numbering kept (docs/model-formats.md)
  clone MODEL FDP [--guide G.wrl] -o OUT.wrl|OUT.wrl.gz|OUT.glb|OUT.gltf [--pose "3=600,..."] [--faps LIST]
                                     clone the guide face's MPEG-4 motion onto MODEL; write it animated
                                     (docs/motion-cloning.md)

MODEL may be in any of the formats convert reads.

Run 'fdptool COMMAND --help' for the options of one command.
)";

}  // namespace

// The re-exec costs a second start of the program (OSMesa pulls in LLVM): only worth it for a large model.
static bool namesLargeFile(int argc, char** argv)
{
    constexpr std::uintmax_t kLarge = 32u << 20;
    for (int i = 2; i < argc; ++i) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(argv[i], ec) && std::filesystem::file_size(argv[i], ec) >= kLarge && !ec)
            return true;
    }
    return false;
}

int main(int argc, char** argv)
{
    if (namesLargeFile(argc, argv))
        fdp::sys::relaunchWithMemoryTuning(argv);
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        (args.empty() ? std::cerr : std::cout) << kUsage;
        return args.empty() ? 2 : 0;
    }
    const std::string_view command = args[0];
    const std::span<const std::string_view> rest(args.data() + 1, args.size() - 1);
    if (command == "info")
        return fdp::cli::runInfo(rest, std::cout, std::cerr);
    if (command == "render")
        return fdp::cli::runRender(rest, std::cout, std::cerr);
    if (command == "make-face")
        return fdp::cli::runMakeFace(rest, std::cout, std::cerr);
    if (command == "rematch")
        return fdp::cli::runRematch(rest, std::cout, std::cerr);
    if (command == "validate")
        return fdp::cli::runValidate(rest, std::cout, std::cerr);
    if (command == "lips")
        return fdp::cli::runLips(rest, std::cout, std::cerr);
    if (command == "suggest")
        return fdp::cli::runSuggest(rest, std::cout, std::cerr);
    if (command == "detect")
        return fdp::cli::runDetect(rest, std::cout, std::cerr);
    if (command == "export")
        return fdp::cli::runExport(rest, std::cout, std::cerr);
    if (command == "import")
        return fdp::cli::runImport(rest, std::cout, std::cerr);
    if (command == "convert")
        return fdp::cli::runConvert(rest, std::cout, std::cerr);
    if (command == "clone")
        return fdp::cli::runClone(rest, std::cout, std::cerr);
    std::cerr << "fdptool: unknown command '" << command << "'\n" << kUsage;
    return 2;
}
