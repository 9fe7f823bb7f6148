#include "commands.h"

#include "facegen/face_generator.h"

#include <charconv>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kMakeFaceUsage = R"(usage: fdptool make-face -o OUT.wrl [--vertices N] [--variant K] [--scale S]

Writes a generated VRML97 face (skin with separate upper and lower lips, eyes, teeth, tongue), the kind of
model the tests, the benchmarks and the demo use.

  -o, --output FILE   where to write (required)
  --vertices N        about N vertices over all surfaces (default 12000)
  --variant K         0 is the reference face; other numbers change its proportions (default 0)
  --scale S           head height about 0.25*S model units (default 1)
  --no-normals        leave normals out (the reader computes them)
  --no-texcoords      leave texture coordinates out
)";

template <typename T>
bool parseNumber(std::string_view text, T& out)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

int runMakeFace(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    facegen::FaceOptions options;
    std::string output;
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
            if (!parseNumber(args[++i], options.scale) || !(options.scale > 0.0f)) {
                err << "fdptool make-face: --scale takes a positive number\n";
                return 2;
            }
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
    const facegen::FaceModel model = facegen::generateFace(options);
    std::string error;
    if (!facegen::writeVrmlFile(model, output, &error)) {
        err << "fdptool make-face: cannot write " << output << ": " << error << '\n';
        return 1;
    }
    return 0;
}

}  // namespace fdp::cli
