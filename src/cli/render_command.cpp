#include "commands.h"

#include "arguments.h"
#include "command_inputs.h"

#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"

#include "render/osmesa_context.h"
#include "image/png_io.h"
#include "render/renderer.h"
#include "import/model_import.h"
#include "vrml/loader.h"

#include <charconv>
#include <string>
#include <vector>

namespace fdp::cli {

namespace {

constexpr const char* kRenderUsage =
    R"(usage: fdptool render MODEL -o OUT.png [--size WxH] [--mode MODE] [--view VIEW] [--ortho]
                      [--surface N] [--fdp FILE [--labels]]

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

}  // namespace

int runRender(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    std::string output;
    int width = 800, height = 600, surface = -1;
    render::RenderSettings settings;
    render::ViewPreset view = render::ViewPreset::Front;
    std::string fdpPath;
    const auto wrong = [&](const std::string& message) {
        err << "fdptool render: " << message << "\n" << kRenderUsage;
        return 2;
    };
    int exitCode = 0;
    const std::optional<Arguments> read =
        readArguments(args,
                      {{"--ortho", "--labels"},
                       {"-o", "--output", "--size", "--mode", "--view", "--surface", "--fdp"},
                       1,
                       "give one model",
                       false},
                      {"render", kRenderUsage}, out, err, exitCode);
    if (!read)
        return exitCode;
    const std::string model = read->input(0);
    const bool ortho = read->flag("--ortho");
    settings.markers.labels = read->flag("--labels");
    for (const auto& [a, v] : read->values) {
        if (a == "--fdp")
            fdpPath = v;
        else if (a == "-o" || a == "--output")
            output = v;
        else if (a == "--size" && !parseSize(v, width, height))
            return wrong("bad size '" + v + "' (WxH, 1..8192 each)");
        else if (a == "--mode" && !parseMode(v, settings.mode))
            return wrong("unknown mode '" + v + "'");
        else if (a == "--view" && !parseView(v, view))
            return wrong("unknown view '" + v + "'");
        else if (a == "--surface" && (!parseInt(v, surface) || surface < 0))
            return wrong("bad surface number '" + v + "'");
    }
    if (model.empty())
        return wrong("no model given");
    if (output.empty())
        return wrong("no output file given (-o OUT.png)");

    const vrml::LoadResult result = import::loadModel(model);
    if (!result.ok()) {
        for (const vrml::Diagnostic& d : result.diagnostics)
            err << d.format() << '\n';
        return 1;
    }
    const vrml::Scene& scene = *result.scene;
    if (surface >= 0 && std::size_t(surface) >= scene.surfaces.size()) {
        err << "fdptool render: " << model << " has " << scene.surfaces.size() << " surfaces; there is no surface "
            << surface << "\n";
        return 2;
    }
    const std::vector<image::TextureImage> textures = loadTextures(scene, "render", err);
    std::vector<render::Marker> markers;
    if (!fdpPath.empty()) {
        if (!readMarkers(fdpPath, scene, markers, err))
            return 1;
        settings.xray = true;  // a still image: every point should show
    }

    std::string error;
    auto context = render::OsMesaContext::create(width, height, &error);
    if (!context) {
        err << "fdptool render: " << error << '\n';
        return 1;
    }
    auto renderer = render::Renderer::create(render::OsMesaContext::procAddress(), &error);
    if (!renderer) {
        err << "fdptool render: " << error << '\n';
        return 1;
    }
    renderer->setScene(&scene, textures);

    vrml::Bounds bounds;
    if (surface >= 0) {
        settings.isolatedSurface = surface;
        for (const glm::vec3& p : scene.surfaces[std::size_t(surface)].positions)
            bounds.extend(p);
    } else {
        bounds = scene.bounds(true);
    }
    if (bounds.empty) {
        bounds.extend(glm::vec3(-1.0f));
        bounds.extend(glm::vec3(1.0f));
    }
    render::Camera camera;
    camera.setProjection(ortho ? render::Projection::Orthographic : render::Projection::Perspective);
    camera.setPreset(view);
    camera.frame(bounds.min, bounds.max);

    const render::Viewport viewport{width, height, 1.0f};
    renderer->render(camera, viewport, settings, markers);
    image::TextureImage image;
    image.width = width;
    image.height = height;
    image.rgba = renderer->readPixels(viewport);
    renderer->releaseGL();
    if (image.rgba.empty()) {
        err << "fdptool render: the image could not be rendered\n";
        return 1;
    }
    if (!image::writePngFile(output, image, &error)) {
        err << "fdptool render: " << error << '\n';
        return 1;
    }
    for (const vrml::Diagnostic& d : result.diagnostics)
        err << d.format() << '\n';
    return 0;
}

}  // namespace fdp::cli
