#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/point_formats.h"
#include "vrml/loader.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fdp::cli {

namespace {

constexpr const char* kImportUsage = R"(usage: fdptool import MODEL IN --format json|csv|pp -o OUT.fdp

Reads feature points written by another tool (docs/point-formats.md) and writes them as a .fdp for MODEL. Each
point goes to its surface.vertex when IN gives one that MODEL has, else to the nearest vertex (on the surface
IN names, when MODEL has it); one line per point says which.

Exit status: 0 written, 1 IN has errors (file:line:column) or OUT not written, 2 wrong arguments or an
unreadable model.
)";

}  // namespace

int runImport(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    std::optional<PointFormat> format;
    const auto wrong = [&](const std::string& message) {
        err << "fdptool import: " << message << "\n" << kImportUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read =
        readArguments(args, {{}, {"--format", "-o"}, 2, "give one model and one input file"}, {"import", kImportUsage},
                      out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const std::string output = read->valueOr({"-o"});
    if (const std::string* v = read->value({"--format"}))
        if (!(format = parsePointFormat(*v)) || !canImport(*format))
            return wrong("cannot import format '" + *v + "' (json, csv or pp)");
    if (inputs.size() < 2)
        return wrong("give a model and an input file");
    if (!format)
        return wrong("give --format json|csv|pp");
    if (output.empty())
        return wrong("give the output .fdp with -o");

    const std::optional<vrml::Scene> scene = loadModel(inputs[0], err);
    if (!scene)
        return 2;
    std::ifstream in(inputs[1], std::ios::binary);
    if (!in) {
        err << inputs[1] << ": error: cannot open the file\n";
        return 1;
    }
    std::ostringstream text;
    text << in.rdbuf();
    const PointImportResult imported = importPoints(text.str(), *format, inputs[1]);
    for (const FdpDiagnostic& d : imported.diagnostics)
        err << d.format() << '\n';
    if (imported.hasErrors()) {
        err << "fdptool import: " << inputs[1] << " has errors; nothing written\n";
        return 1;
    }
    const SnapResult snapped = snapToModel(imported.points, geometryOf(*scene));
    for (const std::string& note : snapped.notes)
        out << note << '\n';
    std::string error;
    if (!writeFdpFile(snapped.file, output, &error)) {
        err << "fdptool import: " << error << '\n';
        return 1;
    }
    out << "wrote " << snapped.file.points.size() << " points to " << output << '\n';
    return 0;
}

}  // namespace fdp::cli
