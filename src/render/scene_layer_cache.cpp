#include "scene_layer_cache.h"

#include <utility>

namespace fdp::render {

SceneKey SceneKey::of(const glm::mat4& view, const glm::mat4& projection, const Viewport& viewport,
                      const RenderSettings& settings, std::uint64_t sceneGeneration)
{
    return {view,
            projection,
            viewport.width,
            viewport.height,
            viewport.devicePixelRatio,
            settings.mode,
            settings.backgroundTop,
            settings.backgroundBottom,
            settings.isolatedSurface,
            settings.hiddenSurfaces,
            settings.showDecorations,
            settings.clipPlane,
            settings.wireColor,
            sceneGeneration};
}

bool SceneLayerCache::ensure(const GladGLContext& gl, const RenderTarget& draw, int samples)
{
    return m_target.ensureSizedAs(gl, draw, samples);
}

void SceneLayerCache::destroy(const GladGLContext& gl)
{
    m_target.destroy(gl);
    m_valid = false;
}

void SceneLayerCache::store(SceneKey key)
{
    m_key = std::move(key);
    m_valid = true;
}

}  // namespace fdp::render
