#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/point_formats.h"
#include "sys/atomic_file.h"
#include "vrml/loader.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fdp::cli {

namespace {

constexpr const char* kExportUsage = R"(usage: fdptool export MODEL FDP --format FORMAT -o OUT

Writes the feature points of FDP in a format other tools read (docs/point-formats.md). MODEL gives the surface
names. FORMAT is one of:

  json    fdpedit's documented JSON (ids, positions, surface index and name, vertex)
  csv     id,x,y,z,surface,surface_name,vertex
  pp      MeshLab PickPoints (positions and ids only)
  ljson   landmarker.io LJSON v2 (positions only; the 84 points in catalogue order, undefined ones null)
  xface   Xface's XML FDP, file version 0.2 (control vertex and submesh name; no positions)

'-o -' writes to standard output. Exit status: 0 written, 1 an input could not be read or OUT not written,
2 wrong arguments.
)";

}  // namespace

int runExport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    std::optional<PointFormat> format;
    const auto wrong = [&](const std::string& message) {
        err << "fdptool export: " << message << "\n" << kExportUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read =
        readArguments(args, {{}, {"--format", "-o"}, 2, "give one model and one .fdp file"}, {"export", kExportUsage},
                      out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const std::string output = read->valueOr({"-o"});
    if (const std::string* v = read->value({"--format"}); v && !(format = parsePointFormat(*v)))
        return wrong("unknown format '" + *v + "'");
    if (inputs.size() < 2)
        return wrong("give a model and a .fdp file");
    if (!format)
        return wrong("give --format json|csv|pp|ljson|xface");
    if (output.empty())
        return wrong("give the output file with -o");

    const std::optional<vrml::Scene> scene = loadModel(inputs[0], err);
    if (!scene)
        return 1;
    const std::optional<FdpFile> points = readPoints(inputs[1], "export", "nothing written", err);
    if (!points)
        return 1;
    const std::vector<FdpFile::SurfaceRecord> surfaces = surfaceRecords(geometryOf(*scene));
    const std::string text =
        exportPoints(*points, *format, surfaces, std::filesystem::path(inputs[0]).filename().string());
    if (output == "-") {
        out << text;
        return 0;
    }
    if (std::string failure; !sys::writeFileAtomically(output, text, &failure)) {
        err << "fdptool export: cannot write " << output << ": " << failure << '\n';
        return 1;
    }
    std::size_t skipped = 0;
    if (*format == PointFormat::Xface)
        for (const FeaturePoint& p : points->points)
            skipped += p.positionOnly() ? 1 : 0;
    out << "wrote " << points->points.size() - skipped << " points to " << output << " (" << pointFormatName(*format)
        << ")\n";
    if (skipped)
        out << skipped << " position-only points left out: Xface needs a vertex\n";
    return 0;
}

}  // namespace fdp::cli
