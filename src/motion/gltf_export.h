#pragma once

// The face written as glTF 2.0 with its MPEG-4 motion (issue 18, fdptool clone -o OUT.glb|OUT.gltf), for Blender,
// three.js and other web viewers:
// - one mesh (one triangle primitive) and one node per surface, in surface order, named after it: POSITION,
//   NORMAL, TEXCOORD_0 (v flipped: glTF's origin is the image's top) and COLOR_0 where the surface has them, and
//   32-bit indices; vertices are the surface's render vertices (split at texture seams and creases);
// - a material from the VRML Material (baseColorFactor from diffuseColor and transparency, emissiveFactor,
//   metallic 0, doubleSided for solid FALSE) and the texture embedded: PNG and JPEG files as they are, SGI and
//   PixelTexture images encoded as PNG (image/png_io.h);
// - one morph target per exported FAP that moves the surface: POSITION (and NORMAL) displacements at the FAP's
//   full value (fap_table.h), so weight = FAP value / full value; their names (the FAPs' standard names,
//   "open_jaw") in mesh.extras.targetNames, which Blender and three.js read, the FAP numbers and full values in
//   mesh.extras.fapNumbers and .fapFullValues; mesh.weights all 0;
// - the test sequence as one animation ("Play") of every moving node's weights, LINEAR, sampled at every keyframe
//   and 30 times a second between them from expressions.h poseAt (the editor's smoothstep between keyframes).
// A posed still (writePosedGltf) has no targets and no animation: the posed positions and normals recomputed
// for them. Binary (.glb: one BIN chunk) or text (.gltf: the buffer as a base64 data: URI). Plain C++20, no Qt.

#include "export_plan.h"
#include "motion_set.h"
#include "vrml/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fdp::motion {

struct GltfOptions {
    std::vector<int> faps;  // the FAPs written as morph targets and animated; empty: every target of the motion
    Sequence sequence;      // empty: no animation
    bool binary = true;     // .glb; false: .gltf with the buffer embedded as base64
};

// The file's bytes. `result` (when given) receives the counts and warnings (ok and error are left alone).
std::vector<std::uint8_t> animatedGltf(const vrml::Scene& scene, const MotionSet& motion, const GltfOptions& options,
                                       ExportResult* result = nullptr);
std::vector<std::uint8_t> posedGltf(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose, bool binary,
                                    ExportResult* result = nullptr);

// Write the above to `path` atomically (sys::writeFileAtomically); binary unless `path` ends in ".gltf". Never
// throws; on failure an existing file is left as it was.
ExportResult writeAnimatedGltf(const vrml::Scene& scene, const MotionSet& motion, const std::string& path,
                               GltfOptions options);
ExportResult writePosedGltf(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                            const std::string& path);

}  // namespace fdp::motion
