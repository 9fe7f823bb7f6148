#include "commands.h"

#include "arguments.h"
#include "command_inputs.h"
#include "motion_inputs.h"

#include "motion/animated_vrml.h"
#include "motion/export_plan.h"
#include "motion/gltf_export.h"
#include "motion/pose_text.h"

#include <cstdio>
#include <optional>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kCloneUsage =
    R"(usage: fdptool clone MODEL FDP [--guide GUIDE.wrl] -o OUT.wrl|OUT.wrl.gz|OUT.glb|OUT.gltf
                     [--pose "3=600,12=200"] [--faps LIST]

Clones the MPEG-4 motion of a guide face onto MODEL through the feature points of both (docs/motion-cloning.md)
and writes the animated face (atomically):
  .wrl, .wrl.gz   VRML97: one CoordinateInterpolator per FAP and surface it moves (the morph targets, at each
                  FAP's full value), and the test sequence wired with a TimeSensor and ROUTEs so any VRML97
                  browser plays it
  .glb, .gltf     glTF 2.0: one morph target per FAP, named after it (open_jaw), and the test sequence as an
                  animation of the weights, for Blender and web viewers
Prints the clone report (missing points, skipped FAPs, warnings) and what it wrote.

  --guide GUIDE.wrl   a guide face with GUIDE.fdp and GUIDE.morphs.json[.gz] beside it; default: the standard
                      guide face
  --pose VALUES       write one posed still instead: FAP=VALUE items separated by commas, the FAP by number or
                      name (3=600,stretch_l_cornerlip=100), values in FAP units
  --faps LIST         export only these FAPs (numbers, names, ranges 3-18, groups jaw, lips, eyes, brows,
                      cheeks, tongue, head, nose, ears); default: every FAP the guide animates

Exit status: 0 written, 1 an input cannot be read or cloning is impossible (nothing written), 2 wrong arguments.
)";

enum class Format { Vrml, Gltf };

bool endsWith(const std::string& s, std::string_view tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::optional<Format> formatOf(const std::string& path)
{
    if (endsWith(path, ".wrl") || endsWith(path, ".wrl.gz"))
        return Format::Vrml;
    if (endsWith(path, ".glb") || endsWith(path, ".gltf"))
        return Format::Gltf;
    return std::nullopt;
}

struct CloneRequest {
    std::string model, points, guide, output;
    Format format = Format::Vrml;
    std::optional<motion::Pose> pose;
    std::vector<int> faps;
};

std::optional<CloneRequest> readRequest(std::span<const std::string_view> args, std::ostream& out, std::ostream& err,
                                        int& exitCode)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool clone: " << message << "\n" << kCloneUsage;
        exitCode = 2;
        return std::nullopt;
    };
    const ArgumentSpec spec{
        {}, {"-o", "--output", "--guide", "--pose", "--faps"}, 2, "give one model and one .fdp file"};
    const std::optional<Arguments> read = readArguments(args, spec, {"clone", kCloneUsage}, out, err, exitCode);
    if (!read)
        return std::nullopt;
    CloneRequest r;
    r.model = read->input(0);
    r.points = read->input(1);
    r.output = read->valueOr({"-o", "--output"});
    r.guide = read->valueOr({"--guide"});
    if (r.points.empty())
        return wrong("give a model and its .fdp file");
    if (r.output.empty())
        return wrong("no output file given (-o OUT.wrl, OUT.wrl.gz, OUT.glb or OUT.gltf)");
    const std::optional<Format> format = formatOf(r.output);
    if (!format)
        return wrong("'" + r.output + "': the output's name must end in .wrl, .wrl.gz, .glb or .gltf");
    r.format = *format;
    if (const std::string* text = read->value({"--pose"})) {
        const motion::PoseText pose = motion::parsePose(*text);
        if (!pose.ok)
            return wrong("--pose \"" + *text + "\": " + pose.error);
        r.pose = pose.pose;
    }
    if (const std::string* text = read->value({"--faps"})) {
        if (r.pose)
            return wrong("--faps chooses the FAPs of the animation; a --pose still takes the FAPs it names");
        const motion::FapListText list = motion::parseFapList(*text);
        if (!list.ok)
            return wrong("--faps \"" + *text + "\": " + list.error);
        r.faps = list.faps;
    }
    return r;
}

motion::ExportResult writeOutput(const vrml::Scene& scene, const motion::MotionSet& motion, const CloneRequest& r)
{
    if (r.pose)
        return r.format == Format::Vrml ? motion::writePosedVrml(scene, motion, *r.pose, r.output)
                                        : motion::writePosedGltf(scene, motion, *r.pose, r.output);
    if (r.format == Format::Vrml) {
        motion::AnimatedVrmlOptions options;
        options.faps = r.faps;
        options.sequence = motion::standardSequence();
        return motion::writeAnimatedVrml(scene, motion, r.output, options);
    }
    motion::GltfOptions options;
    options.faps = r.faps;
    options.sequence = motion::standardSequence();
    return motion::writeAnimatedGltf(scene, motion, r.output, options);
}

void printWritten(const motion::ExportResult& written, const CloneRequest& r, std::ostream& out)
{
    out << "wrote " << r.output << ": ";
    if (r.pose) {
        out << "a posed still, " << written.movingSurfaces << " surfaces moved\n";
        return;
    }
    char duration[32];
    std::snprintf(duration, sizeof duration, "%.1f", double(motion::standardSequence().duration));
    out << written.morphTargets << " morph targets, " << written.movingSurfaces << " moving surfaces, "
        << (written.keyframes
                ? "the test sequence (" + std::to_string(written.keyframes) + " keyframes, " + duration + " s, looped)"
                : std::string("no animation"))
        << '\n';
}

}  // namespace

int runClone(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    int exitCode = 0;
    const std::optional<CloneRequest> request = readRequest(args, out, err, exitCode);
    if (!request)
        return exitCode;
    const CloneRequest& r = *request;
    const std::optional<vrml::Scene> scene = loadModel(r.model, err);
    if (!scene) {
        err << "fdptool clone: " << r.model << " cannot be read; nothing written\n";
        return 1;
    }
    const std::optional<FdpFile> points = readPoints(r.points, "clone", "nothing written", err);
    if (!points)
        return 1;
    const std::optional<motion::CloneResult> cloned =
        cloneOntoModel(*scene, *points, r.guide, "clone", "nothing written", out, err);
    if (!cloned)
        return 1;
    const motion::ExportResult written = writeOutput(*scene, cloned->motion, r);
    for (const std::string& w : written.warnings)
        err << "fdptool clone: warning: " << w << '\n';
    if (!written.ok) {
        err << "fdptool clone: " << written.error << '\n';
        return 1;
    }
    printWritten(written, r, out);
    return 0;
}

}  // namespace fdp::cli
