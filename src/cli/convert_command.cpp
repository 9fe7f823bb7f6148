#include "commands.h"

#include "arguments.h"

#include "import/model_import.h"
#include "vrml/scene_writer.h"

#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kConvertUsage = R"(usage: fdptool convert IN -o OUT.wrl [--gzip]

Reads the model IN in any format fdptool reads (VRML97 .wrl/.wrl.gz, Wavefront .obj, .ply, .stl, glTF 2.0
.gltf/.glb, .fbx, COLLADA .dae) and writes it as VRML97, the format FMC software reads: one Shape per surface
in surface order, world-space points in numbering order, so a .fdp made on IN refers to OUT unchanged
(docs/model-formats.md). --gzip compresses OUT (also done when OUT ends in .gz or .wrz).

Exit status: 0 written, 1 IN could not be read or OUT not written, 2 wrong arguments.
)";

bool endsWith(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int runConvert(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool convert: " << message << "\n" << kConvertUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read = readArguments(args, {{"--gzip"}, {"-o"}, 1, "give one input model", false},
                                                        {"convert", kConvertUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::string input = read->input(0), output = read->valueOr({"-o"});
    const bool gzip = read->flag("--gzip");
    if (input.empty())
        return wrong("give the model to convert");
    if (output.empty())
        return wrong("give the output file with -o");

    const vrml::LoadResult loaded = import::loadModel(input);
    for (const vrml::Diagnostic& d : loaded.diagnostics)
        err << d.format() << '\n';
    if (!loaded.ok()) {
        err << "fdptool convert: " << input << " could not be read; nothing written\n";
        return 1;
    }
    vrml::WriteOptions options;
    options.gzip = gzip || endsWith(output, ".gz") || endsWith(output, ".wrz");
    const vrml::WriteResult written = vrml::writeSceneFile(*loaded.scene, output, options);
    for (const std::string& w : written.warnings)
        err << "fdptool convert: warning: " << w << '\n';
    if (!written.ok) {
        err << "fdptool convert: " << written.error << '\n';
        return 1;
    }
    const vrml::Scene& scene = *loaded.scene;
    out << "wrote " << scene.surfaces.size() << " surfaces, " << scene.vertexCount() << " vertices, "
        << scene.triangleCount() << " triangles to " << output << '\n';
    return 0;
}

}  // namespace fdp::cli
