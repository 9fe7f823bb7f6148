#pragma once

// Inside motion/gltf_export.cpp and its parts (gltf_buffers.cpp, gltf_materials.cpp, gltf_animation.cpp): the
// glTF document being built, its one binary buffer and the containers. Not for other callers.

#include "export_plan.h"
#include "vrml/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace fdp::motion::gltf {

inline constexpr int kArrayBuffer = 34962;         // bufferView.target of vertex attributes
inline constexpr int kElementArrayBuffer = 34963;  // of indices
inline constexpr int kNoTarget = 0;                // images and animation data

class Document {
public:
    Document();

    nlohmann::json json;
    std::vector<std::uint8_t> bin;  // buffer 0; every bufferView starts at a multiple of 4

    // A bufferView over `bytes` appended to the buffer (padded to 4 first); `target` 0 writes no target.
    int bufferView(std::span<const std::uint8_t> bytes, int target);
    // Accessors, each over its own tightly packed bufferView (so no byteStride is needed). `minMax` writes the
    // component-wise min and max, which POSITION and animation inputs require.
    int vec3Accessor(std::span<const glm::vec3> values, int target, bool minMax);
    int vec2Accessor(std::span<const glm::vec2> values, int target);
    int vec4Accessor(std::span<const glm::vec4> values, int target);
    int floatAccessor(std::span<const float> values, bool minMax);
    int indexAccessor(std::span<const std::uint32_t> indices);

    // Appends `item` to the top-level array `name` and returns its index.
    int add(const char* name, nlohmann::json item);
};

// The .glb container (header, JSON chunk padded with blanks, BIN chunk padded with zeros) or the .gltf text with
// the buffer as a data: URI.
std::vector<std::uint8_t> glb(const Document& document);
std::vector<std::uint8_t> gltfText(const Document& document);

// The material of `surface` (and its texture, embedded), or -1 for none. `images` caches embedded images by
// texture file so two surfaces with one texture embed it once.
int addMaterial(Document& document, const vrml::Surface& surface, std::map<std::string, int>& images,
                std::vector<std::string>& warnings);

// One surface's targets in the mesh: the exported FAPs (indices into the plan) in target order.
struct AnimatedNode {
    int node = 0;
    std::vector<std::size_t> faps;
};
// The test sequence as animation "Play" of the nodes' weights; returns false (adding nothing) when there is
// nothing to animate.
bool addAnimation(Document& document, const ExportPlan& plan, const CleanSequence& sequence,
                  std::span<const AnimatedNode> nodes);

}  // namespace fdp::motion::gltf
