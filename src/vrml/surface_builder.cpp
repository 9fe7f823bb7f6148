#include "surface_builder.h"

#include "normals.h"
#include "primitives.h"
#include "triangulate.h"
#include "url.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fdp::vrml {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Past this many warnings of one kind in one surface, the rest are counted in a single line.
constexpr int kWarningsPerKind = 5;

class WarningSink {
public:
    WarningSink(Diagnostics& out, const Node& node) : m_out(out), m_node(node) {}
    ~WarningSink()
    {
        if (m_dropped > 0)
            m_out.push_back({Severity::Warning, m_node.file, m_node.pos,
                             std::to_string(m_dropped) + " more problems like these in this " + m_node.type});
    }
    void add(SourcePos pos, std::string message)
    {
        if (m_count++ < kWarningsPerKind)
            m_out.push_back({Severity::Warning, m_node.file, pos.line ? pos : m_node.pos, std::move(message)});
        else
            ++m_dropped;
    }

private:
    Diagnostics& m_out;
    const Node& m_node;
    int m_count = 0;
    int m_dropped = 0;
};

SourcePos fieldPos(const Node& node, std::string_view name)
{
    const Field* f = node.find(name);
    return f ? f->pos : node.pos;
}

// The node of an SFNode field when it has the type the field takes; a warning and null otherwise.
NodePtr typedNode(const Node& owner, std::string_view field, std::string_view type, Diagnostics& diagnostics)
{
    NodePtr n = owner.getNode(field);
    if (!n || n->type == type)
        return n;
    diagnostics.push_back({Severity::Warning, owner.file, n->pos,
                           "'" + std::string(field) + "' of " + owner.type + " takes a " + std::string(type) +
                               " node but found " + n->type});
    return nullptr;
}

glm::vec3 vec3At(const std::vector<float>& f, std::size_t i) { return {f[3 * i], f[3 * i + 1], f[3 * i + 2]}; }

// The texture coordinates VRML97 assigns when none are given: the bounding box's longest side maps to s in
// [0, 1], the second longest to t, with the same scale (6.23, "texCoord").
std::vector<glm::vec2> defaultTexCoords(const std::vector<float>& points)
{
    const std::size_t n = points.size() / 3;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < n; ++i) {
        lo = glm::min(lo, vec3At(points, i));
        hi = glm::max(hi, vec3At(points, i));
    }
    const glm::vec3 size = hi - lo;
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] > size[b]; });
    const float scale = size[axes[0]] > 0.0f ? 1.0f / size[axes[0]] : 1.0f;
    std::vector<glm::vec2> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = vec3At(points, i) - lo;
        out[i] = {p[axes[0]] * scale, p[axes[1]] * scale};
    }
    return out;
}

// Tc' = -C * S * R * C * T * Tc (6.48): translate, move the centre to the origin, rotate, scale, move back.
void applyTextureTransform(const Node* tt, std::vector<glm::vec2>& uv)
{
    if (!tt || tt->type != "TextureTransform")
        return;
    auto vec2Of = [&](std::string_view name, glm::vec2 fallback) {
        const std::vector<float>* f = tt->getFloats(name);
        return f && f->size() == 2 ? glm::vec2((*f)[0], (*f)[1]) : fallback;
    };
    const glm::vec2 c = vec2Of("center", {0, 0});
    const glm::vec2 s = vec2Of("scale", {1, 1});
    const glm::vec2 t = vec2Of("translation", {0, 0});
    const float r = tt->getFloat("rotation", 0.0f);
    const float cr = std::cos(r), sr = std::sin(r);
    for (glm::vec2& p : uv) {
        glm::vec2 q = p + t + c;
        q = {cr * q.x - sr * q.y, sr * q.x + cr * q.y};
        q *= s;
        p = q - c;
    }
}

glm::vec4 colorAt(const std::vector<float>& f, std::size_t i) { return {f[3 * i], f[3 * i + 1], f[3 * i + 2], 1.0f}; }

}  // namespace

void readAppearance(const Node* appearance, const std::string& modelFile, Material& material, bool& hasMaterial,
                    Texture& texture, bool& hasTexture, Diagnostics& diagnostics)
{
    hasMaterial = false;
    hasTexture = false;
    if (!appearance || appearance->type != "Appearance")
        return;
    if (NodePtr m = typedNode(*appearance, "material", "Material", diagnostics)) {
        hasMaterial = true;
        auto color = [&](std::string_view name, glm::vec3 fallback) {
            const std::vector<float>* f = m->getFloats(name);
            return f && f->size() == 3 ? glm::clamp(glm::vec3((*f)[0], (*f)[1], (*f)[2]), 0.0f, 1.0f) : fallback;
        };
        material.diffuseColor = color("diffuseColor", material.diffuseColor);
        material.emissiveColor = color("emissiveColor", material.emissiveColor);
        material.specularColor = color("specularColor", material.specularColor);
        material.ambientIntensity = std::clamp(m->getFloat("ambientIntensity", material.ambientIntensity), 0.0f, 1.0f);
        material.shininess = std::clamp(m->getFloat("shininess", material.shininess), 0.0f, 1.0f);
        material.transparency = std::clamp(m->getFloat("transparency", material.transparency), 0.0f, 1.0f);
    }
    NodePtr t = appearance->getNode("texture");
    if (!t)
        return;
    texture.repeatS = t->getBool("repeatS", true);
    texture.repeatT = t->getBool("repeatT", true);
    if (t->type == "ImageTexture") {
        hasTexture = true;
        if (const std::vector<std::string>* urls = t->getStrings("url"))
            texture.urls = *urls;
        bool anyLocal = false;
        for (const std::string& url : texture.urls) {
            const ResolvedUrl r = resolveUrl(url, modelFile);
            anyLocal |= !r.remote;
            if (r.remote) {
                diagnostics.push_back({Severity::Warning, t->file, fieldPos(*t, "url"),
                                       "texture url '" + url + "' is not fetched: fdpedit never reads from the network"});
                continue;
            }
            if (!r.path.empty()) {
                texture.path = r.path;
                break;
            }
        }
        if (texture.path.empty() && (anyLocal || texture.urls.empty())) {
            std::string tried;
            for (const std::string& url : texture.urls)
                tried += (tried.empty() ? "'" : ", '") + url + "'";
            diagnostics.push_back({Severity::Warning, t->file, fieldPos(*t, "url"),
                                   "texture not found: " + (tried.empty() ? std::string("no url given") : tried)});
        }
    } else if (t->type == "PixelTexture") {
        const std::vector<std::int32_t>* image = t->getInts("image");
        if (!image || image->size() < 3)
            return;
        const int w = (*image)[0], h = (*image)[1], comps = (*image)[2];
        if (w <= 0 || h <= 0 || comps <= 0)
            return;
        hasTexture = true;
        texture.width = w;
        texture.height = h;
        texture.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
        for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i) {
            const std::uint32_t p = std::uint32_t((*image)[3 + i]);
            std::uint8_t* out = &texture.pixels[4 * i];
            switch (comps) {
            case 1: out[0] = out[1] = out[2] = std::uint8_t(p); out[3] = 255; break;
            case 2: out[0] = out[1] = out[2] = std::uint8_t(p >> 8); out[3] = std::uint8_t(p); break;
            case 3: out[0] = std::uint8_t(p >> 16); out[1] = std::uint8_t(p >> 8); out[2] = std::uint8_t(p); out[3] = 255; break;
            default: out[0] = std::uint8_t(p >> 24); out[1] = std::uint8_t(p >> 16); out[2] = std::uint8_t(p >> 8); out[3] = std::uint8_t(p); break;
            }
        }
    } else {
        diagnostics.push_back({Severity::Warning, t->file, t->pos, t->type + " is not displayed"});
    }
}

Surface buildSurface(const ShapeInstance& instance, Diagnostics& diagnostics)
{
    const Node& ifs = *instance.geometry;
    Surface surface;
    surface.name = instance.name;
    surface.solid = ifs.getBool("solid", true);
    readAppearance(instance.appearance, ifs.file, surface.material, surface.hasMaterial, surface.texture,
                   surface.hasTexture, diagnostics);
    WarningSink warn(diagnostics, ifs);

    static const std::vector<float> kNoFloats;
    static const std::vector<std::int32_t> kNoInts;
    const bool wrongCoordType = ifs.getNode("coord") && ifs.getNode("coord")->type != "Coordinate";
    const NodePtr coordNode = typedNode(ifs, "coord", "Coordinate", diagnostics);
    const std::vector<float>* pointsPtr = coordNode ? coordNode->getFloats("point") : nullptr;
    if (!pointsPtr) {
        if (!wrongCoordType)
            warn.add(ifs.pos, "IndexedFaceSet has no Coordinate points; the surface is empty");
        pointsPtr = &kNoFloats;
    }
    const std::vector<float>& points = *pointsPtr;
    const std::size_t n = points.size() / 3;

    const glm::mat4& m = instance.matrix;
    surface.positions.resize(n);
    std::vector<bool> finite(n, true);
    bool anyNonFinite = false;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = vec3At(points, i);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            finite[i] = false;
            anyNonFinite = true;
            warn.add(fieldPos(*coordNode, "point"), "coordinate point " + std::to_string(i) +
                                                        " is not a finite number; faces using it are skipped");
        }
        surface.positions[i] = glm::vec3(m * glm::vec4(p, 1.0f));
    }

    const std::vector<std::int32_t>& coordIndex = ifs.getInts("coordIndex") ? *ifs.getInts("coordIndex") : kNoInts;
    const SourcePos coordIndexPos = fieldPos(ifs, "coordIndex");
    const bool convex = ifs.getBool("convex", true);
    const bool flip = !ifs.getBool("ccw", true) != (glm::determinant(glm::mat3(m)) < 0.0f);

    // Triangles with, for each corner, its place k in coordIndex (the attribute indices are read at the same k).
    std::vector<std::array<std::uint32_t, 3>> cornerSlots;
    std::vector<std::uint32_t> faceOf;
    cornerSlots.reserve(coordIndex.size());
    faceOf.reserve(coordIndex.size());
    std::vector<glm::vec3> polygon;
    std::vector<std::uint32_t> slots;
    std::vector<std::array<std::uint32_t, 3>> local;
    std::uint32_t face = 0;
    std::size_t k = n == 0 ? coordIndex.size() : 0;  // without points every face would be reported: say it once
    while (k < coordIndex.size()) {
        slots.clear();
        bool bad = false;
        std::size_t start = k;
        for (; k < coordIndex.size() && coordIndex[k] >= 0; ++k)
            slots.push_back(std::uint32_t(k));
        const bool terminated = k < coordIndex.size();
        if (terminated && coordIndex[k] != -1) {
            warn.add(coordIndexPos, "face " + std::to_string(face) + " ends with " + std::to_string(coordIndex[k]) +
                                        " instead of -1; the face is skipped");
            bad = true;
        }
        ++k;
        for (std::uint32_t s : slots) {
            const std::int32_t v = coordIndex[s];
            if (std::size_t(v) >= n) {
                warn.add(coordIndexPos, "face " + std::to_string(face) + " uses vertex " + std::to_string(v) +
                                            " but the Coordinate has " + std::to_string(n) + " points; the face is skipped");
                bad = true;
                break;
            }
            if (!finite[std::size_t(v)])
                bad = true;
        }
        (void)start;
        if (!bad && slots.size() >= 3) {
            polygon.clear();
            for (std::uint32_t s : slots)
                polygon.push_back(surface.positions[std::size_t(coordIndex[s])]);
            local.clear();
            triangulatePolygon(polygon, convex, local);
            for (const auto& t : local) {
                std::array<std::uint32_t, 3> tri{slots[t[0]], slots[t[1]], slots[t[2]]};
                if (flip)
                    std::swap(tri[1], tri[2]);
                cornerSlots.push_back(tri);
                faceOf.push_back(face);
            }
        } else if (!bad && !slots.empty()) {
            warn.add(coordIndexPos, "face " + std::to_string(face) + " has " + std::to_string(slots.size()) +
                                        " vertices; a face needs at least 3 and is skipped");
        }
        ++face;
    }
    const std::uint32_t faceCount = face;
    (void)anyNonFinite;

    surface.triangles.resize(cornerSlots.size());
    for (std::size_t t = 0; t < cornerSlots.size(); ++t)
        for (int c = 0; c < 3; ++c)
            surface.triangles[t].v[c] = std::uint32_t(coordIndex[cornerSlots[t][c]]);

    // Per-corner attributes.
    const std::size_t corners = cornerSlots.size() * 3;
    std::vector<glm::vec3> cornerNormal(corners);
    bool normalsGiven = false;
    if (NodePtr normalNode = typedNode(ifs, "normal", "Normal", diagnostics); normalNode && normalNode->getFloats("vector")) {
        const std::vector<float>& vectors = *normalNode->getFloats("vector");
        const std::size_t count = vectors.size() / 3;
        const std::vector<std::int32_t>& normalIndex = ifs.getInts("normalIndex") ? *ifs.getInts("normalIndex") : kNoInts;
        const bool perVertex = ifs.getBool("normalPerVertex", true);
        const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
        normalsGiven = true;
        for (std::size_t t = 0; t < cornerSlots.size() && normalsGiven; ++t)
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t slot = cornerSlots[t][c];
                std::int64_t idx;
                if (perVertex)
                    idx = normalIndex.empty() ? coordIndex[slot] : (slot < normalIndex.size() ? normalIndex[slot] : -1);
                else
                    idx = normalIndex.empty() ? faceOf[t] : (faceOf[t] < normalIndex.size() ? normalIndex[faceOf[t]] : -1);
                if (idx < 0 || std::size_t(idx) >= count) {
                    warn.add(fieldPos(ifs, "normalIndex"), "normal index " + std::to_string(idx) + " is out of range (" +
                                                               std::to_string(count) + " normals); normals are computed instead");
                    normalsGiven = false;
                    break;
                }
                glm::vec3 nrm = normalMatrix * vec3At(vectors, std::size_t(idx));
                const float len = glm::length(nrm);
                cornerNormal[3 * t + c] = len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0, 0, 1);
            }
    }
    if (!normalsGiven)
        cornerNormal = computeCornerNormals(surface.positions, surface.triangles, ifs.getFloat("creaseAngle", 0.0f), faceOf);

    std::vector<glm::vec2> uvTable;
    std::vector<std::uint32_t> cornerUv;  // index into uvTable per corner, kNone when absent
    const NodePtr texCoordNode = typedNode(ifs, "texCoord", "TextureCoordinate", diagnostics);
    if (texCoordNode && texCoordNode->getFloats("point")) {
        const std::vector<float>& tp = *texCoordNode->getFloats("point");
        uvTable.resize(tp.size() / 2);
        for (std::size_t i = 0; i < uvTable.size(); ++i)
            uvTable[i] = {tp[2 * i], tp[2 * i + 1]};
        const std::vector<std::int32_t>& texIndex = ifs.getInts("texCoordIndex") ? *ifs.getInts("texCoordIndex") : kNoInts;
        cornerUv.assign(corners, kNone);
        bool ok = true;
        for (std::size_t c = 0; c < corners && ok; ++c) {
            const std::uint32_t slot = cornerSlots[c / 3][c % 3];
            const std::int64_t idx = texIndex.empty() ? coordIndex[slot] : (slot < texIndex.size() ? texIndex[slot] : -1);
            if (idx < 0 || std::size_t(idx) >= uvTable.size()) {
                warn.add(fieldPos(ifs, "texCoordIndex"), "texture coordinate index " + std::to_string(idx) +
                                                             " is out of range (" + std::to_string(uvTable.size()) +
                                                             " coordinates); texture coordinates are ignored");
                ok = false;
            } else {
                cornerUv[c] = std::uint32_t(idx);
            }
        }
        if (!ok) {
            cornerUv.clear();
            uvTable.clear();
        }
    } else if (surface.hasTexture && n > 0) {
        uvTable = defaultTexCoords(points);
        cornerUv.resize(corners);
        for (std::size_t c = 0; c < corners; ++c)
            cornerUv[c] = std::uint32_t(coordIndex[cornerSlots[c / 3][c % 3]]);
    }
    if (!uvTable.empty() && instance.appearance)
        applyTextureTransform(instance.appearance->getNode("textureTransform").get(), uvTable);

    std::vector<std::uint32_t> cornerColor;
    std::vector<glm::vec4> colorTable;
    if (NodePtr colorNode = typedNode(ifs, "color", "Color", diagnostics); colorNode && colorNode->getFloats("color")) {
        const std::vector<float>& cf = *colorNode->getFloats("color");
        colorTable.resize(cf.size() / 3);
        for (std::size_t i = 0; i < colorTable.size(); ++i)
            colorTable[i] = colorAt(cf, i);
        const std::vector<std::int32_t>& colorIndex = ifs.getInts("colorIndex") ? *ifs.getInts("colorIndex") : kNoInts;
        const bool perVertex = ifs.getBool("colorPerVertex", true);
        cornerColor.assign(corners, kNone);
        bool ok = true;
        for (std::size_t c = 0; c < corners && ok; ++c) {
            const std::uint32_t slot = cornerSlots[c / 3][c % 3];
            const std::uint32_t f = faceOf[c / 3];
            std::int64_t idx;
            if (perVertex)
                idx = colorIndex.empty() ? coordIndex[slot] : (slot < colorIndex.size() ? colorIndex[slot] : -1);
            else
                idx = colorIndex.empty() ? f : (f < colorIndex.size() ? colorIndex[f] : -1);
            if (idx < 0 || std::size_t(idx) >= colorTable.size()) {
                warn.add(fieldPos(ifs, "colorIndex"), "color index " + std::to_string(idx) + " is out of range (" +
                                                          std::to_string(colorTable.size()) + " colors); colors are ignored");
                ok = false;
            } else {
                cornerColor[c] = std::uint32_t(idx);
            }
        }
        if (!ok)
            cornerColor.clear();
        (void)faceCount;
    }

    // Render vertices: corners of one position with equal attributes share one vertex. The candidates of a
    // position are chained through `next`, so the search stays local and needs no hash map.
    RenderMesh& r = surface.render;
    std::vector<std::uint32_t> head(n, kNone);
    std::vector<std::uint32_t> next;
    std::vector<std::uint32_t> renderUv, renderColor;
    r.positionOf.reserve(n);
    r.normals.reserve(n);
    next.reserve(n);
    r.triangles.resize(cornerSlots.size());
    const bool hasUv = !cornerUv.empty();
    const bool hasColor = !cornerColor.empty();
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t pos = surface.triangles[c / 3].v[c % 3];
        const glm::vec3& nrm = cornerNormal[c];
        const std::uint32_t uv = hasUv ? cornerUv[c] : kNone;
        const std::uint32_t col = hasColor ? cornerColor[c] : kNone;
        std::uint32_t found = kNone;
        for (std::uint32_t rv = head[pos]; rv != kNone; rv = next[rv])
            if (r.normals[rv] == nrm && (!hasUv || renderUv[rv] == uv) && (!hasColor || renderColor[rv] == col)) {
                found = rv;
                break;
            }
        if (found == kNone) {
            found = std::uint32_t(r.positionOf.size());
            r.positionOf.push_back(pos);
            r.normals.push_back(nrm);
            next.push_back(head[pos]);
            head[pos] = found;
            if (hasUv)
                renderUv.push_back(uv);
            if (hasColor)
                renderColor.push_back(col);
        }
        r.triangles[c / 3].v[c % 3] = found;
    }
    if (hasUv) {
        r.texCoords.resize(renderUv.size());
        for (std::size_t i = 0; i < renderUv.size(); ++i)
            r.texCoords[i] = uvTable[renderUv[i]];
    }
    if (hasColor) {
        r.colors.resize(renderColor.size());
        for (std::size_t i = 0; i < renderColor.size(); ++i)
            r.colors[i] = colorTable[renderColor[i]];
    }
    return surface;
}

bool buildDecoration(const ShapeInstance& instance, Decoration& out, Diagnostics& diagnostics)
{
    const Node& g = *instance.geometry;
    const glm::mat4& m = instance.matrix;
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
    out = Decoration{};
    out.name = instance.name;
    out.nodeType = g.type;
    Texture unusedTexture;
    bool unusedHasTexture = false;
    readAppearance(instance.appearance, g.file, out.material, out.hasMaterial, unusedTexture, unusedHasTexture,
                   diagnostics);
    auto placeMesh = [&](const PrimitiveMesh& mesh) {
        out.kind = DecorationKind::Triangles;
        out.positions.reserve(mesh.positions.size());
        for (const glm::vec3& p : mesh.positions)
            out.positions.push_back(glm::vec3(m * glm::vec4(p, 1.0f)));
        for (const glm::vec3& nrm : mesh.normals)
            out.normals.push_back(glm::normalize(normalMatrix * nrm));
        out.indices = mesh.indices;
        if (glm::determinant(glm::mat3(m)) < 0.0f)
            for (std::size_t i = 0; i + 2 < out.indices.size(); i += 3)
                std::swap(out.indices[i + 1], out.indices[i + 2]);
    };
    auto readPoints = [&](const Node& geometry) -> std::size_t {
        const NodePtr coord = geometry.getNode("coord");
        const std::vector<float>* points = coord ? coord->getFloats("point") : nullptr;
        if (!points)
            return 0;
        const std::size_t count = points->size() / 3;
        out.positions.reserve(count);
        for (std::size_t i = 0; i < count; ++i)
            out.positions.push_back(glm::vec3(m * glm::vec4(vec3At(*points, i), 1.0f)));
        if (NodePtr colorNode = geometry.getNode("color"); colorNode && colorNode->getFloats("color")) {
            const std::vector<float>& cf = *colorNode->getFloats("color");
            if (cf.size() / 3 >= count && geometry.getBool("colorPerVertex", true) && !geometry.getInts("colorIndex"))
                for (std::size_t i = 0; i < count; ++i)
                    out.colors.push_back(colorAt(cf, i));
        }
        return count;
    };
    if (g.type == "Box") {
        const std::vector<float>* s = g.getFloats("size");
        placeMesh(makeBox(s && s->size() == 3 ? glm::vec3((*s)[0], (*s)[1], (*s)[2]) : glm::vec3(2.0f)));
    } else if (g.type == "Sphere") {
        placeMesh(makeSphere(g.getFloat("radius", 1.0f)));
    } else if (g.type == "Cylinder") {
        placeMesh(makeCylinder(g.getFloat("radius", 1.0f), g.getFloat("height", 2.0f), g.getBool("side", true),
                               g.getBool("top", true), g.getBool("bottom", true)));
    } else if (g.type == "Cone") {
        placeMesh(makeCone(g.getFloat("bottomRadius", 1.0f), g.getFloat("height", 2.0f), g.getBool("side", true),
                           g.getBool("bottom", true)));
    } else if (g.type == "PointSet") {
        out.kind = DecorationKind::Points;
        readPoints(g);
    } else if (g.type == "IndexedLineSet") {
        out.kind = DecorationKind::Lines;
        const std::size_t count = readPoints(g);
        const std::vector<std::int32_t>* index = g.getInts("coordIndex");
        WarningSink warn(diagnostics, g);
        if (index)
            for (std::size_t i = 0; i + 1 < index->size(); ++i) {
                const std::int32_t a = (*index)[i], b = (*index)[i + 1];
                if (a < 0 || b < 0)
                    continue;
                if (std::size_t(a) >= count || std::size_t(b) >= count) {
                    warn.add(fieldPos(g, "coordIndex"), "line index out of range; the segment is skipped");
                    continue;
                }
                out.indices.push_back(std::uint32_t(a));
                out.indices.push_back(std::uint32_t(b));
            }
    } else {
        return false;
    }
    return true;
}

}  // namespace fdp::vrml
