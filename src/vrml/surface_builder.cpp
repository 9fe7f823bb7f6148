#include "surface_builder.h"

#include "builder_support.h"
#include "face_triangles.h"
#include "index_check.h"
#include "normals.h"
#include "page_warmer.h"
#include "per_point_surface.h"
#include "texture_coordinates.h"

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
const std::vector<float> kNoFloats;
const std::vector<std::int32_t> kNoInts;

// What the steps of buildSurfaceOnly hand on to each other: the IndexedFaceSet's points and faces, then, on the
// general path, its triangles as places in coordIndex, the attribute tables the corners index and the render
// vertices being shared.
struct FaceSetBuild {
    FaceSetBuild(const ShapeInstance& instance, Surface& surface, Diagnostics& diagnostics)
        : instance(instance), ifs(*instance.geometry), surface(surface), diagnostics(diagnostics),
          warn(diagnostics, *instance.geometry)
    {}

    const ShapeInstance& instance;
    const Node& ifs;
    Surface& surface;
    Diagnostics& diagnostics;
    WarningSink warn;

    // The faces and points (readFaceSet, placePoints).
    NodePtr coordNode;
    const std::vector<float>* points = &kNoFloats;
    std::size_t n = 0;
    const std::vector<std::int32_t>* coordIndex = &kNoInts;
    std::optional<PerPointAttributes> perPoint;
    std::size_t bound = 0;
    std::vector<bool> finite;  // empty while every point is finite

    // The triangles: for each, the places of its corners in coordIndex (the attribute indices are read at the same
    // places) and its face; the attribute indices are checked as they are read.
    std::vector<std::array<std::uint32_t, 3>> cornerSlots;
    std::vector<std::uint32_t> faceOf;
    IndexCheck normalCheck, uvCheck, colorCheck;

    // Normals given (an index per corner into `givenNormals`) or computed (a vector per corner), texture
    // coordinates and colours as tables.
    const std::vector<float>* givenNormals = nullptr;
    const std::vector<std::int32_t>* normalIndex = &kNoInts;
    bool normalPerVertex = true;
    glm::mat3 normalMatrix{1.0f};
    std::vector<glm::vec3> cornerNormal;
    std::vector<glm::vec2> uvTable;
    const std::vector<std::int32_t>* texIndex = &kNoInts;
    bool hasUv = false;
    std::vector<glm::vec4> colorTable;
    const std::vector<std::int32_t>* colorIndex = &kNoInts;
    bool colorPerVertex = true;
    bool hasColor = false;

    // The render vertices of each point, chained from `head` through `next`, and what each one carries.
    std::vector<std::uint32_t> head, next, renderNormal, renderUv, renderColor;

    // Attributes are looked up per corner c (3 * triangle + corner) through the corner's place in coordIndex; no
    // per-corner array is kept except the computed normals, so a 2M-triangle face does not allocate (and fault
    // in) 100 MB of temporaries.
    std::int64_t indexAt(const std::vector<std::int32_t>& index, bool perVertex, std::size_t c) const
    {
        const std::uint32_t slot = cornerSlots[c / 3][c % 3];
        if (perVertex)
            return index.empty() ? (*coordIndex)[slot] : (slot < index.size() ? index[slot] : -1);
        const std::uint32_t f = faceOf[c / 3];
        return index.empty() ? std::int64_t(f) : (f < index.size() ? index[f] : -1);
    }
    bool sameAsCoordIndex(const std::vector<std::int32_t>& index) const
    {
        return index.empty() || index == *coordIndex;
    }
    glm::vec3 givenNormal(std::int64_t idx) const
    {
        const glm::vec3 nrm = normalMatrix * vec3At(*givenNormals, std::size_t(idx));
        const float len = glm::length(nrm);
        return len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0, 0, 1);
    }
};

// The surface's name, sidedness, material and texture.
void readShapeLook(const ShapeInstance& instance, Surface& surface, Diagnostics& diagnostics)
{
    const Node& ifs = *instance.geometry;
    surface.name = instance.name;
    surface.solid = ifs.getBool("solid", true);
    readAppearance(instance.appearance, ifs.file, surface.material, surface.hasMaterial, surface.texture,
                   surface.hasTexture, diagnostics);
}

// The Coordinate points and coordIndex, and whether the attributes are all indexed like the points.
void readFaceSet(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
    const bool wrongCoordType = ifs.getNode("coord") && ifs.getNode("coord")->type != "Coordinate";
    b.coordNode = typedNode(ifs, "coord", "Coordinate", b.diagnostics);
    const std::vector<float>* points = b.coordNode ? b.coordNode->getFloats("point") : nullptr;
    if (!points) {
        if (!wrongCoordType)
            b.warn.add(ifs.pos, "IndexedFaceSet has no Coordinate points; the surface is empty");
        points = &kNoFloats;
    }
    b.points = points;
    b.n = points->size() / 3;
    b.coordIndex = ifs.getInts("coordIndex") ? ifs.getInts("coordIndex") : &kNoInts;
    b.perPoint = perPointAttributes(ifs, b.n, *b.coordIndex);
    b.bound = triangleBound(*b.coordIndex);
}

// What is built below, reserved now, so that the pages of a big surface are faulted in on another core while
// this one computes. Render vertices: about one per point or per texture coordinate.
void reserveOutputs(FaceSetBuild& b, PageWarmer& warmer)
{
    Surface& surface = b.surface;
    RenderMesh& r = surface.render;
    const std::size_t n = b.n, bound = b.bound;
    surface.triangles.reserve(bound);
    warmer.add(surface.triangles, bound);
    std::size_t renderVertices = n;
    const NodePtr texCoord = b.ifs.getNode("texCoord");
    const std::vector<float>* uvs = texCoord ? texCoord->getFloats("point") : nullptr;
    const bool textured = b.perPoint ? b.perPoint->texCoord != nullptr : uvs || surface.hasTexture;
    if (!b.perPoint) {
        renderVertices = std::max(renderVertices, uvs ? uvs->size() / 2 : 0);
        renderVertices += renderVertices / 64;
        b.cornerSlots.reserve(bound);
        b.faceOf.reserve(bound);
        b.head.reserve(n);
        r.triangles.reserve(bound);
        b.next.reserve(renderVertices);
        b.renderNormal.reserve(renderVertices);
        warmer.add(b.cornerSlots, bound);
        warmer.add(b.faceOf, bound);
        warmer.add(b.head, n);
        warmer.add(r.triangles, bound);
        warmer.add(b.next, renderVertices);
        warmer.add(b.renderNormal, renderVertices);
        if (textured) {
            b.renderUv.reserve(renderVertices);
            warmer.add(b.renderUv, renderVertices);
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

// The points in world space; a point that is not finite is reported and marked, so its faces are skipped.
void placePoints(FaceSetBuild& b)
{
    const glm::mat4& m = b.instance.matrix;
    const std::size_t n = b.n;
    b.surface.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = vec3At(*b.points, i);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            if (b.finite.empty())
                b.finite.assign(n, true);
            b.finite[i] = false;
            b.warn.add(fieldPos(*b.coordNode, "point"),
                       "coordinate point " + std::to_string(i) + " is not a finite number; faces using it are skipped");
        }
        b.surface.positions[i] = glm::vec3(m * glm::vec4(p, 1.0f));
    }
}

// The checks of the attributes given, as the steps below will find them (a node of the wrong type is not used);
// those that cannot fail are switched off at once.
void startIndexChecks(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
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
    given(b.normalCheck, "normal", "Normal", "vector", 3, "normalIndex", ifs.getBool("normalPerVertex", true));
    given(b.uvCheck, "texCoord", "TextureCoordinate", "point", 2, "texCoordIndex", true);
    given(b.colorCheck, "color", "Color", "color", 3, "colorIndex", ifs.getBool("colorPerVertex", true));
    for (IndexCheck* check : {&b.normalCheck, &b.uvCheck, &b.colorCheck})
        check->skipWhenAllInRange(*b.coordIndex, b.n);
}

// The triangles of the faces, as places in coordIndex (cornerSlots, faceOf) and as points (surface.triangles).
void triangulateFaces(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
    const std::vector<std::int32_t>& coordIndex = *b.coordIndex;
    const bool convex = ifs.getBool("convex", true);
    const bool flip = !ifs.getBool("ccw", true) != (glm::determinant(glm::mat3(b.instance.matrix)) < 0.0f);
    IndexCheck* checks[3];
    std::size_t checking = 0;
    for (IndexCheck* check : {&b.normalCheck, &b.uvCheck, &b.colorCheck})
        if (check->index)
            checks[checking++] = check;
    forEachTriangle(coordIndex, b.surface.positions, b.finite, convex, flip, b.warn, fieldPos(ifs, "coordIndex"),
                    [&](std::uint32_t a, std::uint32_t bb, std::uint32_t c, std::uint32_t face) {
                        b.cornerSlots.push_back({a, bb, c});
                        b.faceOf.push_back(face);
                        for (std::size_t i = 0; i < checking; ++i)
                            for (const std::uint32_t slot : {a, bb, c})
                                checks[i]->corner(coordIndex, slot, face);
                    });
    std::vector<Triangle>& triangles = b.surface.triangles;
    triangles.resize(b.cornerSlots.size());
    for (std::size_t t = 0; t < b.cornerSlots.size(); ++t)
        for (int c = 0; c < 3; ++c)
            triangles[t].v[c] = std::uint32_t(coordIndex[b.cornerSlots[t][c]]);
}

// The given normals, unless an index is out of range; else normals computed with creaseAngle.
void readNormals(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
    if (NodePtr normalNode = typedNode(ifs, "normal", "Normal", b.diagnostics);
        normalNode && normalNode->getFloats("vector")) {
        b.givenNormals = normalNode->getFloats("vector");
        b.normalIndex = ifs.getInts("normalIndex") ? ifs.getInts("normalIndex") : &kNoInts;
        b.normalPerVertex = ifs.getBool("normalPerVertex", true);
        const auto bad = b.normalCheck.bad;
        if (bad) {
            b.warn.add(fieldPos(ifs, "normalIndex"), "normal index " + std::to_string(*bad) + " is out of range (" +
                                                         std::to_string(b.givenNormals->size() / 3) +
                                                         " normals); normals are computed instead");
            b.givenNormals = nullptr;
        }
    }
    if (!b.givenNormals)
        b.cornerNormal =
            computeCornerNormals(b.surface.positions, b.surface.triangles, ifs.getFloat("creaseAngle", 0.0f), b.faceOf);
    b.normalMatrix = glm::inverseTranspose(glm::mat3(b.instance.matrix));
}

// The given texture coordinates, unless an index is out of range; else, on a textured Shape, the default
// mapping, indexed like the points. The Appearance's TextureTransform applied.
void readTexCoords(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
    const NodePtr texCoordNode = typedNode(ifs, "texCoord", "TextureCoordinate", b.diagnostics);
    if (texCoordNode && texCoordNode->getFloats("point")) {
        const std::vector<float>& tp = *texCoordNode->getFloats("point");
        b.uvTable.resize(tp.size() / 2);
        for (std::size_t i = 0; i < b.uvTable.size(); ++i)
            b.uvTable[i] = {tp[2 * i], tp[2 * i + 1]};
        b.texIndex = ifs.getInts("texCoordIndex") ? ifs.getInts("texCoordIndex") : &kNoInts;
        const auto bad = b.uvCheck.bad;
        b.hasUv = !bad;
        if (bad) {
            b.warn.add(fieldPos(ifs, "texCoordIndex"), "texture coordinate index " + std::to_string(*bad) +
                                                           " is out of range (" + std::to_string(b.uvTable.size()) +
                                                           " coordinates); texture coordinates are ignored");
            b.uvTable.clear();
        }
    } else if (b.surface.hasTexture && b.n > 0) {
        b.uvTable = defaultTexCoords(*b.points);
        b.hasUv = true;
    }
    if (b.hasUv && b.instance.appearance)
        applyTextureTransform(b.instance.appearance->getNode("textureTransform").get(), b.uvTable);
}

// The given colours, unless an index is out of range.
void readColors(FaceSetBuild& b)
{
    const Node& ifs = b.ifs;
    NodePtr colorNode = typedNode(ifs, "color", "Color", b.diagnostics);
    if (!colorNode || !colorNode->getFloats("color"))
        return;
    const std::vector<float>& cf = *colorNode->getFloats("color");
    b.colorTable.resize(cf.size() / 3);
    for (std::size_t i = 0; i < b.colorTable.size(); ++i)
        b.colorTable[i] = colorAt(cf, i);
    b.colorIndex = ifs.getInts("colorIndex") ? ifs.getInts("colorIndex") : &kNoInts;
    b.colorPerVertex = ifs.getBool("colorPerVertex", true);
    const auto bad = b.colorCheck.bad;
    b.hasColor = !bad;
    if (bad)
        b.warn.add(fieldPos(ifs, "colorIndex"), "color index " + std::to_string(*bad) + " is out of range (" +
                                                    std::to_string(b.colorTable.size()) +
                                                    " colors); colors are ignored");
}

// The common export, found only now that the indices are checked: every attribute indexed like the points. Then
// render vertex i is point i, and the render mesh uses the surface's triangles. Returns false, doing nothing,
// otherwise.
bool usePointsAsRenderVertices(FaceSetBuild& b)
{
    const std::size_t n = b.n;
    const bool identity =
        b.givenNormals && b.normalPerVertex && b.sameAsCoordIndex(*b.normalIndex) && b.givenNormals->size() / 3 >= n &&
        (!b.hasUv || (b.sameAsCoordIndex(*b.texIndex) && b.uvTable.size() >= n)) &&
        (!b.hasColor || (b.colorPerVertex && b.sameAsCoordIndex(*b.colorIndex) && b.colorTable.size() >= n));
    if (!identity)
        return false;
    RenderMesh& r = b.surface.render;
    r.positionOf.resize(n);
    r.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        r.positionOf[i] = std::uint32_t(i);
        r.normals[i] = b.givenNormal(std::int64_t(i));
    }
    if (b.hasUv)
        r.texCoords.assign(b.uvTable.begin(), b.uvTable.begin() + std::ptrdiff_t(n));
    if (b.hasColor)
        r.colors.assign(b.colorTable.begin(), b.colorTable.begin() + std::ptrdiff_t(n));
    std::vector<Triangle>().swap(r.triangles);  // reserved: the surface's are used
    return true;
}

// Corners of one point with equal attributes share one render vertex. The candidates of a point are chained
// through `next`, so the search stays local and needs no hash map.
void shareRenderVertices(FaceSetBuild& b)
{
    RenderMesh& r = b.surface.render;
    b.head.assign(b.n, kNone);
    r.triangles.resize(b.cornerSlots.size());
    const std::size_t corners = b.cornerSlots.size() * 3;
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t pos = b.surface.triangles[c / 3].v[c % 3];
        // Given normals compare by index; computed ones by value (the first corner of the vertex holds it).
        const std::uint32_t nrm =
            b.givenNormals ? std::uint32_t(b.indexAt(*b.normalIndex, b.normalPerVertex, c)) : std::uint32_t(c);
        const std::uint32_t uv = b.hasUv ? std::uint32_t(b.indexAt(*b.texIndex, true, c)) : kNone;
        const std::uint32_t col = b.hasColor ? std::uint32_t(b.indexAt(*b.colorIndex, b.colorPerVertex, c)) : kNone;
        std::uint32_t found = kNone;
        for (std::uint32_t rv = b.head[pos]; rv != kNone; rv = b.next[rv]) {
            const bool sameNormal =
                b.givenNormals ? b.renderNormal[rv] == nrm : b.cornerNormal[b.renderNormal[rv]] == b.cornerNormal[c];
            if (sameNormal && (!b.hasUv || b.renderUv[rv] == uv) && (!b.hasColor || b.renderColor[rv] == col)) {
                found = rv;
                break;
            }
        }
        if (found == kNone) {
            found = std::uint32_t(r.positionOf.size());
            r.positionOf.push_back(pos);
            b.renderNormal.push_back(nrm);
            b.next.push_back(b.head[pos]);
            b.head[pos] = found;
            if (b.hasUv)
                b.renderUv.push_back(uv);
            if (b.hasColor)
                b.renderColor.push_back(col);
        }
        r.triangles[c / 3].v[c % 3] = found;
    }
}

// The normal, texture coordinate and colour of each shared render vertex, from the tables.
void fillRenderAttributes(FaceSetBuild& b)
{
    RenderMesh& r = b.surface.render;
    r.normals.resize(b.renderNormal.size());
    for (std::size_t i = 0; i < b.renderNormal.size(); ++i)
        r.normals[i] = b.givenNormals ? b.givenNormal(b.renderNormal[i]) : b.cornerNormal[b.renderNormal[i]];
    if (b.hasUv) {
        r.texCoords.resize(b.renderUv.size());
        for (std::size_t i = 0; i < b.renderUv.size(); ++i)
            r.texCoords[i] = b.uvTable[b.renderUv[i]];
    }
    if (b.hasColor) {
        r.colors.resize(b.renderColor.size());
        for (std::size_t i = 0; i < b.renderColor.size(); ++i)
            r.colors[i] = b.colorTable[b.renderColor[i]];
    }
}

// Everything but the release of the parsed arrays.
Surface buildSurfaceOnly(const ShapeInstance& instance, Diagnostics& diagnostics)
{
    Surface surface;
    readShapeLook(instance, surface, diagnostics);
    FaceSetBuild b(instance, surface, diagnostics);
    readFaceSet(b);
    PageWarmer warmer;  // declared after `b`, so it has finished before the tables it warms are freed
    reserveOutputs(b, warmer);
    placePoints(b);
    if (b.perPoint) {
        buildPerPointSurface(instance, *b.perPoint, b.coordNode.get(), *b.coordIndex, b.finite, surface, b.warn);
        return surface;
    }
    startIndexChecks(b);
    triangulateFaces(b);
    readNormals(b);
    readTexCoords(b);
    readColors(b);
    if (!usePointsAsRenderVertices(b)) {
        shareRenderVertices(b);
        fillRenderAttributes(b);
    }
    return surface;
}

}  // namespace

void releaseParsedNumbers(const ShapeInstance& instance, const Node* node, std::string_view field)
{
    if (!node || !instance.releasable || !instance.releasable->contains(node))
        return;
    // The flattener was handed the file to consume (flattenSceneConsuming), so the node is not const there.
    if (Field* f = const_cast<Node*>(node)->find(field)) {
        std::vector<float>().swap(f->value.floats);
        std::vector<std::int32_t>().swap(f->value.ints);
    }
}

Surface buildSurface(const ShapeInstance& instance, Diagnostics& diagnostics)
{
    Surface surface = buildSurfaceOnly(instance, diagnostics);
    if (instance.releasable) {
        // Whatever the per-point path has not released yet, and everything after the general one.
        const Node& ifs = *instance.geometry;
        for (const char* index : {"coordIndex", "normalIndex", "texCoordIndex", "colorIndex"})
            releaseParsedNumbers(instance, &ifs, index);
        for (const auto& [field, values] : {std::pair{"coord", "point"}, std::pair{"normal", "vector"},
                                            std::pair{"texCoord", "point"}, std::pair{"color", "color"}})
            releaseParsedNumbers(instance, ifs.getNode(field).get(), values);
    }
    return surface;
}

}  // namespace fdp::vrml
