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
    result.headerRest = partial.headerRest.empty()
                            ? std::filesystem::path(model).filename().string() + " 0 0 0 0 0 0"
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
    std::size_t low = 0, fromLandmarks = 0;
    for (const detect::PlacedPoint& p : placement.points) {
        low += p.lowConfidence;
        fromLandmarks += p.source == detect::PointSource::Landmark;
    }
    char score[16];
    std::snprintf(score, sizeof score, "%.2f", search.face.score);
    out << "face found (detector score " << score << ", " << search.viewsDrawn << " views drawn); "
        << placement.points.size() << " points: " << fromLandmarks << " from landmarks, "
        << placement.points.size() - fromLandmarks - partial.points.size() << " from the guide face, "
        << partial.points.size() << " given; " << low << " of low confidence, " << placement.absent.size()
        << " undefined\nwrote " << output << '\n';
}

}  // namespace

int runDetect(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    std::string guidePath, partialPath, output, imagePath, predictorPath;
    const auto wrong = [&](const std::string& message) {
        err << "fdptool detect: " << message << "\n" << kDetectUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read =
        readArguments(args, {{}, {"-o", "--output", "--guide", "--fdp", "--image", "--predictor"}, 1, "give one model"},
                      {"detect", kDetectUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::string model = read->input(0);
    for (const auto& [option, value] : read->values)
        (option == "--guide"       ? guidePath
         : option == "--fdp"       ? partialPath
         : option == "--image"     ? imagePath
         : option == "--predictor" ? predictorPath
                                   : output) = value;
    if (model.empty())
        return wrong("give a model");
    if (output.empty())
        return wrong("no output file given (-o OUT.fdp)");
    if (guidePath.empty())
        guidePath = standardGuideFace();

    std::string error;
    if (detect::findPredictor(predictorPath, &error).empty()) {
        err << "fdptool detect: " << error << '\n';
        return 2;
    }
    const std::optional<vrml::Scene> target = loadModel(model, err);
    if (!target)
        return 2;
    const ModelGeometry geometry = geometryOf(*target);
    if (target->bounds(false).empty) {
        err << "fdptool detect: " << model << " has no vertices; nothing written\n";
        return 1;
    }
    const std::optional<GuideInput> guideInput = loadGuide(guidePath, "detect", err);
    if (!guideInput)
        return 2;
    FdpFile partial;
    if (!partialPath.empty()) {
        std::optional<FdpFile> points = readPoints(partialPath, "detect", "nothing written", err);
        if (!points)
            return 2;
        partial = std::move(*points);
    }
    const std::unique_ptr<detect::LandmarkModel> landmarks = loadLandmarks(predictorPath, err);
    if (!landmarks)
        return 2;

    const std::vector<image::TextureImage> textures = loadTextures(*target, "detect", err);
    detect::SearchOptions options;
    options.tilt = detect::frameTilt(guideInput->points);
    const detect::FaceSearch search = detect::searchFace(*target, textures, *landmarks, options, &error);
    if (!search.found) {
        err << "fdptool detect: no face found in " << model << " (tried " << search.tried << ")"
            << (error.empty() ? "" : ": " + error)
            << ". Place three points (3.5, 3.6 and 2.1, say) in the editor or a .fdp file and use 'fdptool "
               "suggest --fdp PARTIAL.fdp'; nothing written\n";
        return 1;
    }
    if (!imagePath.empty()) {
        image::TextureImage image{search.imageSize, search.imageSize, detect::drawLandmarks(search)};
        if (!image::writePngFile(imagePath, image, &error))
            err << "fdptool detect: warning: " << error << '\n';
    }

    const assist::GuideFace guide{geometryOf(guideInput->scene), guideInput->points};
    const assist::SuggestionEngine engine(guide, geometry);
    const detect::Placement placement = detect::placePoints(engine, search, partial);
    printPoints(placement, out);

    if (!writeResult(placement, partial, model, geometry, output, err))
        return 2;
    printSummary(placement, search, partial, output, out);
    return 0;
}

}  // namespace fdp::cli
