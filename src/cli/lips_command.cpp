#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/lip_classification.h"
#include "fdp/model_geometry.h"
#include "vrml/loader.h"

#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kLipsUsage = R"(usage: fdptool lips MODEL FDP [-o OUT.fdp]

Classifies the vertices around the mouth of MODEL into upper and lower lip from the feature points of FDP
(docs/lip-classification.md): by FMC's rule (above or below the line through the inner lip corners 2.4 and 2.5)
and by the editor's estimate (the inner lip contours and the mesh's connectivity). Prints the counts of upper,
lower and doubtful vertices, then one line per doubtful vertex: "s.v fmc=CLASS now=CLASS", with "ambiguous"
when the estimate cannot decide. "now" is the class the file's NUL/UL and NLL/LL lists give the vertex, else
the estimate.

  -o, --output FILE   write FDP with the lip lists (every region vertex under its current lip), atomically;
                      FILE may be FDP

Exit status: 0 done, 1 lip mode cannot be admitted (the message names the missing points), 2 wrong arguments or
an input that cannot be read (the messages name file, line and column).
)";

}  // namespace

int runLips(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool lips: " << message << "\n" << kLipsUsage;
        return 2;
    };
    int exitCode = 0;
    const ArgumentSpec spec{{}, {"-o", "--output"}, 2, "give one model and one .fdp file"};
    const std::optional<Arguments> read = readArguments(args, spec, {"lips", kLipsUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const std::string output = read->valueOr({"-o", "--output"});
    if (inputs.size() < 2)
        return wrong("give a model and a .fdp file");

    const std::optional<vrml::Scene> scene = loadModel(inputs[0], err);
    if (!scene)
        return 2;
    const std::optional<FdpFile> points = readPoints(inputs[1], "lips", "not classified", err);
    if (!points)
        return 2;

    const ModelGeometry model = geometryOf(*scene);
    const LipClassificationResult result = classifyLips(*points, model);
    if (!result.classification) {
        err << "fdptool lips: " << result.admission.message << '\n';
        return 1;
    }
    const LipClassification& lips = *result.classification;
    const RestoredLipAssignment restored = restoreLipAssignment(lips, *points);
    int upper = 0, ambiguous = 0;
    for (std::size_t i = 0; i < lips.vertices.size(); ++i) {
        upper += restored.assignment[i] == Lip::Upper;
        ambiguous += lips.vertices[i].ambiguous;
    }
    const int doubtful = lips.doubtfulCount();
    out << "lip region: " << lips.vertices.size() << " vertices; lips "
        << (lips.lipsJoinedAcrossOpening ? "joined across the mouth opening" : "cut apart at the mouth") << '\n';
    out << "upper " << upper << ", lower " << int(lips.vertices.size()) - upper << ", doubtful " << doubtful << " ("
        << doubtful - ambiguous << " FMC's rule gets wrong, " << ambiguous << " ambiguous)\n";
    if (restored.fromFile > 0 || restored.inBothLists > 0)
        out << "from the file's lists: " << restored.fromFile << " vertices"
            << (restored.inBothLists > 0 ? ", " + std::to_string(restored.inBothLists) + " in both lists (ignored)"
                                         : std::string())
            << '\n';
    const std::size_t outside = restored.outsideUpper.size() + restored.outsideLower.size();
    if (outside > 0)
        out << "the file's lists name " << outside << " vertices outside the region; they are kept\n";
    for (std::size_t i = 0; i < lips.vertices.size(); ++i) {
        const LipVertexClass& v = lips.vertices[i];
        if (!v.doubtful())
            continue;
        out << v.surface << '.' << v.vertex << " fmc=" << lipName(v.byFmcRule)
            << " now=" << lipName(restored.assignment[i]) << (v.ambiguous ? " ambiguous" : "") << '\n';
    }

    if (!output.empty()) {
        FdpFile file = *points;
        storeLipAssignment(lips, restored.assignment, model, file);
        std::string error;
        if (!writeFdpFile(file, output, &error)) {
            err << "fdptool lips: " << error << '\n';
            return 2;
        }
        out << "wrote " << output << " (" << file.upperLip.size() << " upper, " << file.lowerLip.size()
            << " lower lip vertices)\n";
    }
    return 0;
}

}  // namespace fdp::cli
