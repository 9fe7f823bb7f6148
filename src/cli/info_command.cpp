#include "commands.h"
#include "json_output.h"

#include "import/model_import.h"
#include "vrml/loader.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fdp::cli {

namespace {

constexpr const char* kInfoUsage = R"(usage: fdptool info MODEL [--json] [--vertices]

Reads a model (VRML97 .wrl or .wrl.gz, or OBJ, PLY, STL, glTF, FBX, COLLADA) and prints its surfaces (index, name, vertex and triangle counts,
material, texture), its bounding box and every warning. Exit status 0 when the model was read, 1 when it
could not be (the error goes to standard error), 2 for wrong arguments.

  --json       the same as JSON (schema in docs/fdptool-info-json.md)
  --vertices   one line per vertex, "s.v x y z" in world space, every surface in order
)";

// Shortest text that reads back to the same float.
std::string number(float f)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::string(buf, r.ptr);
}

std::string vec(const glm::vec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

std::string describeMaterial(const vrml::Surface& s)
{
    if (!s.hasMaterial)
        return "none (unlit)";
    std::string out = "diffuse " + vec(s.material.diffuseColor);
    if (s.material.transparency > 0.0f)
        out += ", transparency " + number(s.material.transparency);
    return out;
}

std::string describeTexture(const vrml::Texture& t, bool has)
{
    if (!has)
        return "-";
    if (t.isPixelTexture())
        return "PixelTexture " + std::to_string(t.width) + "x" + std::to_string(t.height);
    if (!t.path.empty())
        return t.path;
    return (t.urls.empty() ? std::string("(no url)") : t.urls.front()) + " (not found)";
}

Json vecJson(const glm::vec3& v) { return Json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)}); }

Json materialJson(const vrml::Material& m)
{
    Json material = Json::object();
    material["diffuseColor"] = vecJson(m.diffuseColor);
    material["ambientIntensity"] = jsonNumber(m.ambientIntensity);
    material["emissiveColor"] = vecJson(m.emissiveColor);
    material["specularColor"] = vecJson(m.specularColor);
    material["shininess"] = jsonNumber(m.shininess);
    material["transparency"] = jsonNumber(m.transparency);
    return material;
}

Json textureJson(const vrml::Texture& t)
{
    Json texture = Json::object();
    texture["urls"] = t.urls;
    texture["path"] = t.path.empty() ? Json(nullptr) : Json(t.path);
    texture["pixelTexture"] = t.isPixelTexture();
    return texture;
}

Json surfaceJson(std::size_t index, const vrml::Surface& s)
{
    Json surface = Json::object();
    surface["index"] = index;
    surface["name"] = s.name;
    surface["vertices"] = s.positions.size();
    surface["triangles"] = s.triangles.size();
    surface["material"] = s.hasMaterial ? materialJson(s.material) : Json(nullptr);
    surface["texture"] = s.hasTexture ? textureJson(s.texture) : Json(nullptr);
    return surface;
}

Json decorationJson(const vrml::Decoration& d)
{
    Json decoration = Json::object();
    decoration["name"] = d.name;
    decoration["type"] = d.nodeType;
    decoration["vertices"] = d.positions.size();
    return decoration;
}

Json boundsJson(const vrml::Bounds& b)
{
    if (b.empty)
        return nullptr;
    Json bounds = Json::object();
    bounds["min"] = vecJson(b.min);
    bounds["max"] = vecJson(b.max);
    return bounds;
}

Json warningJson(const vrml::Diagnostic& d)
{
    Json warning = Json::object();
    warning["file"] = d.file;
    warning["line"] = d.pos.line;
    warning["column"] = d.pos.column;
    warning["message"] = d.message;
    return warning;
}

// The schema is docs/fdptool-info-json.md.
void writeJson(const std::string& path, const vrml::LoadResult& result, std::ostream& out)
{
    const vrml::Scene& scene = *result.scene;
    Json info = Json::object();
    info["file"] = path;
    info["surfaces"] = Json::array();
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i)
        info["surfaces"].push_back(surfaceJson(i, scene.surfaces[i]));
    info["decorations"] = Json::array();
    for (const vrml::Decoration& d : scene.decorations)
        info["decorations"].push_back(decorationJson(d));
    info["bounds"] = boundsJson(scene.bounds());
    info["warnings"] = Json::array();
    for (const vrml::Diagnostic& d : result.diagnostics)
        info["warnings"].push_back(warningJson(d));
    writeJsonLine(info, out);
}

void writeText(const std::string& path, const vrml::LoadResult& result, std::ostream& out)
{
    const vrml::Scene& scene = *result.scene;
    out << "model: " << path << '\n';
    out << "surfaces: " << scene.surfaces.size() << " (" << scene.vertexCount() << " vertices, "
        << scene.triangleCount() << " triangles)\n";
    std::size_t nameWidth = 4;
    for (const vrml::Surface& s : scene.surfaces)
        nameWidth = std::max(nameWidth, s.name.size());
    char line[512];
    std::snprintf(line, sizeof line, "  %5s  %-*s  %9s  %9s  %s | %s\n", "index", int(nameWidth), "name", "vertices",
                  "triangles", "material", "texture");
    out << line;
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
        const vrml::Surface& s = scene.surfaces[i];
        std::snprintf(line, sizeof line, "  %5zu  %-*s  %9zu  %9zu  ", i, int(nameWidth), s.name.c_str(),
                      s.positions.size(), s.triangles.size());
        out << line << describeMaterial(s) << " | " << describeTexture(s.texture, s.hasTexture) << '\n';
    }
    if (!scene.decorations.empty()) {
        out << "decorations (drawn, not numbered): " << scene.decorations.size() << '\n';
        for (const vrml::Decoration& d : scene.decorations)
            out << "  " << d.nodeType << (d.name.empty() ? "" : " " + d.name) << ", " << d.positions.size()
                << " vertices\n";
    }
    const vrml::Bounds b = scene.bounds();
    if (b.empty)
        out << "bounds: empty\n";
    else
        out << "bounds: min " << vec(b.min) << "  max " << vec(b.max) << "  size " << vec(b.size()) << '\n';
    out << "warnings: " << result.diagnostics.size() << '\n';
    for (const vrml::Diagnostic& d : result.diagnostics)
        out << "  " << d.format() << '\n';
}

void writeVertices(const vrml::Scene& scene, std::ostream& out)
{
    std::string buffer;
    buffer.reserve(1 << 16);
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
        const auto& positions = scene.surfaces[s].positions;
        for (std::size_t v = 0; v < positions.size(); ++v) {
            buffer += std::to_string(s);
            buffer += '.';
            buffer += std::to_string(v);
            buffer += ' ';
            buffer += vec(positions[v]);
            buffer += '\n';
            if (buffer.size() > (1 << 16) - 256) {
                out << buffer;
                buffer.clear();
            }
        }
    }
    out << buffer;
}

}  // namespace

int runInfo(std::span<const std::string_view> args, std::ostream& out, std::ostream& err)
{
    bool json = false, vertices = false;
    std::string path;
    for (std::string_view a : args) {
        if (a == "--help" || a == "-h") {
            out << kInfoUsage;
            return 0;
        }
        if (a == "--json")
            json = true;
        else if (a == "--vertices")
            vertices = true;
        else if (a.starts_with("-")) {
            err << "fdptool info: unknown option '" << a << "'\n" << kInfoUsage;
            return 2;
        } else if (path.empty())
            path = std::string(a);
        else {
            err << "fdptool info: one model at a time ('" << a << "' is extra)\n";
            return 2;
        }
    }
    if (path.empty()) {
        err << kInfoUsage;
        return 2;
    }
    const vrml::LoadResult result = import::loadModel(path);
    if (!result.ok()) {
        for (const vrml::Diagnostic& d : result.diagnostics)
            err << d.format() << '\n';
        return 1;
    }
    if (vertices)
        writeVertices(*result.scene, out);
    else if (json)
        writeJson(path, result, out);
    else
        writeText(path, result, out);
    return out.good() ? 0 : 1;
}

}  // namespace fdp::cli
