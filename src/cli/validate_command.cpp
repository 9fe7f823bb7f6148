#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"
#include "json_output.h"

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/profile.h"
#include "fdp/validate.h"
#include "vrml/loader.h"

#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kValidateUsage = R"(usage: fdptool validate MODEL FDP [--profile FILE] [--json]

Checks the feature points of FDP against MODEL: every point the profile requires is defined, each on a vertex
of its own that the model has, on a plausible surface (pupils on the eyeballs, the tongue points on the
tongue, ...), left points on the face's left, upper points above lower ones. Rules: docs/validation.md.

  --profile FILE   the required points (docs/point-profiles.md); default: all 84 standard points
  --json           the report as JSON (docs/validation.md)

Exit status: 0 passed (warnings allowed), 1 failed, 2 wrong arguments or an input that cannot be read (the
messages name file, line and column).
)";

const char* severityName(ValidationIssue::Severity s)
{
    return s == ValidationIssue::Severity::Error ? "error" : "warning";
}

Json issueJson(const ValidationIssue& issue)
{
    Json json = Json::object();
    json["severity"] = severityName(issue.severity);
    json["rule"] = issue.rule;
    json["point"] = issue.point ? Json(formatFeaturePointId(*issue.point)) : Json(nullptr);
    json["message"] = issue.message;
    return json;
}

void writeJson(const std::string& model, const std::string& fdp, const PointProfile& profile,
               const ValidationReport& report, std::ostream& out)
{
    Json json = Json::object();
    json["model"] = model;
    json["fdp"] = fdp;
    json["profile"] = profile.name;
    json["passed"] = report.passed();
    json["errors"] = report.errorCount();
    json["warnings"] = report.warningCount();
    json["issues"] = Json::array();
    for (const ValidationIssue& issue : report.issues)
        json["issues"].push_back(issueJson(issue));
    writeJsonLine(json, out);
}

}  // namespace

int runValidate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool validate: " << message << "\n" << kValidateUsage;
        return 2;
    };
    int exitCode = 0;
    const ArgumentSpec spec{{"--json"}, {"--profile"}, 2, "give one model and one .fdp file"};
    const std::optional<Arguments> read = readArguments(args, spec, {"validate", kValidateUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const bool asJson = read->flag("--json");
    const std::string profilePath = read->valueOr({"--profile"});
    if (inputs.size() < 2)
        return wrong("give a model and a .fdp file");

    PointProfile profile = PointProfile::allStandard();
    if (!profilePath.empty()) {
        const ProfileReadResult profileRead = readProfileFile(profilePath);
        for (const FdpDiagnostic& d : profileRead.diagnostics)
            err << d.format() << '\n';
        if (!profileRead.ok)
            return 2;
        profile = profileRead.profile;
    }
    const std::optional<vrml::Scene> scene = loadModel(inputs[0], err);
    if (!scene)
        return 2;
    const std::optional<FdpFile> points = readPoints(inputs[1], "validate", "not validated", err);
    if (!points)
        return 2;

    const ValidationReport report = validate(*points, geometryOf(*scene), profile);
    if (asJson) {
        writeJson(inputs[0], inputs[1], profile, report, out);
    } else {
        for (const ValidationIssue& issue : report.issues) {
            out << severityName(issue.severity) << " [" << issue.rule << "]";
            if (issue.point)
                out << ' ' << formatFeaturePointId(*issue.point);
            out << ": " << issue.message << '\n';
        }
        out << "validation " << (report.passed() ? "passed" : "failed") << ": " << report.errorCount()
            << (report.errorCount() == 1 ? " error, " : " errors, ") << report.warningCount()
            << (report.warningCount() == 1 ? " warning" : " warnings") << " (profile '" << profile.name << "')\n";
    }
    return report.passed() ? 0 : 1;
}

}  // namespace fdp::cli
