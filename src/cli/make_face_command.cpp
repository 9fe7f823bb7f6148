#include "commands.h"

#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "facegen/face_motion.h"
#include "image/png_io.h"
#include "motion/motion_file.h"

#include <charconv>
#include <cmath>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kMakeFaceUsage =
    R"(usage: fdptool make-face -o OUT.wrl [--vertices N] [--variant K] [--scale S] [--rotate X,Y,Z] [--iris] [--no-fdp] [--no-motion]

Writes a generated VRML97 face (skin with ears and separate upper and lower lips, eyes, teeth, tongue, a
short-hair cap), the kind of model the tests, the benchmarks, the guide face and the demo use, and beside it
OUT.fdp with all 84 MPEG-4 feature points on their vertices (OUT.wrl's name with .fdp for .wrl), and
OUT.morphs.json.gz with its MPEG-4 motion: a morph target for each low-level FAP it can express (all but the
pupils' 29 and 30), at the FAP's full value in the face's own FAP units (docs/motion-cloning.md, "Storage").

  -o, --output FILE   where to write (required)
  --vertices N        about N vertices over all surfaces (default 12000, at least about 600)
  --variant K         0 is the reference face; other numbers change its proportions (default 0)
  --scale S           head height about 0.25*S model units (default 1)
  --rotate X,Y,Z      head pose in degrees about x, then y, then z, around the top of the spine (default 0,0,0)
  --iris              give the eyes an iris texture, written beside the model as NAME-iris.png
  --no-fdp            leave the .fdp out
  --no-motion         leave the .morphs.json.gz out
  --no-normals        leave normals out (the reader computes them)
  --no-texcoords      leave texture coordinates out
)";

template <typename T>
bool parseNumber(std::string_view text, T& out)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

// "X,Y,Z": three finite numbers.
bool parseTriple(std::string_view text, glm::vec3& out)
{
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = i < 2 ? text.find(',') : text.size();
        if (comma == std::string_view::npos || !parseNumber(text.substr(0, comma), out[i]) || !std::isfinite(out[i]))
            return false;
        text.remove_prefix(i < 2 ? comma + 1 : comma);
    }
    return text.empty();
}

std::string fdpPathFor(const std::string& wrl)
{
    constexpr std::string_view kWrl = ".wrl";
    if (wrl.size() > kWrl.size() && wrl.compare(wrl.size() - kWrl.size(), kWrl.size(), kWrl) == 0)
        return wrl.substr(0, wrl.size() - kWrl.size()) + ".fdp";
    return wrl + ".fdp";
}

// face.wrl -> face.morphs.json.gz beside it.
std::string motionPathFor(const std::string& wrl)
{
    const std::string fdp = fdpPathFor(wrl);
    return fdp.substr(0, fdp.size() - 4) + ".morphs.json.gz";
}

// face.wrl -> face-iris.png beside it.
std::string irisPathFor(const std::string& wrl)
{
    const std::string fdp = fdpPathFor(wrl);
    return fdp.substr(0, fdp.size() - 4) + "-iris.png";
}

// The model, then its .fdp and its motion beside it; the exit status.
int writeFace(const facegen::FaceModel& model, const std::string& output, bool withFdp, bool withMotion,
              std::ostream& err)
{
    std::string error;
    if (!facegen::writeFaceFiles(model, output, withFdp ? fdpPathFor(output) : std::string(), &error)) {
        err << "fdptool make-face: cannot write " << output << (withFdp ? " and its .fdp" : "") << ": " << error
            << '\n';
        return 1;
    }
    if (withMotion && !motion::writeMotionFile(facegen::generateMotion(model), motionPathFor(output), &error)) {
        err << "fdptool make-face: cannot write " << motionPathFor(output) << ": " << error << '\n';
        return 1;
    }
    return 0;
}

}  // namespace

int runMakeFace(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    facegen::FaceOptions options;
    std::string output;
    bool withFdp = true;
    bool withMotion = true;
    bool iris = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            out << kMakeFaceUsage;
            return 0;
        }
        if ((a == "-o" || a == "--output") && hasValue) {
            output = std::string(args[++i]);
        } else if (a == "--vertices" && hasValue) {
            if (!parseNumber(args[++i], options.targetVertices) || options.targetVertices < 100) {
                err << "fdptool make-face: --vertices takes a whole number of at least 100\n";
                return 2;
            }
        } else if (a == "--variant" && hasValue) {
            if (!parseNumber(args[++i], options.variant)) {
                err << "fdptool make-face: --variant takes a whole number\n";
                return 2;
            }
        } else if (a == "--scale" && hasValue) {
            if (!parseNumber(args[++i], options.scale) || !(options.scale > 0.0f) || !std::isfinite(options.scale)) {
                err << "fdptool make-face: --scale takes a positive number\n";
                return 2;
            }
        } else if (a == "--rotate" && hasValue) {
            if (!parseTriple(args[++i], options.rotationDegrees)) {
                err << "fdptool make-face: --rotate takes three numbers X,Y,Z (degrees)\n";
                return 2;
            }
        } else if (a == "--iris") {
            iris = true;
        } else if (a == "--no-fdp") {
            withFdp = false;
        } else if (a == "--no-motion") {
            withMotion = false;
        } else if (a == "--no-normals") {
            options.normals = false;
        } else if (a == "--no-texcoords") {
            options.texCoords = false;
        } else {
            err << "fdptool make-face: unexpected argument '" << a << "'\n" << kMakeFaceUsage;
            return 2;
        }
    }
    if (output.empty()) {
        err << "fdptool make-face: -o OUT.wrl is required\n" << kMakeFaceUsage;
        return 2;
    }
    std::string error;
    if (iris) {
        if (!options.texCoords) {
            err << "fdptool make-face: --iris needs texture coordinates (drop --no-texcoords)\n";
            return 2;
        }
        const std::string irisPath = irisPathFor(output);
        options.eyeTextureUrl = irisPath.substr(irisPath.find_last_of('/') + 1);
        const facegen::IrisImage image = facegen::irisImage();
        if (!image::writePngFile(irisPath, {image.width, image.height, image.rgba}, &error)) {
            err << "fdptool make-face: cannot write " << irisPath << ": " << error << '\n';
            return 1;
        }
    }
    return writeFace(facegen::generateFace(options), output, withFdp, withMotion, err);
}

}  // namespace fdp::cli
