#pragma once

#include "scene.h"

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::vrml {

struct WriteOptions {
    bool gzip = false;   // gzip-compress the file (fdpedit and most VRML browsers read .wrl.gz)
    int gzipLevel = -1;  // zlib's level when gzip: -1 the default, 1 fastest (for very large files)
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

// What a writer above this layer adds to the text sceneToVrml() writes (motion/animated_vrml.h: the morph targets
// and the test sequence). Every member may be left empty.
struct WriteHooks {
    struct SurfaceHook {
        std::string coordinateDef;  // DEF name of the surface's Coordinate node (a ROUTE's target); empty: none
        bool dropNormals = false;   // no Normal node: a browser computes normals for the (moving) points
        float creaseAngle = 0.0f;   // written when the normals are dropped, so the computed ones are smooth
        // The points to write instead of the surface's positions (same count), e.g. a posed still; empty: none.
        std::span<const glm::vec3> positions;
    };
    std::function<SurfaceHook(std::size_t surface)> surface;
    // Text appended after the last Shape and decoration (interpolators, sensors, ROUTEs).
    std::function<void(std::string& out)> epilogue;
    // Comment lines (without '#') after the file's header line.
    std::vector<std::string> headerComments;
};

// sceneToVrml() with `hooks` applied.
std::string sceneToVrml(const Scene& scene, const std::string& outputPath, std::vector<std::string>* warnings,
                        const WriteHooks& hooks);

// Writes VRML text (of sceneToVrml()) to `path` atomically, gzip-compressed when options.gzip, as
// writeSceneFile() does. Never throws.
WriteResult writeVrmlText(const std::string& text, const std::string& path, const WriteOptions& options = {});

// The pieces of the text, for the same writers: `v` in the shortest decimal that reads back as the same float,
// and a list of points "      x y z,\n" per point.
void appendVrmlFloat(std::string& out, float v);
void appendVrmlPoints(std::string& out, std::span<const glm::vec3> points, std::string_view indent = "      ");

// Writes sceneToVrml() to `path` atomically: a temporary file beside it, then a rename, so a failed write
// leaves an existing file as it was. Never throws.
WriteResult writeSceneFile(const Scene& scene, const std::string& path, const WriteOptions& options = {});

// `name` made a valid VRML97 identifier (annex A: IdFirstChar, IdRestChar, not a keyword); empty gives
// "surface". Characters outside the allowed set become '_'.
std::string vrmlName(const std::string& name);

}  // namespace fdp::vrml
