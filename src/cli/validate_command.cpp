#include "commands.h"

#include "arguments.h"

#include "command_inputs.h"
#include "json_output.h"
#include "motion_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/profile.h"
#include "fdp/validate.h"
#include "motion/motion_check.h"
#include "vrml/loader.h"

#include <sstream>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kValidateUsage =
    R"(usage: fdptool validate MODEL FDP [--profile FILE] [--motion [--guide G.wrl]] [--json]

Checks the feature points of FDP against MODEL: every point the profile requires is defined, each on a vertex
of its own that the model has, on a plausible surface (pupils on the eyeballs, the tongue points on the
tongue, ...), left points on the face's left, upper points above lower ones. Rules: docs/validation.md.

  --profile FILE   the required points (docs/point-profiles.md); default: all 84 standard points
  --motion         also the motion check: the guide's MPEG-4 motion cloned onto MODEL, every FAP at its full
                   value; a skin triangle stretched more than 3x outside the mouth and eye openings is an error
                   (rule "motion"), naming the FAP and the vertex (docs/motion-cloning.md)
  --guide G.wrl    the animated guide for --motion (default: the standard guide face)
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

// The motion check's findings as validation issues: one error per FAP that tears, or one warning when the motion
// could not be cloned (too few points, no guide motion). The clone's own report goes to `log`.
void addMotionIssues(const vrml::Scene& scene, const FdpFile& points, const std::string& guide,
                     ValidationReport& report, std::ostream& log)
{
    std::ostringstream why;
    const auto cloned = cloneOntoModel(scene, points, guide, "validate", "motion not checked", log, why);
    if (!cloned) {
        std::string text = why.str();
        while (!text.empty() && text.back() == '\n')
            text.pop_back();
        report.issues.push_back({ValidationIssue::Severity::Warning, std::nullopt, "motion", text});
        return;
    }
    const motion::MotionCheckResult check = motion::checkMotion(geometryOf(scene), points, cloned->motion);
    std::vector<ValidationIssue> tears;
    for (const std::string& message : check.messages)
        tears.push_back({ValidationIssue::Severity::Error, std::nullopt, "motion", message});
    // Errors first, as validate() orders them.
    report.issues.insert(report.issues.begin(), tears.begin(), tears.end());
}

}  // namespace

int runValidate(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool validate: " << message << "\n" << kValidateUsage;
        return 2;
    };
    int exitCode = 0;
    const ArgumentSpec spec{{"--json", "--motion"}, {"--profile", "--guide"}, 2, "give one model and one .fdp file"};
    const std::optional<Arguments> read = readArguments(args, spec, {"validate", kValidateUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::vector<std::string>& inputs = read->inputs;
    const bool asJson = read->flag("--json");
    const std::string profilePath = read->valueOr({"--profile"});
    const bool withMotion = read->flag("--motion");
    const std::string guide = read->valueOr({"--guide"});
    if (inputs.size() < 2)
        return wrong("give a model and a .fdp file");
    if (!guide.empty() && !withMotion)
        return wrong("--guide is for --motion");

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

    ValidationReport report = validate(*points, geometryOf(*scene), profile);
    std::ostringstream cloneLog;
    if (withMotion)
        addMotionIssues(*scene, *points, guide, report, cloneLog);
    if (!asJson)
        out << cloneLog.str();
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
