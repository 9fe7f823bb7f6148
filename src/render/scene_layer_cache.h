#pragma once

// The scene layer of the last frame (background and meshes, before the markers), kept for heavy scenes: while the
// camera, the settings that change the meshes and the scene stay the same, a frame only copies it back and draws
// the markers, so a pulsing point or the hover ring cost no mesh draw. Private to src/render/.
#include "camera.h"
#include "render_settings.h"
#include "render_target.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace fdp::render {

// Everything a scene layer's pixels depend on: two layers of equal keys are the same picture.
struct SceneKey {
    glm::mat4 view{1.0f}, projection{1.0f};
    int width = 0, height = 0;
    float devicePixelRatio = 1.0f;
    RenderMode mode = RenderMode::Textured;
    glm::vec3 backgroundTop{0.0f}, backgroundBottom{0.0f};
    int isolatedSurface = -1;
    std::vector<bool> hiddenSurfaces;
    bool showDecorations = true;
    glm::vec4 clipPlane{0.0f};
    glm::vec3 wireColor{0.0f};
    std::uint64_t sceneGeneration = 0;  // the renderer's count of setScene and pose calls
    bool operator==(const SceneKey&) const = default;

    static SceneKey of(const glm::mat4& view, const glm::mat4& projection, const Viewport& viewport,
                       const RenderSettings& settings, std::uint64_t sceneGeneration);
};

// The kept layer, in a target of the draw target's size and sample count (so a frame copies into and out of it
// with one blit). It is invalid until a whole layer was stored, and again after invalidate(): when a frame draws
// its layer some other way (moving, single-sampled), the scene or the cache threshold changes, or the targets
// are made again at another size.
class SceneLayerCache {
public:
    // The target, made on first use (false when it cannot be made). Leaves `draw` bound when it makes it.
    bool ensure(const GladGLContext& gl, const RenderTarget& draw, int samples);
    void destroy(const GladGLContext& gl);

    // The kept layer is the one of `key`: the frame can copy it back instead of drawing it.
    bool holds(const SceneKey& key) const { return m_valid && key == m_key; }
    // The target now holds the whole layer of `key`.
    void store(SceneKey key);
    void invalidate() { m_valid = false; }

    const RenderTarget& target() const { return m_target; }

private:
    RenderTarget m_target;
    SceneKey m_key;
    bool m_valid = false;
};

}  // namespace fdp::render
