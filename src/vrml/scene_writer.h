#pragma once

#include "scene.h"

#include <string>
#include <vector>

namespace fdp::vrml {

struct WriteOptions {
    bool gzip = false;  // gzip-compress the file (fdpedit and most VRML browsers read .wrl.gz)
};

struct WriteResult {
    bool ok = false;
    std::string error;                  // why nothing was written; empty when ok
    std::vector<std::string> warnings;  // what the file does not carry (see docs/model-formats.md)
};

// The VRML97 text of `scene`, written so that loadFile() of it gives back the same surfaces: in order, one
// Shape per surface with DEF name vrmlName(surface.name), world-space Coordinate points in numbering order
// (float values round-trip exactly), the triangles, per-corner normals, texture coordinates and colours, the
// Material and the texture. ImageTexture urls are made relative to `outputPath`'s folder when the texture file
// is known. Line and point decorations are written as IndexedLineSet and PointSet; primitive decorations
// (Box, Sphere, Cylinder, Cone) are dropped with a warning added to `warnings`.
std::string sceneToVrml(const Scene& scene, const std::string& outputPath, std::vector<std::string>* warnings);

// Writes sceneToVrml() to `path` atomically: a temporary file beside it, then a rename, so a failed write
// leaves an existing file as it was. Never throws.
WriteResult writeSceneFile(const Scene& scene, const std::string& path, const WriteOptions& options = {});

// `name` made a valid VRML97 identifier (annex A: IdFirstChar, IdRestChar, not a keyword); empty gives
// "surface". Characters outside the allowed set become '_'.
std::string vrmlName(const std::string& name);

}  // namespace fdp::vrml
