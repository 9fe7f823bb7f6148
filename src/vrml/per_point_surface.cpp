#include "per_point_surface.h"

#include "face_triangles.h"
#include "texture_coordinates.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>
#include <string_view>

namespace fdp::vrml {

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
        releaseParsedNumbers(instance, &ifs, index);

    RenderMesh& r = surface.render;
    if (!a.texCoord && surface.hasTexture && n > 0)
        r.texCoords = defaultTexCoords(*coordNode->getFloats("point"));  // n > 0: the points are there
    releaseParsedNumbers(instance, coordNode, "point");

    const std::vector<float>& givenNormals = *a.normal->getFloats("vector");
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(m));
    r.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 nrm = normalMatrix * vec3At(givenNormals, i);
        const float len = glm::length(nrm);
        r.normals[i] = len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0, 0, 1);
    }
    releaseParsedNumbers(instance, a.normal, "vector");

    r.positionOf.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        r.positionOf[i] = std::uint32_t(i);

    if (a.texCoord) {
        const std::vector<float>& tp = *a.texCoord->getFloats("point");
        r.texCoords.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            r.texCoords[i] = {tp[2 * i], tp[2 * i + 1]};
        releaseParsedNumbers(instance, a.texCoord, "point");
    }
    if (!r.texCoords.empty() && instance.appearance)
        applyTextureTransform(instance.appearance->getNode("textureTransform").get(), r.texCoords);

    if (a.color) {
        const std::vector<float>& cf = *a.color->getFloats("color");
        r.colors.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            r.colors[i] = colorAt(cf, i);
        releaseParsedNumbers(instance, a.color, "color");
    }
}

}  // namespace fdp::vrml
