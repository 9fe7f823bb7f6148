#include "surface_builder.h"

#include "builder_support.h"

#include "normals.h"
#include "page_warmer.h"
#include "triangulate.h"
#include "url.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>

namespace fdp::vrml {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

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

// Empties the numbers of `field` of `node` when the instance may release them (ShapeInstance::releasable).
void release(const ShapeInstance& instance, const Node* node, std::string_view field)
{
    if (!node || !instance.releasable || !instance.releasable->contains(node))
        return;
    // The flattener was handed the file to consume (flattenSceneConsuming), so the node is not const there.
    if (Field* f = const_cast<Node*>(node)->find(field)) {
        std::vector<float>().swap(f->value.floats);
        std::vector<std::int32_t>().swap(f->value.ints);
    }
}

// At least as many triangles as the faces of `coordIndex` give: k - 2 for a face of k >= 3 corners.
std::size_t triangleBound(const std::vector<std::int32_t>& coordIndex)
{
    std::size_t bound = 0, run = 0;
    for (const std::int32_t v : coordIndex) {
        if (v >= 0) {
            ++run;
            continue;
        }
        bound += run > 2 ? run - 2 : 0;
        run = 0;
    }
    return bound + (run > 2 ? run - 2 : 0);
}

// The faces of `coordIndex` split into triangles: calls `emit(a, b, c, face)` with the places in coordIndex of
// each triangle's corners, wound as the surface is drawn (`flip` reverses them), and the face's number. Faces
// with a bad index or a non-finite point (`finite` is empty when every point is), and faces of fewer than three
// corners, are reported and skipped.
template <typename Emit>
void forEachTriangle(const std::vector<std::int32_t>& coordIndex, const std::vector<glm::vec3>& positions,
                     const std::vector<bool>& finite, bool convex, bool flip, WarningSink& warn,
                     SourcePos coordIndexPos, Emit&& emit)
{
    const std::size_t n = positions.size();
    std::vector<glm::vec3> polygon;
    std::vector<std::uint32_t> slots;
    std::vector<std::array<std::uint32_t, 3>> local;
    std::uint32_t face = 0;
    std::size_t k = n == 0 ? coordIndex.size() : 0;  // without points every face would be reported: say it once
    const std::int32_t* const index = coordIndex.data();
    const std::size_t size = coordIndex.size();
    const bool allFinite = finite.empty();
    while (k < size) {
        // The common face first: a triangle of points in range (a negative one fails the unsigned test) and
        // finite, ended by -1.
        if (k + 3 < size && index[k + 3] == -1) {
            const auto a = std::uint32_t(index[k]), b = std::uint32_t(index[k + 1]), c = std::uint32_t(index[k + 2]);
            if (a < n && b < n && c < n && (allFinite || (finite[a] && finite[b] && finite[c]))) {
                const auto slot = std::uint32_t(k);
                emit(slot, flip ? slot + 2 : slot + 1, flip ? slot + 1 : slot + 2, face);
                k += 4;
                ++face;
                continue;
            }
        }
        slots.clear();
        bool bad = false;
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
                                            " but the Coordinate has " + std::to_string(n) +
                                            " points; the face is skipped");
                bad = true;
                break;
            }
            if (!allFinite && !finite[std::size_t(v)])
                bad = true;
        }
        if (!bad && slots.size() == 3) {
            emit(slots[0], slots[flip ? 2 : 1], slots[flip ? 1 : 2], face);
        } else if (!bad && slots.size() > 3) {
            polygon.clear();
            for (std::uint32_t s : slots)
                polygon.push_back(positions[std::size_t(coordIndex[s])]);
            local.clear();
            triangulatePolygon(polygon, convex, local);
            for (const auto& t : local) {
                std::array<std::uint32_t, 3> tri{slots[t[0]], slots[t[1]], slots[t[2]]};
                if (flip)
                    std::swap(tri[1], tri[2]);
                emit(tri[0], tri[1], tri[2], face);
            }
        } else if (!bad && !slots.empty()) {
            warn.add(coordIndexPos, "face " + std::to_string(face) + " has " + std::to_string(slots.size()) +
                                        " vertices; a face needs at least 3 and is skipped");
        }
        ++face;
    }
}

// The attribute nodes of an IndexedFaceSet whose every attribute is indexed like its points (the common export),
// or nothing when one is not. Then render vertex i is point i and shares the surface's triangles, which
// buildPerPointSurface builds without any per-corner table. Decided before the faces are read, from what cannot
// fail later: given per-vertex normals, texture coordinates and colours (each optional but the normals) of the
// right node types with at least one entry per point and an index that is empty or equal to coordIndex.
struct PerPointAttributes {
    const Node* normal = nullptr;
    const Node* texCoord = nullptr;  // null: none given (the default mapping when the Shape is textured)
    const Node* color = nullptr;     // null: no colours
};

std::optional<PerPointAttributes> perPointAttributes(const Node& ifs, std::size_t n,
                                                     const std::vector<std::int32_t>& coordIndex)
{
    const auto sameAsCoordIndex = [&](std::string_view field) {
        const std::vector<std::int32_t>* index = ifs.getInts(field);
        return !index || index->empty() || *index == coordIndex;
    };
    PerPointAttributes a;
    const NodePtr normal = ifs.getNode("normal");
    if (!normal || normal->type != "Normal" || !normal->getFloats("vector") ||
        normal->getFloats("vector")->size() / 3 < n || !ifs.getBool("normalPerVertex", true) ||
        !sameAsCoordIndex("normalIndex"))
        return std::nullopt;
    a.normal = normal.get();
    if (const NodePtr texCoord = ifs.getNode("texCoord")) {
        if (texCoord->type != "TextureCoordinate")
            return std::nullopt;
        if (const std::vector<float>* uv = texCoord->getFloats("point")) {
            if (uv->size() / 2 < n || !sameAsCoordIndex("texCoordIndex"))
                return std::nullopt;
            a.texCoord = texCoord.get();
        }
    }
    if (const NodePtr color = ifs.getNode("color")) {
        if (color->type != "Color")
            return std::nullopt;
        if (const std::vector<float>* c = color->getFloats("color")) {
            if (c->size() / 3 < n || !ifs.getBool("colorPerVertex", true) || !sameAsCoordIndex("colorIndex"))
                return std::nullopt;
            a.color = color.get();
        }
    }
    return a;
}

// The first attribute index of a surface's corners, in order, that falls outside [0, count): checked while the
// faces are read instead of in another pass over the corners.
struct IndexCheck {
    static constexpr std::size_t kBlock = 4096;

    const std::vector<std::int32_t>* index = nullptr;  // null: the attribute is not given, or cannot be wrong
    bool perVertex = true;
    std::size_t count = 0;
    std::optional<std::int64_t> bad;

    // Stops checking (index = null) when no corner of any face can be out of range, which one pass over the
    // index tells at a fraction of the cost of looking at every corner.
    void skipWhenAllInRange(const std::vector<std::int32_t>& coordIndex, std::size_t points)
    {
        if (!index)
            return;
        bool inRange = true;
        if (perVertex && index->empty()) {
            inRange = count >= points;  // the points' own indices, which the faces check
        } else if (perVertex) {
            inRange = index->size() >= coordIndex.size();
            for (std::size_t k = 0; inRange && k < coordIndex.size(); k += kBlock) {
                bool bad = false;
                for (std::size_t e = std::min(k + kBlock, coordIndex.size()), j = k; j < e; ++j)
                    bad |= coordIndex[j] >= 0 && std::uint64_t(std::uint32_t((*index)[j])) >= count;
                inRange = !bad;
            }
        } else {
            std::size_t faces = 0;
            for (const std::int32_t v : coordIndex)
                faces += v < 0;
            faces += !coordIndex.empty() && coordIndex.back() >= 0;
            inRange = index->empty() ? count >= faces : index->size() >= faces;
            for (std::size_t f = 0; inRange && !index->empty() && f < faces; ++f)
                inRange = std::uint64_t(std::uint32_t((*index)[f])) < count;
        }
        if (inRange)
            index = nullptr;
    }

    void corner(const std::vector<std::int32_t>& coordIndex, std::uint32_t slot, std::uint32_t face)
    {
        if (!index || bad)
            return;
        std::int64_t idx;
        if (perVertex)
            idx = index->empty() ? coordIndex[slot] : (slot < index->size() ? (*index)[slot] : -1);
        else
            idx = index->empty() ? std::int64_t(face) : (face < index->size() ? (*index)[face] : -1);
        if (idx < 0 || std::size_t(idx) >= count)
            bad = idx;
    }
};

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
                diagnostics.push_back(
                    {Severity::Warning, t->file, fieldPos(*t, "url"),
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
                case 1:
                    out[0] = out[1] = out[2] = std::uint8_t(p);
                    out[3] = 255;
                    break;
                case 2:
                    out[0] = out[1] = out[2] = std::uint8_t(p >> 8);
                    out[3] = std::uint8_t(p);
                    break;
                case 3:
                    out[0] = std::uint8_t(p >> 16);
                    out[1] = std::uint8_t(p >> 8);
                    out[2] = std::uint8_t(p);
                    out[3] = 255;
                    break;
                default:
                    out[0] = std::uint8_t(p >> 24);
                    out[1] = std::uint8_t(p >> 16);
                    out[2] = std::uint8_t(p >> 8);
                    out[3] = std::uint8_t(p);
                    break;
            }
        }
    } else {
        diagnostics.push_back({Severity::Warning, t->file, t->pos, t->type + " is not displayed"});
    }
}

namespace {

// The surface of an IndexedFaceSet whose attributes are all indexed like its points (perPointAttributes): the
// triangles straight from coordIndex, render vertex i for point i, and no render triangles of its own
// (Surface::renderTriangles gives the surface's). `surface` holds the positions already; each parsed array is
// released (when the instance may) as soon as it has been read.
void buildPerPointSurface(const ShapeInstance& instance, const PerPointAttributes& a, const Node* coordNode,
                          const std::vector<std::int32_t>& coordIndex, const std::vector<bool>& finite,
                          Surface& surface, WarningSink& warn)
{
    const Node& ifs = *instance.geometry;
    const glm::mat4& m = instance.matrix;
    const std::size_t n = surface.positions.size();
    const bool convex = ifs.getBool("convex", true);
    const bool flip = !ifs.getBool("ccw", true) != (glm::determinant(glm::mat3(m)) < 0.0f);

    forEachTriangle(coordIndex, surface.positions, finite, convex, flip, warn, fieldPos(ifs, "coordIndex"),
                    [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t) {
                        surface.triangles.push_back({{std::uint32_t(coordIndex[a]), std::uint32_t(coordIndex[b]),
                                                      std::uint32_t(coordIndex[c])}});
                    });
    for (const char* index : {"coordIndex", "normalIndex", "texCoordIndex", "colorIndex"})
        release(instance, &ifs, index);

    RenderMesh& r = surface.render;
    if (!a.texCoord && surface.hasTexture && n > 0)
        r.texCoords = defaultTexCoords(*coordNode->getFloats("point"));  // n > 0: the points are there
    release(instance, coordNode, "point");

    const std::vector<float>& givenNormals = *a.normal->getFloats("vector");
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
    r.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 nrm = normalMatrix * vec3At(givenNormals, i);
        const float len = glm::length(nrm);
        r.normals[i] = len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0, 0, 1);
    }
    release(instance, a.normal, "vector");

    r.positionOf.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        r.positionOf[i] = std::uint32_t(i);

    if (a.texCoord) {
        const std::vector<float>& tp = *a.texCoord->getFloats("point");
        r.texCoords.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            r.texCoords[i] = {tp[2 * i], tp[2 * i + 1]};
        release(instance, a.texCoord, "point");
    }
    if (!r.texCoords.empty() && instance.appearance)
        applyTextureTransform(instance.appearance->getNode("textureTransform").get(), r.texCoords);

    if (a.color) {
        const std::vector<float>& cf = *a.color->getFloats("color");
        r.colors.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            r.colors[i] = colorAt(cf, i);
        release(instance, a.color, "color");
    }
}

// Everything but the release of the parsed arrays.
Surface buildSurfaceOnly(const ShapeInstance& instance, Diagnostics& diagnostics)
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
    const std::vector<std::int32_t>& coordIndex = ifs.getInts("coordIndex") ? *ifs.getInts("coordIndex") : kNoInts;
    const std::optional<PerPointAttributes> perPoint = perPointAttributes(ifs, n, coordIndex);
    const std::size_t bound = triangleBound(coordIndex);
    RenderMesh& r = surface.render;

    // What is built below, reserved now, so that the pages of a big surface are faulted in on another core
    // while this one computes. Render vertices: about one per point or per texture coordinate.
    std::vector<std::array<std::uint32_t, 3>> cornerSlots;
    std::vector<std::uint32_t> faceOf;
    std::vector<std::uint32_t> head, next, renderNormal, renderUv, renderColor;
    PageWarmer warmer;
    {
        surface.triangles.reserve(bound);
        warmer.add(surface.triangles, bound);
        std::size_t renderVertices = n;
        const NodePtr texCoord = ifs.getNode("texCoord");
        const std::vector<float>* uvs = texCoord ? texCoord->getFloats("point") : nullptr;
        const bool textured = perPoint ? perPoint->texCoord != nullptr : uvs || surface.hasTexture;
        if (!perPoint) {
            renderVertices = std::max(renderVertices, uvs ? uvs->size() / 2 : 0);
            renderVertices += renderVertices / 64;
            cornerSlots.reserve(bound);
            faceOf.reserve(bound);
            head.reserve(n);
            r.triangles.reserve(bound);
            next.reserve(renderVertices);
            renderNormal.reserve(renderVertices);
            warmer.add(cornerSlots, bound);
            warmer.add(faceOf, bound);
            warmer.add(head, n);
            warmer.add(r.triangles, bound);
            warmer.add(next, renderVertices);
            warmer.add(renderNormal, renderVertices);
            if (textured) {
                renderUv.reserve(renderVertices);
                warmer.add(renderUv, renderVertices);
            }
        }
        r.positionOf.reserve(renderVertices);
        r.normals.reserve(renderVertices);
        warmer.add(r.positionOf, renderVertices);
        warmer.add(r.normals, renderVertices);
        if (textured) {
            r.texCoords.reserve(renderVertices);
            warmer.add(r.texCoords, renderVertices);
        }
        warmer.start();
    }

    surface.positions.resize(n);
    std::vector<bool> finite;  // empty while every point is finite
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = vec3At(points, i);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            if (finite.empty())
                finite.assign(n, true);
            finite[i] = false;
            warn.add(fieldPos(*coordNode, "point"),
                     "coordinate point " + std::to_string(i) + " is not a finite number; faces using it are skipped");
        }
        surface.positions[i] = glm::vec3(m * glm::vec4(p, 1.0f));
    }

    const SourcePos coordIndexPos = fieldPos(ifs, "coordIndex");
    const bool convex = ifs.getBool("convex", true);
    const bool flip = !ifs.getBool("ccw", true) != (glm::determinant(glm::mat3(m)) < 0.0f);

    if (perPoint) {
        buildPerPointSurface(instance, *perPoint, coordNode.get(), coordIndex, finite, surface, warn);
        return surface;
    }

    // The attributes given, as the checks below will find them (a node of the wrong type is not used).
    IndexCheck normalCheck, uvCheck, colorCheck;
    const auto given = [&](IndexCheck& check, const char* field, std::string_view type, const char* values,
                           std::size_t per, const char* indexField, bool perVertex) {
        const NodePtr node = ifs.getNode(field);
        const std::vector<float>* v = node && node->type == type ? node->getFloats(values) : nullptr;
        if (!v)
            return;
        check.index = ifs.getInts(indexField) ? ifs.getInts(indexField) : &kNoInts;
        check.perVertex = perVertex;
        check.count = v->size() / per;
    };
    given(normalCheck, "normal", "Normal", "vector", 3, "normalIndex", ifs.getBool("normalPerVertex", true));
    given(uvCheck, "texCoord", "TextureCoordinate", "point", 2, "texCoordIndex", true);
    given(colorCheck, "color", "Color", "color", 3, "colorIndex", ifs.getBool("colorPerVertex", true));
    IndexCheck* checks[3];
    std::size_t checking = 0;
    for (IndexCheck* check : {&normalCheck, &uvCheck, &colorCheck}) {
        check->skipWhenAllInRange(coordIndex, n);
        if (check->index)
            checks[checking++] = check;
    }

    // Triangles with, for each corner, its place k in coordIndex (the attribute indices are read at the same k).
    forEachTriangle(coordIndex, surface.positions, finite, convex, flip, warn, coordIndexPos,
                    [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t face) {
                        cornerSlots.push_back({a, b, c});
                        faceOf.push_back(face);
                        for (std::size_t i = 0; i < checking; ++i)
                            for (const std::uint32_t slot : {a, b, c})
                                checks[i]->corner(coordIndex, slot, face);
                    });

    surface.triangles.resize(cornerSlots.size());
    for (std::size_t t = 0; t < cornerSlots.size(); ++t)
        for (int c = 0; c < 3; ++c)
            surface.triangles[t].v[c] = std::uint32_t(coordIndex[cornerSlots[t][c]]);

    // Attributes are looked up per corner through the slot k of the corner in coordIndex; no per-corner array
    // is kept except the computed normals, so a 2M-triangle face does not allocate (and fault in) 100 MB of
    // temporaries.
    const std::size_t corners = cornerSlots.size() * 3;
    auto slotOf = [&](std::size_t c) { return cornerSlots[c / 3][c % 3]; };
    auto indexAt = [&](const std::vector<std::int32_t>& index, bool perVertex, std::size_t c) -> std::int64_t {
        const std::uint32_t slot = slotOf(c);
        if (perVertex)
            return index.empty() ? coordIndex[slot] : (slot < index.size() ? index[slot] : -1);
        const std::uint32_t f = faceOf[c / 3];
        return index.empty() ? std::int64_t(f) : (f < index.size() ? index[f] : -1);
    };
    auto sameAsCoordIndex = [&](const std::vector<std::int32_t>& index) {
        return index.empty() || index == coordIndex;
    };

    // Normals: given (an index per corner into `givenNormals`) or computed (a vector per corner).
    const std::vector<float>* givenNormals = nullptr;
    const std::vector<std::int32_t>* normalIndex = &kNoInts;
    bool normalPerVertex = true;
    if (NodePtr normalNode = typedNode(ifs, "normal", "Normal", diagnostics);
        normalNode && normalNode->getFloats("vector")) {
        givenNormals = normalNode->getFloats("vector");
        normalIndex = ifs.getInts("normalIndex") ? ifs.getInts("normalIndex") : &kNoInts;
        normalPerVertex = ifs.getBool("normalPerVertex", true);
        const auto bad = normalCheck.bad;
        if (bad) {
            warn.add(fieldPos(ifs, "normalIndex"), "normal index " + std::to_string(*bad) + " is out of range (" +
                                                       std::to_string(givenNormals->size() / 3) +
                                                       " normals); normals are computed instead");
            givenNormals = nullptr;
        }
    }
    std::vector<glm::vec3> cornerNormal;
    if (!givenNormals)
        cornerNormal =
            computeCornerNormals(surface.positions, surface.triangles, ifs.getFloat("creaseAngle", 0.0f), faceOf);
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
    auto givenNormal = [&](std::int64_t idx) {
        const glm::vec3 nrm = normalMatrix * vec3At(*givenNormals, std::size_t(idx));
        const float len = glm::length(nrm);
        return len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0, 0, 1);
    };

    std::vector<glm::vec2> uvTable;
    const std::vector<std::int32_t>* texIndex = &kNoInts;
    bool hasUv = false;
    const NodePtr texCoordNode = typedNode(ifs, "texCoord", "TextureCoordinate", diagnostics);
    if (texCoordNode && texCoordNode->getFloats("point")) {
        const std::vector<float>& tp = *texCoordNode->getFloats("point");
        uvTable.resize(tp.size() / 2);
        for (std::size_t i = 0; i < uvTable.size(); ++i)
            uvTable[i] = {tp[2 * i], tp[2 * i + 1]};
        texIndex = ifs.getInts("texCoordIndex") ? ifs.getInts("texCoordIndex") : &kNoInts;
        const auto bad = uvCheck.bad;
        hasUv = !bad;
        if (bad) {
            warn.add(fieldPos(ifs, "texCoordIndex"), "texture coordinate index " + std::to_string(*bad) +
                                                         " is out of range (" + std::to_string(uvTable.size()) +
                                                         " coordinates); texture coordinates are ignored");
            uvTable.clear();
        }
    } else if (surface.hasTexture && n > 0) {
        uvTable = defaultTexCoords(points);  // indexed like the points
        hasUv = true;
    }
    if (hasUv && instance.appearance)
        applyTextureTransform(instance.appearance->getNode("textureTransform").get(), uvTable);

    std::vector<glm::vec4> colorTable;
    const std::vector<std::int32_t>* colorIndex = &kNoInts;
    bool colorPerVertex = true;
    bool hasColor = false;
    if (NodePtr colorNode = typedNode(ifs, "color", "Color", diagnostics); colorNode && colorNode->getFloats("color")) {
        const std::vector<float>& cf = *colorNode->getFloats("color");
        colorTable.resize(cf.size() / 3);
        for (std::size_t i = 0; i < colorTable.size(); ++i)
            colorTable[i] = colorAt(cf, i);
        colorIndex = ifs.getInts("colorIndex") ? ifs.getInts("colorIndex") : &kNoInts;
        colorPerVertex = ifs.getBool("colorPerVertex", true);
        const auto bad = colorCheck.bad;
        hasColor = !bad;
        if (bad)
            warn.add(fieldPos(ifs, "colorIndex"), "color index " + std::to_string(*bad) + " is out of range (" +
                                                      std::to_string(colorTable.size()) +
                                                      " colors); colors are ignored");
    }

    // The common export: every attribute indexed like the points. Then render vertex i is point i.
    const bool identity = givenNormals && normalPerVertex && sameAsCoordIndex(*normalIndex) &&
                          givenNormals->size() / 3 >= n &&
                          (!hasUv || (sameAsCoordIndex(*texIndex) && uvTable.size() >= n)) &&
                          (!hasColor || (colorPerVertex && sameAsCoordIndex(*colorIndex) && colorTable.size() >= n));
    if (identity) {
        r.positionOf.resize(n);
        r.normals.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            r.positionOf[i] = std::uint32_t(i);
            r.normals[i] = givenNormal(std::int64_t(i));
        }
        if (hasUv)
            r.texCoords.assign(uvTable.begin(), uvTable.begin() + std::ptrdiff_t(n));
        if (hasColor)
            r.colors.assign(colorTable.begin(), colorTable.begin() + std::ptrdiff_t(n));
        std::vector<Triangle>().swap(r.triangles);  // reserved above: the surface's are used
        return surface;
    }

    // Otherwise corners of one point with equal attributes share one render vertex. The candidates of a point
    // are chained through `next`, so the search stays local and needs no hash map.
    head.assign(n, kNone);
    r.triangles.resize(cornerSlots.size());
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t pos = surface.triangles[c / 3].v[c % 3];
        // Given normals compare by index; computed ones by value (the first corner of the vertex holds it).
        const std::uint32_t nrm =
            givenNormals ? std::uint32_t(indexAt(*normalIndex, normalPerVertex, c)) : std::uint32_t(c);
        const std::uint32_t uv = hasUv ? std::uint32_t(indexAt(*texIndex, true, c)) : kNone;
        const std::uint32_t col = hasColor ? std::uint32_t(indexAt(*colorIndex, colorPerVertex, c)) : kNone;
        std::uint32_t found = kNone;
        for (std::uint32_t rv = head[pos]; rv != kNone; rv = next[rv]) {
            const bool sameNormal =
                givenNormals ? renderNormal[rv] == nrm : cornerNormal[renderNormal[rv]] == cornerNormal[c];
            if (sameNormal && (!hasUv || renderUv[rv] == uv) && (!hasColor || renderColor[rv] == col)) {
                found = rv;
                break;
            }
        }
        if (found == kNone) {
            found = std::uint32_t(r.positionOf.size());
            r.positionOf.push_back(pos);
            renderNormal.push_back(nrm);
            next.push_back(head[pos]);
            head[pos] = found;
            if (hasUv)
                renderUv.push_back(uv);
            if (hasColor)
                renderColor.push_back(col);
        }
        r.triangles[c / 3].v[c % 3] = found;
    }
    r.normals.resize(renderNormal.size());
    for (std::size_t i = 0; i < renderNormal.size(); ++i)
        r.normals[i] = givenNormals ? givenNormal(renderNormal[i]) : cornerNormal[renderNormal[i]];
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

}  // namespace

Surface buildSurface(const ShapeInstance& instance, Diagnostics& diagnostics)
{
    Surface surface = buildSurfaceOnly(instance, diagnostics);
    if (instance.releasable) {
        // Whatever the per-point path has not released yet, and everything after the general one.
        const Node& ifs = *instance.geometry;
        for (const char* index : {"coordIndex", "normalIndex", "texCoordIndex", "colorIndex"})
            release(instance, &ifs, index);
        for (const auto& [field, values] : {std::pair{"coord", "point"}, std::pair{"normal", "vector"},
                                            std::pair{"texCoord", "point"}, std::pair{"color", "color"}})
            release(instance, ifs.getNode(field).get(), values);
    }
    return surface;
}

}  // namespace fdp::vrml
