#pragma once

#include "diagnostic.h"
#include "loader.h"
#include "node.h"
#include "scene.h"

#include <glm/mat4x4.hpp>

#include <functional>
#include <memory>
#include <string>

namespace fdp::vrml {

// Reads the file an Inline names; returns null (with its diagnostics appended) when it cannot be read.
using FileParser = std::function<std::shared_ptr<ParsedFile>(const std::string& path, Diagnostics& diagnostics)>;

// The matrix of a Transform node: T * C * R * SR * S * -SR * -C (ISO/IEC 14772-1, 6.52).
glm::mat4 transformMatrix(const Node& transform);

// Walks the scene graph from its roots in depth-first order, applies Transform, Switch, LOD and Inline, and
// builds one Surface per Shape instance that carries an IndexedFaceSet (decorations for the other geometry).
// Refuses, with an error, a graph that DEF/USE or Inline would expand past `options.limits`. Returns false
// exactly when an error was appended.
bool flattenScene(const ParsedFile& file, const LoadOptions& options, const FileParser& parseInline, Scene& out,
                  Diagnostics& diagnostics);

// The same for a file that the caller drops afterwards (as loadFile does): the parsed arrays of every geometry
// node and attribute node that only one Shape instance reads (points, normals, texture coordinates, colours and
// their indices) are emptied while its surface is built, so that the surfaces reuse their memory instead of
// adding to it. Nodes that DEF/USE or Inline share between instances keep theirs. Inline files are consumed too.
bool flattenSceneConsuming(ParsedFile& file, const LoadOptions& options, const FileParser& parseInline, Scene& out,
                           Diagnostics& diagnostics);

}  // namespace fdp::vrml
