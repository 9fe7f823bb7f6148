#include "motion_inputs.h"

#include "command_inputs.h"

#include "fdp/feature_points.h"
#include "fdp/model_geometry.h"
#include "motion/animated_guide.h"
#include "motion/fap_table.h"

namespace fdp::cli {

void printCloneReport(const motion::CloneResult& result, const std::string& guidePath, std::ostream& out)
{
    const motion::CloneReport& r = result.report;
    out << "cloned " << result.motion.targets.size() << " FAPs from the guide face " << guidePath << " ("
        << r.correspondences << " point pairs)\n";
    if (!r.missingPoints.empty()) {
        out << "missing points (" << r.missingPoints.size() << "):";
        for (const FeaturePointId& id : r.missingPoints)
            out << ' ' << formatFeaturePointId(id);
        out << '\n';
    }
    if (!r.fapsSkipped.empty()) {
        std::string list;
        for (int fap : r.fapsSkipped) {
            const motion::FapInfo* info = motion::findFap(fap);
            list += (list.empty() ? " " : ", ") + std::to_string(fap) + (info ? " " + std::string(info->name) : "");
        }
        out << "skipped FAPs (" << r.fapsSkipped.size() << "):" << list << '\n';
    }
    for (const std::string& w : r.warnings)
        out << "warning: " << w << '\n';
}

std::optional<motion::CloneResult> cloneOntoModel(const vrml::Scene& model, const FdpFile& points,
                                                  std::string guidePath, std::string_view command,
                                                  std::string_view consequence, std::ostream& out, std::ostream& err)
{
    if (guidePath.empty())
        guidePath = standardGuideFace();
    if (points.points.empty()) {
        err << "fdptool " << command << ": the .fdp file has no feature points; cloning needs them; " << consequence
            << '\n';
        return std::nullopt;
    }
    const motion::AnimatedGuideResult guide = motion::loadAnimatedGuide(guidePath);
    if (!guide.guide) {
        err << "fdptool " << command << ": " << guide.error << "; " << consequence << '\n';
        return std::nullopt;
    }
    const ModelGeometry source = geometryOf(guide.guide->scene);
    const ModelGeometry target = geometryOf(model);
    motion::CloneInput input;
    input.sourceModel = &source;
    input.sourcePoints = &guide.guide->points;
    input.sourceMotion = &guide.guide->motion;
    input.targetModel = &target;
    input.targetPoints = &points;
    motion::CloneResult result = motion::cloneMotion(input);
    printCloneReport(result, guidePath, out);
    if (result.motion.empty()) {
        err << "fdptool " << command << ": cloning gave no motion"
            << (result.report.warnings.empty() ? std::string() : " (" + result.report.warnings.front() + ")") << "; "
            << consequence << '\n';
        return std::nullopt;
    }
    return result;
}

}  // namespace fdp::cli
