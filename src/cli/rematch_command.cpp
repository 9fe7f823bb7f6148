#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/rematch.h"
#include "vrml/loader.h"

#include <charconv>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kRematchUsage = R"(usage: fdptool rematch MODEL FDP -o OUT

Re-matches the feature points and lip vertices of FDP against MODEL after re-modelling (thesis chapter 6.1):
a point whose vertex still sits at the stored position is kept; one whose position is found at another
vertex is re-indexed; one whose vertex moved while the surface's layout held gets the new position; any other
is flagged and written position-only, for the artist to place again (a flagged lip vertex is removed).
Prints every item that is not kept, then a summary, and writes the result to OUT (atomically; OUT may be FDP).

Exit status: 0 nothing flagged, 1 something flagged (OUT is still written), 2 wrong arguments or an input that
cannot be read (the messages name file, line and column).
)";

std::string number(float f)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::string(buf, r.ptr);
}

std::string text(const Position& p) { return "(" + number(p.x) + " " + number(p.y) + " " + number(p.z) + ")"; }

std::string vertexText(int surface, int vertex)
{
    return surface < 0 || vertex < 0 ? std::string("no vertex")
                                     : std::to_string(surface) + "." + std::to_string(vertex);
}

// One line for an item that is not kept; empty for a kept one.
template <typename Match>
std::string describe(const std::string& label, const Match& m, const char* flaggedAction)
{
    const std::string from = vertexText(m.oldSurface, m.oldVertex);
    switch (m.outcome) {
        case MatchOutcome::Kept: return {};
        case MatchOutcome::Reindexed:
            return label + " re-indexed: " + from + " -> " + vertexText(m.newSurface, m.newVertex);
        case MatchOutcome::PositionUpdated:
            return label + " position updated: " + from + " moved from " + text(m.oldPosition) + " to " +
                   text(m.newPosition);
        case MatchOutcome::NeedsRepositioning:
            return label + " flagged: " + from + " at " + text(m.oldPosition) + " is not in the model any more; " +
                   flaggedAction;
    }
    return {};
}

}  // namespace

int runRematch(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool rematch: " << message << "\n" << kRematchUsage;
        return 2;
    };
    int exitCode = 0;
    const ArgumentSpec spec{{}, {"-o", "--output"}, 2, "give one model and one .fdp file"};
    const std::optional<Arguments> read = readArguments(args, spec, {"rematch", kRematchUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const std::string output = read->valueOr({"-o", "--output"});
    if (inputs.size() < 2)
        return wrong("give a model and a .fdp file");
    if (output.empty())
        return wrong("no output file given (-o OUT.fdp)");

    const std::optional<vrml::Scene> scene = loadModel(inputs[0], err);
    if (!scene)
        return 2;
    const std::optional<FdpFile> points = readPoints(inputs[1], "rematch", "nothing written", err);
    if (!points)
        return 2;

    const RematchResult result = rematch(*points, geometryOf(*scene));
    for (const PointMatch& m : result.report.points) {
        const std::string line = describe(formatFeaturePointId(m.id), m, "place it again");
        if (!line.empty())
            out << line << '\n';
    }
    for (const LipMatch& m : result.report.lips) {
        const std::string line =
            describe(std::string(m.upper ? "UL " : "LL ") + std::to_string(m.listIndex), m, "removed from the list");
        if (!line.empty())
            out << line << '\n';
    }
    out << result.report.summary() << '\n';

    std::string error;
    if (!writeFdpFile(result.file, output, &error)) {
        err << "fdptool rematch: " << error << '\n';
        return 2;
    }
    out << "wrote " << output << '\n';
    return result.report.anyFlagged() ? 1 : 0;
}

}  // namespace fdp::cli
