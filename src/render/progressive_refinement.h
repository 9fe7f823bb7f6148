#pragma once

// The progressive frame at rest (RenderSettings::progressive): a heavy textured or solid layer is drawn into the
// scene layer cache in slices of `sliceTriangles` triangles, as many a frame as `milliseconds` allow; meanwhile
// frames show the preview, the single-sampled coarse layer of the same view (kept from the last moving frame, or
// drawn first), with the markers over it. Private to src/render/.
#include "draw_window.h"
#include "render_target.h"
#include "scene_layer_cache.h"

#include <cstddef>
#include <functional>

namespace fdp::render {

class ProgressiveRefinement {
public:
    ProgressiveRefinement(std::size_t sliceTriangles, double milliseconds)
        : m_slice(sliceTriangles), m_milliseconds(milliseconds)
    {}

    // The slices (see Renderer::setRefineBudget); drops a layer being built.
    void setBudget(std::size_t sliceTriangles, double milliseconds);
    // A layer of this many triangles is drawn in slices (more than one slice's worth, and slicing is on).
    bool slices(std::size_t triangles) const { return m_slice > 0 && triangles > m_slice; }

    // A layer is being built, or was just completed and is not shown yet.
    bool refining() const { return m_refining; }
    void stop() { m_refining = false; }
    // Builds the layer of `key` from here on, from its first slice unless it is the one being built already
    // (the cache then loses the layer it held).
    void start(const SceneKey& key, SceneLayerCache& cache);
    // Draws slices of the layer, with `drawLayer` into the bound target, until the frame's time is spent, waiting
    // for each to know (glFinish). Returns true when the layer is complete.
    bool drawSlices(const GladGLContext& gl, const std::function<void(DrawWindow&)>& drawLayer);

    // The preview's target of the draw target's size, single-sampled, made on first use (false when it cannot
    // be made). Leaves `draw` bound when it makes it.
    bool ensurePreview(const GladGLContext& gl, const RenderTarget& draw);
    bool hasPreviewOf(const SceneKey& key) const { return m_previewValid && key == m_previewKey; }
    const RenderTarget& preview() const { return m_preview; }
    // The preview target now holds the layer of `key`. Its depth is not in the resolve target yet.
    void previewKept(const SceneKey& key);
    // The resolve target holds the preview's depth, from an earlier frame: the markers need it resolved no more.
    bool previewDepthResolved() const { return m_previewDepthResolved; }
    // The frame's depth was resolved, the preview's when `preview`.
    void depthResolved(bool preview) { m_previewDepthResolved = preview; }

    // Forgets the preview and any layer being built (a new scene, targets made again).
    void reset() { m_previewValid = m_previewDepthResolved = m_refining = false; }
    void destroy(const GladGLContext& gl);

private:
    RenderTarget m_preview;
    bool m_previewValid = false;
    SceneKey m_previewKey;
    bool m_previewDepthResolved = false;
    bool m_refining = false;
    SceneKey m_refineKey;
    std::size_t m_refined = 0;  // primitives of the layer drawn into the cache so far
    std::size_t m_slice;
    double m_milliseconds;
};

}  // namespace fdp::render
