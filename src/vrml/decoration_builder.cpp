#include "surface_builder.h"

#include "builder_support.h"
#include "primitives.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <optional>
#include <utility>

namespace fdp::vrml {

namespace {

// The mesh of a Box, Sphere, Cylinder or Cone as its fields give it; nothing for other types.
std::optional<PrimitiveMesh> primitiveMesh(const Node& g)
{
    if (g.type == "Box") {
        const std::vector<float>* s = g.getFloats("size");
        return makeBox(s && s->size() == 3 ? glm::vec3((*s)[0], (*s)[1], (*s)[2]) : glm::vec3(2.0f));
    }
    if (g.type == "Sphere")
        return makeSphere(g.getFloat("radius", 1.0f));
    if (g.type == "Cylinder")
        return makeCylinder(g.getFloat("radius", 1.0f), g.getFloat("height", 2.0f), g.getBool("side", true),
                            g.getBool("top", true), g.getBool("bottom", true));
    if (g.type == "Cone")
        return makeCone(g.getFloat("bottomRadius", 1.0f), g.getFloat("height", 2.0f), g.getBool("side", true),
                        g.getBool("bottom", true));
    return std::nullopt;
}

// A primitive's triangles placed in the world (wound again under a mirroring transform); a primitive whose
// size is unusable is reported and left empty.
void placeMesh(const ShapeInstance& instance, const PrimitiveMesh& mesh, Decoration& out, Diagnostics& diagnostics)
{
    const Node& g = *instance.geometry;
    const glm::mat4& m = instance.matrix;
    out.kind = DecorationKind::Triangles;
    if (mesh.unusableField) {
        diagnostics.push_back({Severity::Warning, g.file, fieldPos(g, mesh.unusableField),
                               "'" + std::string(mesh.unusableField) + "' of " + g.type +
                                   " is not a finite number or is too large; the " + g.type + " is skipped"});
        return;
    }
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
    out.positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions)
        out.positions.push_back(glm::vec3(m * glm::vec4(p, 1.0f)));
    for (const glm::vec3& nrm : mesh.normals)
        out.normals.push_back(glm::normalize(normalMatrix * nrm));
    out.indices = mesh.indices;
    if (glm::determinant(glm::mat3(m)) < 0.0f)
        for (std::size_t i = 0; i + 2 < out.indices.size(); i += 3)
            std::swap(out.indices[i + 1], out.indices[i + 2]);
}

// The Coordinate points of a PointSet or IndexedLineSet in the world, with their colours when there is one per
// point; returns how many points there are.
std::size_t readPoints(const ShapeInstance& instance, Decoration& out)
{
    const Node& geometry = *instance.geometry;
    const glm::mat4& m = instance.matrix;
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
}

// The segments of an IndexedLineSet's polylines, of its `count` points; a segment with an index out of range is
// reported and skipped.
void readSegments(const Node& g, std::size_t count, Decoration& out, Diagnostics& diagnostics)
{
    const std::vector<std::int32_t>* index = g.getInts("coordIndex");
    WarningSink warn(diagnostics, g);
    if (!index)
        return;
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
}

}  // namespace

bool buildDecoration(const ShapeInstance& instance, Decoration& out, Diagnostics& diagnostics)
{
    const Node& g = *instance.geometry;
    out = Decoration{};
    out.name = instance.name;
    out.nodeType = g.type;
    Texture unusedTexture;
    bool unusedHasTexture = false;
    readAppearance(instance.appearance, g.file, out.material, out.hasMaterial, unusedTexture, unusedHasTexture,
                   diagnostics);
    if (const std::optional<PrimitiveMesh> mesh = primitiveMesh(g)) {
        placeMesh(instance, *mesh, out, diagnostics);
    } else if (g.type == "PointSet") {
        out.kind = DecorationKind::Points;
        readPoints(instance, out);
    } else if (g.type == "IndexedLineSet") {
        out.kind = DecorationKind::Lines;
        const std::size_t count = readPoints(instance, out);
        readSegments(g, count, out, diagnostics);
    } else {
        return false;
    }
    return true;
}

}  // namespace fdp::vrml
