#include "face_generator.h"
#include "number_text.h"

#include "sys/atomic_file.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <future>
#include <memory>
#include <ostream>
#include <string_view>
#include <vector>

namespace fdp::facegen {

namespace {

// Bump when the geometry or the text layout changes, so caches of generated files notice.
constexpr int kGeneratorVersion = 2;

// Formats into a large buffer and hands full buffers to a background writer, so formatting (about half the
// time for big models) overlaps with the stream's own work.
class TextSink {
public:
    explicit TextSink(std::ostream& out) : m_out(out)
    {
        for (std::unique_ptr<char[]>& b : m_buffers)
            b.reset(new char[kBufferSize]);  // uninitialised: every byte sent is written first
    }
    ~TextSink()
    {
        flush();
        if (m_pending.valid())
            m_pending.wait();
    }
    TextSink(const TextSink&) = delete;
    TextSink& operator=(const TextSink&) = delete;

    void text(std::string_view s)
    {
        while (!s.empty()) {
            reserve(1);
            const std::size_t n = std::min(s.size(), kBufferSize - m_used);
            std::memcpy(current() + m_used, s.data(), n);
            m_used += n;
            s.remove_prefix(n);
        }
    }
    void number(float v)
    {
        reserve(16);
        m_used = std::size_t(detail::formatFloat6(current() + m_used, v) - current());
    }
    void number(std::int64_t v)
    {
        reserve(24);
        m_used = std::size_t(std::to_chars(current() + m_used, current() + m_used + 24, v).ptr - current());
    }
    void vec(const glm::vec3& v)
    {
        number(v.x);
        text(" ");
        number(v.y);
        text(" ");
        number(v.z);
    }
    void flush()
    {
        if (m_used == 0)
            return;
        if (m_pending.valid())
            m_pending.wait();
        const char* data = current();
        const auto size = std::streamsize(m_used);
        m_pending = std::async(std::launch::async, [this, data, size] { m_out.write(data, size); });
        m_which ^= 1;
        m_used = 0;
    }

private:
    static constexpr std::size_t kBufferSize = std::size_t(1) << 23;

    char* current() { return m_buffers[std::size_t(m_which)].get(); }
    void reserve(std::size_t n)
    {
        if (m_used + n > kBufferSize)
            flush();
    }

    std::ostream& m_out;
    std::array<std::unique_ptr<char[]>, 2> m_buffers;
    int m_which = 0;
    std::size_t m_used = 0;
    std::future<void> m_pending;
};

void writeIndices(TextSink& out, std::string_view field, const std::vector<std::vector<std::uint32_t>>& polygons)
{
    out.text("        ");
    out.text(field);
    out.text(" [\n");
    for (const std::vector<std::uint32_t>& f : polygons) {
        out.text("          ");
        for (std::uint32_t i : f) {
            out.number(std::int64_t(i));
            out.text(", ");
        }
        out.text("-1,\n");
    }
    out.text("        ]\n");
}

void writeSurface(TextSink& out, const FaceSurface& s)
{
    out.text("DEF ");
    out.text(s.name);
    out.text(" Transform {\n  translation 0 0 0\n  children [\n    Shape {\n      appearance Appearance {\n");
    out.text("        material Material {\n          diffuseColor ");
    out.vec(s.diffuseColor);
    out.text("\n          ambientIntensity 0.2\n          specularColor 0.1 0.1 0.1\n          shininess 0.15\n");
    out.text("          transparency 0\n        }\n");
    if (!s.textureUrl.empty()) {
        out.text("        texture ImageTexture { url \"");
        for (char c : s.textureUrl) {
            if (c == '"' || c == '\\')
                out.text("\\");
            out.text(std::string_view(&c, 1));
        }
        out.text("\" repeatS FALSE repeatT FALSE }\n");
    }
    out.text("      }\n");
    out.text("      geometry DEF ");
    out.text(s.name);
    out.text("-FACES IndexedFaceSet {\n        ccw TRUE\n        solid ");
    out.text(s.closed ? "TRUE" : "FALSE");
    out.text("\n        convex TRUE\n        creaseAngle 1\n");

    out.text("        coord DEF ");
    out.text(s.name);
    out.text("-COORD Coordinate { point [\n");
    for (const glm::vec3& p : s.positions) {
        out.text("          ");
        out.vec(p);
        out.text(",\n");
    }
    out.text("        ] }\n");
    if (!s.normals.empty()) {
        out.text("        normal Normal { vector [\n");
        for (const glm::vec3& n : s.normals) {
            out.text("          ");
            out.vec(n);
            out.text(",\n");
        }
        out.text("        ] }\n        normalPerVertex TRUE\n");
    }
    if (!s.texCoords.empty()) {
        out.text("        texCoord DEF ");
        out.text(s.name);
        out.text("-TEXCOORD TextureCoordinate { point [\n");
        for (const glm::vec2& t : s.texCoords) {
            out.text("          ");
            out.number(t.x);
            out.text(" ");
            out.number(t.y);
            out.text(",\n");
        }
        out.text("        ] }\n");
    }
    writeIndices(out, "coordIndex", s.faces);
    if (!s.normals.empty())
        writeIndices(out, "normalIndex", s.faces);
    if (!s.texCoords.empty())
        writeIndices(out, "texCoordIndex", s.texCoordFaces.empty() ? s.faces : s.texCoordFaces);
    out.text("      }\n    }\n  ]\n}\n");
}

}  // namespace

std::string generatorStamp(const FaceOptions& o)
{
    std::string s = "# fdp facegen " + std::to_string(kGeneratorVersion) + "; targetVertices " +
                    std::to_string(o.targetVertices) + "; variant " + std::to_string(o.variant);
    char buffer[32];
    const auto add = [&](const char* label, float v) {
        s += label;
        s.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
    };
    add("; scale ", o.scale);
    add("; rotation ", o.rotationDegrees.x);
    add(" ", o.rotationDegrees.y);
    add(" ", o.rotationDegrees.z);
    s += std::string("; normals ") + (o.normals ? "1" : "0") + "; texCoords " + (o.texCoords ? "1" : "0");
    if (o.upperLipDip > 0.0f)
        add("; upperLipDip ", o.upperLipDip);
    if (!o.eyeTextureUrl.empty())
        s += "; eyeTexture " + o.eyeTextureUrl;
    return s;
}

void writeVrml(const FaceModel& model, std::ostream& stream)
{
    TextSink out(stream);
    out.text("#VRML V2.0 utf8\n");
    out.text(generatorStamp(model.options));
    out.text(
        "\n# A procedural head: skin (upper and lower lips cut apart), eyes, teeth and tongue. +x is the face's\n"
        "# left, +y up, the gaze along +z.\n");
    out.text("WorldInfo {\n  title \"fdpedit generated face\"\n  info [ \"");
    out.text(std::to_string(model.vertexCount()));
    out.text(" vertices\" ]\n}\n");
    for (const FaceSurface& s : model.surfaces)
        writeSurface(out, s);
}

bool writeVrmlFile(const FaceModel& model, const std::string& path, std::string* error)
{
    std::string failure;
    const bool written = sys::writeFileAtomically(
        path,
        [&model](std::ostream& out) {
            writeVrml(model, out);
            return true;  // a failed write shows in the stream's state, which the writer checks
        },
        &failure);
    if (!written && error)
        *error = "cannot write '" + path + "': " + failure;
    return written;
}

}  // namespace fdp::facegen
