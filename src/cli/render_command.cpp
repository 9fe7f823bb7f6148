#include "commands.h"

#include "arguments.h"
#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"

#include "render/osmesa_context.h"
#include "image/png_io.h"
#include "render/renderer.h"
#include "import/model_import.h"
#include "motion/export_plan.h"
#include "motion/pose_text.h"
#include "motion_inputs.h"
#include "vrml/loader.h"

#include <charconv>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fdp::cli {

namespace {

constexpr const char* kRenderUsage =
    R"(usage: fdptool render MODEL -o OUT.png [--size WxH] [--mode MODE] [--view VIEW] [--ortho]
                      [--surface N] [--fdp FILE [--labels]] [--fdp FILE --pose VALUES [--guide GUIDE.wrl]]

Draws a model (any format fdptool reads) off-screen (OSMesa) with the editor's renderer and writes a PNG. Exit status 0 when the
image was written, 1 when the model could not be read or the image not rendered or written, 2 for wrong
arguments.

  -o, --output FILE   the PNG to write
  --size WxH          image size in pixels (default 800x600, at most 8192 each)
  --mode MODE         textured (default), solid, wireframe, solid-wireframe, points
  --view VIEW         front (default), back, left, right, top, bottom
  --ortho             orthographic projection instead of perspective
  --surface N         draw surface N only (numbered as 'fdptool info' lists them), framed
  --fdp FILE          draw the feature points of a .fdp file as markers, over the mesh (x-ray)
  --labels            write each point's id (8.3) next to its marker
  --pose VALUES       draw the face posed: the guide face's motion is cloned onto it through the points of
                      --fdp (then not drawn as markers), as fdptool clone does; FAP=VALUE items separated by
                      commas, the FAP by number or name (3=600,open_jaw=600), values in FAP units
  --guide GUIDE.wrl   the guide face to clone from, with GUIDE.fdp and GUIDE.morphs.json[.gz] beside it;
                      default: the standard guide face

Textures: SGI (.rgb, .rgba, .bw, .sgi) and PNG files are decoded; other formats (JPEG, BMP) are drawn
without their texture, with a warning.
)";

// The points of a .fdp file as markers: at their surface.vertex when the model has it, else at the position the
// file stores (and drawn as needing attention, since the file and the model disagree).
bool readMarkers(const std::string& path, const vrml::Scene& scene, std::vector<render::Marker>& markers,
                 std::ostream& err)
{
    const ReadResult read = readFdpFile(path);
    for (const FdpDiagnostic& d : read.diagnostics)
        err << d.format() << '\n';
    if (!read.loaded)
        return false;
    for (const FeaturePoint& p : read.file.points) {
        render::Marker m;
        m.label = formatFeaturePointId(p.id());
        m.position = {p.position.x, p.position.y, p.position.z};
        const bool onModel = p.surface >= 0 && std::size_t(p.surface) < scene.surfaces.size() && p.vertex >= 0 &&
                             std::size_t(p.vertex) < scene.surfaces[std::size_t(p.surface)].positions.size();
        if (onModel) {
            m.position = scene.surfaces[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        } else {
            m.kind = render::MarkerKind::Attention;
            err << "fdptool render: warning: point " << m.label << " names " << p.surface << "." << p.vertex
                << ", which the model does not have; drawn at its stored position\n";
        }
        markers.push_back(std::move(m));
    }
    return true;
}

bool parseInt(std::string_view text, int& value)
{
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool parseSize(std::string_view text, int& width, int& height)
{
    const std::size_t x = text.find('x');
    return x != std::string_view::npos && parseInt(text.substr(0, x), width) && parseInt(text.substr(x + 1), height) &&
           width >= 1 && height >= 1 && width <= 8192 && height <= 8192;
}

bool parseMode(std::string_view text, render::RenderMode& mode)
{
    using render::RenderMode;
    if (text == "textured")
        mode = RenderMode::Textured;
    else if (text == "solid")
        mode = RenderMode::Solid;
    else if (text == "wireframe")
        mode = RenderMode::Wireframe;
    else if (text == "solid-wireframe")
        mode = RenderMode::SolidWireframe;
    else if (text == "points")
        mode = RenderMode::Points;
    else
        return false;
    return true;
}

bool parseView(std::string_view text, render::ViewPreset& view)
{
    using render::ViewPreset;
    const std::pair<std::string_view, ViewPreset> names[] = {
        {"front", ViewPreset::Front}, {"back", ViewPreset::Back}, {"left", ViewPreset::Left},
        {"right", ViewPreset::Right}, {"top", ViewPreset::Top},   {"bottom", ViewPreset::Bottom}};
    for (const auto& [name, preset] : names)
        if (text == name) {
            view = preset;
            return true;
        }
    return false;
}

// What the command line asks for.
struct RenderRequest {
    std::string model;
    std::string output;
    int width = 800, height = 600, surface = -1;
    render::RenderSettings settings;
    render::ViewPreset view = render::ViewPreset::Front;
    bool ortho = false;
    std::string fdpPath;
    std::optional<motion::Pose> pose;
    std::string guide;
};

// The request, or none with the exit status in `exitCode` (0 after --help, 2 for wrong arguments, with the usage).
std::optional<RenderRequest> readRequest(std::span<const std::string_view> args, std::ostream& out, std::ostream& err,
                                         int& exitCode)
{
    const auto wrong = [&](const std::string& message) {
        err << "fdptool render: " << message << "\n" << kRenderUsage;
        exitCode = 2;
        return std::nullopt;
    };
    const std::optional<Arguments> read =
        readArguments(args,
                      {{"--ortho", "--labels"},
                       {"-o", "--output", "--size", "--mode", "--view", "--surface", "--fdp", "--pose", "--guide"},
                       1,
                       "give one model",
                       false},
                      {"render", kRenderUsage}, out, err, exitCode);
    if (!read)
        return std::nullopt;
    RenderRequest r;
    r.model = read->input(0);
    r.ortho = read->flag("--ortho");
    r.settings.markers.labels = read->flag("--labels");
    for (const auto& [a, v] : read->values) {
        if (a == "--fdp")
            r.fdpPath = v;
        else if (a == "-o" || a == "--output")
            r.output = v;
        else if (a == "--size" && !parseSize(v, r.width, r.height))
            return wrong("bad size '" + v + "' (WxH, 1..8192 each)");
        else if (a == "--mode" && !parseMode(v, r.settings.mode))
            return wrong("unknown mode '" + v + "'");
        else if (a == "--view" && !parseView(v, r.view))
            return wrong("unknown view '" + v + "'");
        else if (a == "--surface" && (!parseInt(v, r.surface) || r.surface < 0))
            return wrong("bad surface number '" + v + "'");
        else if (a == "--guide")
            r.guide = v;
        else if (a == "--pose") {
            const motion::PoseText pose = motion::parsePose(v);
            if (!pose.ok)
                return wrong("--pose \"" + v + "\": " + pose.error);
            r.pose = pose.pose;
        }
    }
    if (r.pose && r.fdpPath.empty())
        return wrong("--pose needs --fdp: the points the guide's motion is cloned through");
    if (!r.guide.empty() && !r.pose)
        return wrong("--guide is the guide face of --pose; give --pose too");
    if (r.model.empty())
        return wrong("no model given");
    if (r.output.empty())
        return wrong("no output file given (-o OUT.png)");
    return r;
}

// The camera framing the whole scene, or the requested surface alone; a unit cube when there is nothing to frame.
render::Camera framingCamera(const vrml::Scene& scene, const RenderRequest& r)
{
    vrml::Bounds bounds;
    if (r.surface >= 0) {
        for (const glm::vec3& p : scene.surfaces[std::size_t(r.surface)].positions)
            bounds.extend(p);
    } else {
        bounds = scene.bounds(true);
    }
    if (bounds.empty) {
        bounds.extend(glm::vec3(-1.0f));
        bounds.extend(glm::vec3(1.0f));
    }
    render::Camera camera;
    camera.setProjection(r.ortho ? render::Projection::Orthographic : render::Projection::Perspective);
    camera.setPreset(r.view);
    camera.frame(bounds.min, bounds.max);
    return camera;
}

// Draws one whole frame off-screen. Returns an empty image (with `error` set when a context or renderer could not
// be made) when it was not rendered.
image::TextureImage renderOffscreen(const vrml::Scene& scene, std::span<const image::TextureImage> textures,
                                    const RenderRequest& r, std::span<const render::Marker> markers, std::string& error)
{
    image::TextureImage frame;
    auto context = render::OsMesaContext::create(r.width, r.height, &error);
    if (!context)
        return frame;
    auto renderer = render::Renderer::create(render::OsMesaContext::procAddress(), &error);
    if (!renderer)
        return frame;
    renderer->setScene(&scene, textures);
    const render::Viewport viewport{r.width, r.height, 1.0f};
    renderer->render(framingCamera(scene, r), viewport, r.settings, markers);
    frame.width = r.width;
    frame.height = r.height;
    frame.rgba = renderer->readPixels(viewport);
    renderer->releaseGL();
    return frame;
}

// The model at the request's pose, through the guide's motion cloned onto it; nullopt after printing why.
std::optional<vrml::Scene> posedModel(const vrml::Scene& model, const RenderRequest& r, std::ostream& out,
                                      std::ostream& err)
{
    const std::optional<FdpFile> points = readPoints(r.fdpPath, "render", "not rendered", err);
    if (!points)
        return std::nullopt;
    const std::optional<motion::CloneResult> cloned =
        cloneOntoModel(model, *points, r.guide, "render", "not rendered", out, err);
    if (!cloned)
        return std::nullopt;
    return motion::posedScene(model, cloned->motion, *r.pose);
}

}  // namespace

int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    int exitCode = 0;
    std::optional<RenderRequest> request = readRequest(args, out, err, exitCode);
    if (!request)
        return exitCode;
    RenderRequest& r = *request;

    const vrml::LoadResult result = import::loadModel(r.model);
    if (!result.ok()) {
        for (const vrml::Diagnostic& d : result.diagnostics)
            err << d.format() << '\n';
        return 1;
    }
    std::optional<vrml::Scene> posed;
    if (r.pose) {
        posed = posedModel(*result.scene, r, out, err);
        if (!posed)
            return 1;
    }
    const vrml::Scene& scene = posed ? *posed : *result.scene;
    if (r.surface >= 0 && std::size_t(r.surface) >= scene.surfaces.size()) {
        err << "fdptool render: " << r.model << " has " << scene.surfaces.size() << " surfaces; there is no surface "
            << r.surface << "\n";
        return 2;
    }
    const std::vector<image::TextureImage> textures = loadTextures(scene, "render", err);
    std::vector<render::Marker> markers;
    if (!r.fdpPath.empty() && !r.pose) {
        if (!readMarkers(r.fdpPath, scene, markers, err))
            return 1;
        r.settings.xray = true;  // a still image: every point should show
    }
    if (r.surface >= 0)
        r.settings.isolatedSurface = r.surface;

    std::string error;
    const image::TextureImage frame = renderOffscreen(scene, textures, r, markers, error);
    if (!error.empty()) {
        err << "fdptool render: " << error << '\n';
        return 1;
    }
    if (frame.rgba.empty()) {
        err << "fdptool render: the image could not be rendered\n";
        return 1;
    }
    if (!image::writePngFile(r.output, frame, &error)) {
        err << "fdptool render: " << error << '\n';
        return 1;
    }
    for (const vrml::Diagnostic& d : result.diagnostics)
        err << d.format() << '\n';
    return 0;
}

}  // namespace fdp::cli
