#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdp::vrml {

// VRML97 Material, all fields (ISO/IEC 14772-1, 6.27); defaults as in the specification.
struct Material {
    glm::vec3 diffuseColor{0.8f, 0.8f, 0.8f};
    float ambientIntensity = 0.2f;
    glm::vec3 emissiveColor{0.0f};
    glm::vec3 specularColor{0.0f};
    float shininess = 0.2f;
    float transparency = 0.0f;
};

// A texture as the file names it. `path` is the first url that resolved to an existing local file (empty when
// none did); PixelTexture pixels are decoded into `pixels` (RGBA8, rows bottom to top as VRML stores them).
struct Texture {
    std::vector<std::string> urls;
    std::string path;
    bool repeatS = true;
    bool repeatT = true;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;

    bool isPixelTexture() const { return width > 0 && height > 0; }
};

struct Triangle {
    std::uint32_t v[3];
};

// What the renderer draws for one surface: vertices that carry one normal, texture coordinate and colour each.
// `positionOf[r]` is the surface vertex (index into Surface::positions) that render vertex r stands for, so a
// position split at a crease or a texture seam yields several render vertices.
struct RenderMesh {
    std::vector<std::uint32_t> positionOf;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texCoords;  // empty when the surface has no texture coordinates
    std::vector<glm::vec4> colors;     // empty when the geometry has no Color node
    // Indices into the render vertices, one triangle per Surface::triangles entry. Empty when render vertex i is
    // surface vertex i (positionOf[i] == i): the triangles are then the surface's, which a big scan does not
    // store twice. Read them through Surface::renderTriangles().
    std::vector<Triangle> triangles;
};

// One Shape instance that carries an IndexedFaceSet. Its vertices are the points of its Coordinate node in the
// file's order, one per point, never merged or split, transformed to world space: `surface.vertex` in a .fdp
// file means `positions[vertex]` of `surfaces[surface]`.
struct Surface {
    std::string name;
    std::vector<glm::vec3> positions;  // world space
    std::vector<Triangle> triangles;   // over `positions`, front faces counter-clockwise
    RenderMesh render;
    Material material;
    bool hasMaterial = false;  // false: the Shape had no Material (VRML97 draws it unlit white)
    Texture texture;
    bool hasTexture = false;
    bool solid = true;

    // The render mesh's triangles: its own list, or `triangles` when the render vertices are the surface's.
    const std::vector<Triangle>& renderTriangles() const
    {
        return render.triangles.empty() ? triangles : render.triangles;
    }
};

enum class DecorationKind { Lines, Points, Triangles };

// Geometry drawn for context but not numbered as a surface: IndexedLineSet, PointSet, and the primitives Box,
// Sphere, Cylinder and Cone. It never takes part in `surface.vertex` numbering.
struct Decoration {
    DecorationKind kind = DecorationKind::Triangles;
    std::string name;
    std::string nodeType;
    std::vector<glm::vec3> positions;    // world space
    std::vector<glm::vec3> normals;      // per position (Triangles only)
    std::vector<glm::vec4> colors;       // per position, may be empty
    std::vector<std::uint32_t> indices;  // pairs for Lines, triples for Triangles, empty for Points
    Material material;
    bool hasMaterial = false;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;

    void extend(const glm::vec3& p);
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

struct Scene {
    std::string sourcePath;
    // Every other file the model was read from (Inline files, as resolved, in the order first read); textures are
    // named by their surfaces. What live reload watches besides sourcePath.
    std::vector<std::string> inlineFiles;
    std::vector<Surface> surfaces;
    std::vector<Decoration> decorations;

    std::size_t vertexCount() const;
    std::size_t triangleCount() const;
    // Bounds of the surfaces (and of the decorations when `withDecorations`); empty for an empty scene.
    Bounds bounds(bool withDecorations = false) const;
};

}  // namespace fdp::vrml
