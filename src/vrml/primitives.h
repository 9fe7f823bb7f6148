#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace fdp::vrml {

// A tessellated VRML97 primitive in its local coordinates, counter-clockwise front faces, with per-vertex
// normals and the texture coordinates the specification assigns (ISO/IEC 14772-1 6.4, 6.14, 6.17, 6.42).
struct PrimitiveMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices;  // triples
    // Set, and the mesh empty, when the named field's value is not a finite number or is larger than
    // kMaxPrimitiveSize: such a primitive would have infinite vertices (1e39 overflows a float) or bounds.
    const char* unusableField = nullptr;
};

// Far beyond any face model, small enough that vertices, normals and bounds stay finite.
constexpr float kMaxPrimitiveSize = 1e15f;

PrimitiveMesh makeBox(const glm::vec3& size);
PrimitiveMesh makeSphere(float radius, int slices = 32, int stacks = 16);
PrimitiveMesh makeCylinder(float radius, float height, bool side, bool top, bool bottom, int slices = 32);
PrimitiveMesh makeCone(float bottomRadius, float height, bool side, bool bottom, int slices = 32);

}  // namespace fdp::vrml
