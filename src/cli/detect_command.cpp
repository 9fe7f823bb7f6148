#include "commands.h"

#include "arguments.h"
#include "command_inputs.h"

#include "assist/suggest.h"
#include "detect/face_search.h"
#include "detect/landmark_model.h"
#include "detect/placement.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "image/png_io.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace fdp::cli {

namespace {

constexpr const char* kDetectUsage =
    R"(usage: fdptool detect MODEL [--guide GUIDE.wrl] [--fdp PARTIAL.fdp] -o OUT.fdp [--image DEBUG.png]
                      [--predictor FILE]

Finds every feature point of MODEL with no clicks (docs/automatic-detection.md): the model is drawn off-screen
from every axis until dlib's face detector finds the face, then closer, straight at the face; its 68 landmarks are
taken back to the mesh through the depth buffer, and the guide face, registered to the model through them, gives
the points no detector sees (ears, skull, teeth, tongue). Prints each point with its confidence (lowest first)
and writes OUT atomically.

  --guide GUIDE.wrl   a guide face with GUIDE.fdp beside it; default: the standard guide face
  --fdp PARTIAL.fdp   points already placed: kept as they are, and they anchor the guide too
  --image DEBUG.png   the close-up the landmarks were found on, with them drawn over it
  --predictor FILE    dlib's 68-landmark shape predictor; default: $FDP_DLIB_PREDICTOR, else Debian's
                      /usr/share/dlib/shape_predictor_68_face_landmarks.dat (package libdlib-data)

Exit status: 0 written, 1 no face was found (nothing written) or the model has no vertices, 2 wrong arguments
or an input that cannot be read.
)";

const char* sourceText(detect::PointSource source)
{
    switch (source) {
        case detect::PointSource::Given: return "given";
        case detect::PointSource::Landmark: return "landmark";
        case detect::PointSource::Guide: return "guide";
        case detect::PointSource::Geometry: return "geometry";
    }
    return "";
}

void printPoints(const detect::Placement& placement, std::ostream& out)
{
    std::vector<const detect::PlacedPoint*> order;
    for (const detect::PlacedPoint& p : placement.points)
        order.push_back(&p);
    std::stable_sort(order.begin(), order.end(), [](const detect::PlacedPoint* a, const detect::PlacedPoint* b) {
        return a->confidence < b->confidence;
    });
    for (const detect::PlacedPoint* p : order) {
        char confidence[16];
        std::snprintf(confidence, sizeof confidence, "%.2f", double(p->confidence));
        const FeaturePointInfo* info = findFeaturePoint(p->point.id());
        out << formatFeaturePointId(p->point.id()) << '\t' << p->point.surface << '.' << p->point.vertex << '\t'
            << confidence << '\t' << sourceText(p->source) << '\t' << p->reason
            << (p->lowConfidence ? " (low: check it)" : "") << '\t' << (info ? info->description : "") << '\n';
    }
    for (const detect::AbsentPoint& a : placement.absent)
        out << formatFeaturePointId(a.id) << "\tundefined\t\t\t" << a.reason << '\n';
}

// dlib's predictor, or null after saying why.
std::unique_ptr<detect::LandmarkModel> loadLandmarks(const std::string& predictorPath, std::ostream& err)
{
    std::string error;
    std::unique_ptr<detect::LandmarkModel> model;
    if (const std::string path = detect::findPredictor(predictorPath, &error); !path.empty())
        model = detect::LandmarkModel::load(path, &error);
    if (!model)
        err << "fdptool detect: " << error << '\n';
    return model;
}

// The placed points with the partial file's lip lists and header, the model's surface records; atomically.
bool writeResult(const detect::Placement& placement, const FdpFile& partial, const std::string& model,
                 const ModelGeometry& geometry, const std::string& output, std::ostream& err)
{
    FdpFile result = placement.toFdpFile();
    result.upperLip = partial.upperLip;
    result.lowerLip = partial.lowerLip;
    result.surfaces = surfaceRecords(geometry);
    result.headerRest = partial.headerRest.empty() ? std::filesystem::path(model).filename().string() + " 0 0 0 0 0 0"
                                                   : partial.headerRest;
    std::string error;
    if (writeFdpFile(result, output, &error))
        return true;
    err << "fdptool detect: " << error << '\n';
    return false;
}

void printSummary(const detect::Placement& placement, const detect::FaceSearch& search, const FdpFile& partial,
                  const std::string& output, std::ostream& out)
{
    std::size_t low = 0, fromLandmarks = 0, fromGeometry = 0;
    for (const detect::PlacedPoint& p : placement.points) {
        low += p.lowConfidence;
        fromLandmarks += p.source == detect::PointSource::Landmark;
        fromGeometry += p.source == detect::PointSource::Geometry;
    }
    char score[16];
    std::snprintf(score, sizeof score, "%.2f", search.face.score);
    out << "face found (detector score " << score << ", " << search.viewsDrawn << " views drawn); "
        << placement.points.size() << " points: " << fromLandmarks << " from landmarks, "
        << placement.points.size() - fromLandmarks - fromGeometry - partial.points.size() << " from the guide face, "
        << fromGeometry << " from the model's geometry, " << partial.points.size() << " given; " << low
        << " of low confidence, " << placement.absent.size() << " undefined\nwrote " << output << '\n';
}

struct DetectArguments {
    std::string model, guidePath, partialPath, output, imagePath, predictorPath;
};

// The command line, the standard guide face when none is given; nullopt after printing what is wrong (or the
// help), with `exitCode` set.
std::optional<DetectArguments> readDetectArguments(std::span<const std::string_view> args, std::ostream& out,
                                                   std::ostream& err, int& exitCode)
{
    const std::optional<Arguments> read =
        readArguments(args, {{}, {"-o", "--output", "--guide", "--fdp", "--image", "--predictor"}, 1, "give one model"},
                      {"detect", kDetectUsage}, out, err, exitCode);
    if (!read)
        return std::nullopt;
    DetectArguments a;
    a.model = read->input(0);
    for (const auto& [option, value] : read->values)
        (option == "--guide"       ? a.guidePath
         : option == "--fdp"       ? a.partialPath
         : option == "--image"     ? a.imagePath
         : option == "--predictor" ? a.predictorPath
                                   : a.output) = value;
    const char* wrong = a.model.empty()    ? "give a model"
                        : a.output.empty() ? "no output file given (-o OUT.fdp)"
                                           : nullptr;
    if (wrong) {
        err << "fdptool detect: " << wrong << "\n" << kDetectUsage;
        exitCode = 2;
        return std::nullopt;
    }
    if (a.guidePath.empty())
        a.guidePath = standardGuideFace();
    return a;
}

// The geometry views of `target` and `guide.scene` are made where they are used, once these no longer move.
struct DetectInputs {
    vrml::Scene target;
    GuideInput guide;
    FdpFile partial;
    std::unique_ptr<detect::LandmarkModel> landmarks;
};

// The model, the guide face, the partial file and dlib's predictor; nullopt after saying why, with `exitCode`
// set (1 for a model without vertices, else 2).
std::optional<DetectInputs> loadDetectInputs(const DetectArguments& a, std::ostream& err, int& exitCode)
{
    exitCode = 2;
    std::string error;
    if (detect::findPredictor(a.predictorPath, &error).empty()) {
        err << "fdptool detect: " << error << '\n';
        return std::nullopt;
    }
    std::optional<vrml::Scene> target = loadModel(a.model, err);
    if (!target)
        return std::nullopt;
    if (target->bounds(false).empty) {
        err << "fdptool detect: " << a.model << " has no vertices; nothing written\n";
        exitCode = 1;
        return std::nullopt;
    }
    std::optional<GuideInput> guide = loadGuide(a.guidePath, "detect", err);
    if (!guide)
        return std::nullopt;
    FdpFile partial;
    if (!a.partialPath.empty()) {
        std::optional<FdpFile> points = readPoints(a.partialPath, "detect", "nothing written", err);
        if (!points)
            return std::nullopt;
        partial = std::move(*points);
    }
    std::unique_ptr<detect::LandmarkModel> landmarks = loadLandmarks(a.predictorPath, err);
    if (!landmarks)
        return std::nullopt;
    return DetectInputs{std::move(*target), std::move(*guide), std::move(partial), std::move(landmarks)};
}

// The face search on the model; when it finds none, says so (and what to do instead). Writes the debug image
// when one is asked for (a failure to write it is only a warning).
detect::FaceSearch findFace(const DetectInputs& in, const DetectArguments& a, std::ostream& err)
{
    const std::vector<image::TextureImage> textures = loadTextures(in.target, "detect", err);
    detect::SearchOptions options;
    options.tilt = detect::frameTilt(in.guide.points);
    std::string error;
    detect::FaceSearch search = detect::searchFace(in.target, textures, *in.landmarks, options, &error);
    if (!search.found) {
        err << "fdptool detect: no face found in " << a.model << " (tried " << search.tried << ")"
            << (error.empty() ? "" : ": " + error)
            << ". Place three points (3.5, 3.6 and 2.1, say) in the editor or a .fdp file and use 'fdptool "
               "suggest --fdp PARTIAL.fdp'; nothing written\n";
        return search;
    }
    if (!a.imagePath.empty()) {
        image::TextureImage picture{search.imageSize, search.imageSize, detect::drawLandmarks(search)};
        if (!image::writePngFile(a.imagePath, picture, &error))
            err << "fdptool detect: warning: " << error << '\n';
    }
    return search;
}

}  // namespace

int runDetect(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    int exitCode = 0;
    const std::optional<DetectArguments> a = readDetectArguments(args, out, err, exitCode);
    if (!a)
        return exitCode;
    const std::optional<DetectInputs> in = loadDetectInputs(*a, err, exitCode);
    if (!in)
        return exitCode;
    const detect::FaceSearch search = findFace(*in, *a, err);
    if (!search.found)
        return 1;

    const ModelGeometry geometry = geometryOf(in->target);
    const assist::GuideFace guide{geometryOf(in->guide.scene), in->guide.points};
    const assist::SuggestionEngine engine(guide, geometry);
    const detect::Placement placement = detect::placePoints(engine, search, in->partial);
    printPoints(placement, out);

    if (!writeResult(placement, in->partial, a->model, geometry, a->output, err))
        return 2;
    printSummary(placement, search, in->partial, a->output, out);
    return 0;
}

}  // namespace fdp::cli
