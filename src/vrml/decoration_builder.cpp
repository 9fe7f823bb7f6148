#include "surface_builder.h"

#include "builder_support.h"
#include "primitives.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <utility>

namespace fdp::vrml {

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
        if (mesh.unusableField) {
            diagnostics.push_back({Severity::Warning, g.file, fieldPos(g, mesh.unusableField),
                                   "'" + std::string(mesh.unusableField) + "' of " + g.type +
                                       " is not a finite number or is too large; the " + g.type + " is skipped"});
            return;
        }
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
