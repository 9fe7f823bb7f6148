#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"

#include "assist/suggest.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "vrml/loader.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kSuggestUsage = R"(usage: fdptool suggest MODEL [--guide GUIDE.wrl] [--fdp PARTIAL.fdp] -o OUT.fdp

Suggests every feature point of MODEL that PARTIAL does not define, from a guide face whose points are known
(docs/assisted-placement.md): the guide is aligned to the accepted points (3 or more; else to the model's
shape), bent through them, and each point snapped to the nearest free vertex of the matching surface. Writes
the accepted points and the suggestions to OUT (atomically; OUT may be PARTIAL) and lists the suggestions of
low confidence, which want a look.

  --guide GUIDE.wrl   a guide face with GUIDE.fdp beside it; default: the standard guide face
  --fdp PARTIAL.fdp   points already placed (kept as they are); default: none

Exit status: 0 written, 1 nothing could be suggested, 2 wrong arguments or an input that cannot be read (the
messages name file, line and column).
)";

std::string percent(float fraction)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", double(fraction) * 100.0);
    return buf;
}

std::string fixed(float value)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", double(value));
    return buf;
}

const char* alignmentText(assist::AlignmentSource source)
{
    switch (source) {
        case assist::AlignmentSource::AcceptedPoints: return "aligned to the accepted points";
        case assist::AlignmentSource::Shapes: return "aligned by shape (fewer than 3 accepted points fit)";
        case assist::AlignmentSource::Failed: return "not aligned";
    }
    return "";
}

}  // namespace

int runSuggest(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    std::string guidePath, partialPath, output;
    const auto wrong = [&](const std::string& message) {
        err << "fdptool suggest: " << message << "\n" << kSuggestUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read =
        readArguments(args, {{}, {"-o", "--output", "--guide", "--fdp"}, 1, "give one model"},
                      {"suggest", kSuggestUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::string model = read->input(0);
    for (const auto& [option, value] : read->values)
        (option == "--guide" ? guidePath : option == "--fdp" ? partialPath : output) = value;
    if (model.empty())
        return wrong("give a model");
    if (output.empty())
        return wrong("no output file given (-o OUT.fdp)");
    if (guidePath.empty())
        guidePath = standardGuideFace();

    const std::optional<vrml::Scene> target = loadModel(model, err);
    if (!target)
        return 2;
    const std::optional<GuideInput> guideInput = loadGuide(guidePath, "suggest", err);
    if (!guideInput)
        return 2;
    const assist::GuideFace guide{geometryOf(guideInput->scene), guideInput->points};
    FdpFile partial;
    if (!partialPath.empty()) {
        std::optional<FdpFile> read = readPoints(partialPath, "suggest", "nothing written", err);
        if (!read)
            return 2;
        partial = std::move(*read);
    }

    const ModelGeometry geometry = geometryOf(*target);
    const assist::Suggestions suggestions = assist::suggest(guide, geometry, partial);
    if (suggestions.points.empty()) {
        err << "fdptool suggest: nothing could be suggested (" << alignmentText(suggestions.alignedFrom)
            << "; the guide has " << guide.points.points.size() << " points, " << partial.points.size()
            << " are accepted)\n";
        return 1;
    }
    for (const assist::Suggestion& s : suggestions.points) {
        if (!s.lowConfidence)
            continue;
        const FeaturePointInfo* info = findFeaturePoint(s.id);
        out << "low confidence " << formatFeaturePointId(s.id) << " (" << (info ? info->description : "") << ") at "
            << s.vertex.surface << '.' << s.vertex.vertex << ": " << fixed(s.confidence) << " (snap "
            << percent(s.snapDistance) << ", warp " << percent(s.warpShift) << ", surface match "
            << percent(s.surfaceMatch) << (s.vertexShared ? ", vertex shared" : "") << ")\n";
    }

    FdpFile result = partial;
    for (const assist::Suggestion& s : suggestions.points)
        result.points.push_back(s.toFeaturePoint());
    result.surfaces = surfaceRecords(geometry);
    if (result.headerRest.empty())
        result.headerRest = std::filesystem::path(model).filename().string() + " 0 0 0 0 0 0";
    std::string error;
    if (!writeFdpFile(result, output, &error)) {
        err << "fdptool suggest: " << error << '\n';
        return 2;
    }
    out << "suggested " << suggestions.points.size() << " points (" << suggestions.lowConfidenceCount()
        << " of low confidence) from " << partial.points.size() << " accepted, "
        << alignmentText(suggestions.alignedFrom) << "\nguide face " << guidePath << "\nwrote " << output << '\n';
    return 0;
}

}  // namespace fdp::cli
