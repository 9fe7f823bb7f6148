#pragma once

#include "appearance.h"
#include "diagnostic.h"
#include "node.h"
#include "scene.h"

#include <glm/mat4x4.hpp>

#include <string>
#include <unordered_set>

namespace fdp::vrml {

// What a Shape contributes once placed in the world: its geometry node, its Appearance and the accumulated
// transform, with the name the surface will carry.
struct ShapeInstance {
    const Node* shape = nullptr;
    const Node* geometry = nullptr;
    const Node* appearance = nullptr;
    glm::mat4 matrix{1.0f};
    std::string name;
    // Nodes whose parsed arrays no other instance reads, in a file that is dropped after flattening
    // (flattenSceneConsuming): buildSurface empties them once it has read them, so the arrays it builds next
    // reuse their memory. Null: every node is kept as it is.
    const std::unordered_set<const Node*>* releasable = nullptr;
};

// Builds the surface of a Shape whose geometry is an IndexedFaceSet (ISO/IEC 14772-1, 6.23): world-space
// positions one per Coordinate point, triangles (faces with a bad index are skipped with a warning), normals
// (given, or computed with creaseAngle), texture coordinates (given, or the default box mapping when the
// Shape is textured), colours, material and texture. Never fails: problems become warnings.
Surface buildSurface(const ShapeInstance& instance, Diagnostics& diagnostics);

// Builds the display-only geometry of IndexedLineSet, PointSet, Box, Sphere, Cylinder and Cone. Returns false
// (and adds nothing) for other geometry types.
bool buildDecoration(const ShapeInstance& instance, Decoration& out, Diagnostics& diagnostics);

}  // namespace fdp::vrml
