#pragma once

#include "vrml/loader.h"

#include <string>

namespace fdp::import {

// Reads OBJ, PLY, STL, glTF 2.0, FBX, COLLADA (and whatever else Debian's Assimp reads) into surfaces: one per
// triangle mesh instance, in depth-first node order, world transforms applied, numbered as
// mesh_numbering.h says; line and point meshes become decorations. Materials, the diffuse texture (a file
// resolved beside the model, or an embedded PNG or raw image decoded into pixels) and normals (generated
// smooth when the file has none). Returns an Error diagnostic for files Assimp cannot read, for non-finite
// coordinates, and when options.limits are exceeded; `cancelled` when options.progress returned false.
vrml::LoadResult loadWithAssimp(const std::string& path, const vrml::LoadOptions& options);

}  // namespace fdp::import
