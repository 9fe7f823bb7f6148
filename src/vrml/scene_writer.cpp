#include "scene_writer.h"

#include "sys/atomic_file.h"
#include "sys/gzip.h"

#include <charconv>
#include <cmath>
#include <filesystem>

#include <iterator>
#include <cstdio>
#include <string_view>

namespace fdp::vrml {

namespace fs = std::filesystem;

namespace {

// The shortest decimal that reads back as `v`. The VRML reader rounds through double, so a float whose
// shortest form would round differently that way is written in double precision instead.
void appendFloat(std::string& out, float v) { appendVrmlFloat(out, v); }

void appendVec(std::string& out, const float* v, int n);

}  // namespace

void appendVrmlFloat(std::string& out, float v)
{
    if (v == 0.0f) {
        out += std::signbit(v) ? "-0" : "0";
        return;
    }
    char buffer[40];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    double back = 0.0;
    std::from_chars(buffer, end, back);
    if (float(back) != v)
        end = std::to_chars(buffer, buffer + sizeof buffer, double(v)).ptr;
    out.append(buffer, end);
}

void appendVrmlPoints(std::string& out, std::span<const glm::vec3> points, std::string_view indent)
{
    for (const glm::vec3& p : points) {
        out += indent;
        appendVec(out, &p.x, 3);
        out += ",\n";
    }
}

namespace {

void appendVec(std::string& out, const float* v, int n)
{
    for (int i = 0; i < n; ++i) {
        if (i)
            out += ' ';
        appendFloat(out, v[i]);
    }
}

void appendUint(std::string& out, std::uint32_t v)
{
    char buffer[16];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

// A VRML97 string: quotes and backslashes escaped (ISO/IEC 14772-1, 5.3.15).
void appendString(std::string& out, std::string_view s)
{
    out += '"';
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    out += '"';
}

bool validUtf8(std::string_view s)
{
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (extra < 0 || (extra > 0 && i + std::size_t(extra) >= s.size()))
            return false;
        for (int k = 1; k <= extra; ++k)
            if ((static_cast<unsigned char>(s[i + std::size_t(k)]) & 0xC0) != 0x80)
                return false;
        i += std::size_t(extra) + 1;
    }
    return true;
}

// A url that the reader's percent-decoding and '#' cutting give back as `path`.
std::string urlOf(const std::string& path)
{
    std::string url;
    for (char c : path) {
        if (c == '%' || c == '#' || c == '"' || c == '\\') {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
            url += hex;
        } else {
            url += c;
        }
    }
    return url;
}

std::string textureUrl(const Texture& texture, const std::string& outputPath)
{
    std::error_code ec;
    const fs::path target = fs::absolute(fs::path(texture.path), ec);
    const fs::path folder = fs::absolute(fs::path(outputPath), ec).parent_path();
    // Relative (with ".." where needed) so the folders can move together; absolute when the two share nothing
    // below the root, where a relative path would only break on another machine.
    const auto top = [](const fs::path& p) {
        return std::next(p.begin()) == p.end() ? fs::path() : *std::next(p.begin());
    };
    if (top(target) != top(folder))
        return urlOf(target.generic_string());
    return urlOf(target.lexically_proximate(folder).generic_string());
}

void writeMaterial(std::string& out, const Material& m)
{
    out += "    material Material {\n      diffuseColor ";
    appendVec(out, &m.diffuseColor.x, 3);
    out += "\n      ambientIntensity ";
    appendFloat(out, m.ambientIntensity);
    out += "\n      specularColor ";
    appendVec(out, &m.specularColor.x, 3);
    out += "\n      emissiveColor ";
    appendVec(out, &m.emissiveColor.x, 3);
    out += "\n      shininess ";
    appendFloat(out, m.shininess);
    out += "\n      transparency ";
    appendFloat(out, m.transparency);
    out += "\n    }\n";
}

void writeTexture(std::string& out, const Texture& t, const std::string& outputPath)
{
    if (t.isPixelTexture()) {
        out += "    texture PixelTexture {\n      image ";
        appendUint(out, std::uint32_t(t.width));
        out += ' ';
        appendUint(out, std::uint32_t(t.height));
        out += " 4";
        const std::size_t n = std::size_t(t.width) * std::size_t(t.height);
        for (std::size_t i = 0; i < n && 4 * i + 3 < t.pixels.size(); ++i) {
            char hex[32];
            const std::uint8_t* p = &t.pixels[4 * i];
            std::snprintf(hex, sizeof hex, "%s0x%02X%02X%02X%02X", i % 8 ? " " : "\n        ", p[0], p[1], p[2], p[3]);
            out += hex;
        }
        out += '\n';
    } else {
        out += "    texture ImageTexture {\n      url [";
        if (!t.path.empty()) {
            appendString(out, textureUrl(t, outputPath));
        } else {
            for (std::size_t i = 0; i < t.urls.size(); ++i) {
                out += i ? ", " : "";
                appendString(out, t.urls[i]);
            }
        }
        out += "]\n";
    }
    out += t.repeatS ? "" : "      repeatS FALSE\n";
    out += t.repeatT ? "" : "      repeatT FALSE\n";
    out += "    }\n";
}

void writeAppearance(std::string& out, bool hasMaterial, const Material& m, const Texture* texture,
                     const std::string& outputPath)
{
    if (!hasMaterial && !texture)
        return;
    out += "  appearance Appearance {\n";
    if (hasMaterial)
        writeMaterial(out, m);
    if (texture)
        writeTexture(out, *texture, outputPath);
    out += "  }\n";
}

// " field [ ... ] }": the list of a Coordinate, Normal or Color node that the caller opened.
void writePoints(std::string& out, const char* field, std::span<const glm::vec3> points)
{
    out += ' ';
    out += field;
    out += " [\n";
    appendVrmlPoints(out, points);
    out += "    ] }\n";
}

// `corners` are triangles over some table; each becomes "a b c -1".
void writeIndex(std::string& out, const char* field, const std::vector<Triangle>& corners)
{
    out += "    ";
    out += field;
    out += " [\n";
    for (std::size_t t = 0; t < corners.size(); ++t) {
        out += t % 8 ? " " : (t ? "\n      " : "      ");
        for (std::uint32_t v : corners[t].v) {
            appendUint(out, v);
            out += ' ';
        }
        out += "-1";
    }
    out += "\n    ]\n";
}

void writeSurface(std::string& out, const Surface& s, const std::string& outputPath,
                  const WriteHooks::SurfaceHook& hook)
{
    out += "DEF " + vrmlName(s.name) + " Shape {\n";
    writeAppearance(out, s.hasMaterial, s.material, s.hasTexture ? &s.texture : nullptr, outputPath);
    out += "  geometry IndexedFaceSet {\n";
    if (!s.solid)
        out += "    solid FALSE\n";
    if (hook.dropNormals) {
        out += "    creaseAngle ";
        appendFloat(out, hook.creaseAngle);
        out += '\n';
    }
    out +=
        hook.coordinateDef.empty() ? "    coord Coordinate {" : "    coord DEF " + hook.coordinateDef + " Coordinate {";
    const bool replaced = hook.positions.size() == s.positions.size() && !s.positions.empty();
    writePoints(out, "point", replaced ? hook.positions : std::span<const glm::vec3>(s.positions));
    writeIndex(out, "coordIndex", s.triangles);
    const RenderMesh& r = s.render;
    // The render mesh's triangles run parallel to the surface's, so its vertices index the attributes per corner.
    const std::vector<Triangle>& renderTriangles = s.renderTriangles();
    if (renderTriangles.size() != s.triangles.size() || r.positionOf.empty())
        return void(out += "  }\n}\n");
    if (r.normals.size() == r.positionOf.size() && !hook.dropNormals) {
        out += "    normal Normal {";
        writePoints(out, "vector", r.normals);
        writeIndex(out, "normalIndex", renderTriangles);
    }
    if (r.texCoords.size() == r.positionOf.size()) {
        out += "    texCoord TextureCoordinate { point [\n";
        for (const glm::vec2& uv : r.texCoords) {
            out += "      ";
            appendVec(out, &uv.x, 2);
            out += ",\n";
        }
        out += "    ] }\n";
        writeIndex(out, "texCoordIndex", renderTriangles);
    }
    if (r.colors.size() == r.positionOf.size()) {
        std::vector<glm::vec3> rgb;
        rgb.reserve(r.colors.size());
        for (const glm::vec4& c : r.colors)
            rgb.emplace_back(c);
        out += "    color Color {";
        writePoints(out, "color", rgb);
        writeIndex(out, "colorIndex", renderTriangles);
    }
    out += "  }\n}\n";
}

void writeDecoration(std::string& out, const Decoration& d)
{
    out += "Shape {\n";
    writeAppearance(out, d.hasMaterial, d.material, nullptr, {});
    out += d.kind == DecorationKind::Lines ? "  geometry IndexedLineSet {\n" : "  geometry PointSet {\n";
    out += "    coord Coordinate {";
    writePoints(out, "point", d.positions);
    if (d.colors.size() == d.positions.size() && !d.colors.empty()) {
        std::vector<glm::vec3> rgb(d.colors.begin(), d.colors.end());
        out += "    color Color {";
        writePoints(out, "color", rgb);
    }
    if (d.kind == DecorationKind::Lines) {
        out += "    coordIndex [\n     ";
        for (std::size_t i = 0; i + 1 < d.indices.size(); i += 2) {
            out += ' ';
            appendUint(out, d.indices[i]);
            out += ' ';
            appendUint(out, d.indices[i + 1]);
            out += " -1";
        }
        out += "\n    ]\n";
    }
    out += "  }\n}\n";
}

}  // namespace

std::string vrmlName(const std::string& name)
{
    static constexpr std::string_view kKeywords[] = {"DEF",   "EXTERNPROTO", "FALSE", "IS",   "NULL",
                                                     "PROTO", "ROUTE",       "TO",    "TRUE", "USE"};
    const bool keepHighBytes = validUtf8(name);
    std::string id;
    for (char ch : name) {
        const unsigned char c = static_cast<unsigned char>(ch);
        const bool excluded = c <= 0x20 || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' || c == '[' ||
                              c == '\\' || c == ']' || c == '{' || c == '}' || c == 0x7f ||
                              (c >= 0x80 && !keepHighBytes);
        id += excluded ? '_' : ch;
    }
    if (id.empty())
        return "surface";
    const char first = id.front();
    if ((first >= '0' && first <= '9') || first == '+' || first == '-')
        id.insert(id.begin(), '_');
    for (std::string_view k : kKeywords)
        if (id == k)
            id.insert(id.begin(), '_');
    return id;
}

std::string sceneToVrml(const Scene& scene, const std::string& outputPath, std::vector<std::string>* warnings)
{
    return sceneToVrml(scene, outputPath, warnings, {});
}

std::string sceneToVrml(const Scene& scene, const std::string& outputPath, std::vector<std::string>* warnings,
                        const WriteHooks& hooks)
{
    std::string out;
    // Enough for typical numbers (about 10 characters a float, 7 an index), so the text is not copied as it grows.
    std::size_t estimate = 4096;
    for (const Surface& s : scene.surfaces)
        estimate += 256 + s.positions.size() * 36 + s.render.positionOf.size() * 96 + s.triangles.size() * 96;
    out.reserve(estimate);
    out += "#VRML V2.0 utf8\n# Written by fdpedit: one Shape per surface, in surface order, world-space points.\n";
    for (const std::string& line : hooks.headerComments)
        out += "# " + line + "\n";
    for (std::size_t i = 0; i < scene.surfaces.size(); ++i)
        writeSurface(out, scene.surfaces[i], outputPath, hooks.surface ? hooks.surface(i) : WriteHooks::SurfaceHook{});
    std::size_t dropped = 0;
    for (const Decoration& d : scene.decorations) {
        if (d.kind == DecorationKind::Triangles)
            ++dropped;
        else
            writeDecoration(out, d);
    }
    if (dropped && warnings)
        warnings->push_back(std::to_string(dropped) +
                            " primitive decoration(s) (Box, Sphere, Cylinder, Cone) not written: they take no "
                            "surface number and VRML97 has no node that keeps their triangles unnumbered");
    if (hooks.epilogue)
        hooks.epilogue(out);
    return out;
}

WriteResult writeSceneFile(const Scene& scene, const std::string& path, const WriteOptions& options)
{
    if (fs::path(path).filename().empty())
        return {false, "cannot write '" + path + "': the path names no file", {}};
    std::vector<std::string> warnings;
    WriteResult result = writeVrmlText(sceneToVrml(scene, path, &warnings), path, options);
    result.warnings.insert(result.warnings.begin(), warnings.begin(), warnings.end());
    return result;
}

WriteResult writeVrmlText(const std::string& text, const std::string& path, const WriteOptions& options)
{
    WriteResult result;
    const fs::path target(path);
    if (target.filename().empty()) {
        result.error = "cannot write '" + path + "': the path names no file";
        return result;
    }
    std::string compressed;
    if (options.gzip) {
        if (!sys::gzipText(text, compressed, options.gzipLevel)) {
            result.error = "cannot write '" + path + "': compression failed";
            return result;
        }
    }
    std::string failure;
    if (!sys::writeFileAtomically(path, options.gzip ? compressed : text, &failure)) {
        result.error = "cannot write '" + path + "': " + failure;
        return result;
    }
    result.ok = true;
    return result;
}

}  // namespace fdp::vrml
