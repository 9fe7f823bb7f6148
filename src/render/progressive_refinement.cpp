#include "progressive_refinement.h"

#include <chrono>

namespace fdp::render {

void ProgressiveRefinement::setBudget(std::size_t sliceTriangles, double milliseconds)
{
    m_slice = sliceTriangles;
    m_milliseconds = milliseconds;
    m_refining = false;
}

void ProgressiveRefinement::start(const SceneKey& key, SceneLayerCache& cache)
{
    if (m_refining && key == m_refineKey)
        return;
    m_refining = true;
    m_refineKey = key;
    m_refined = 0;
    cache.invalidate();
}

bool ProgressiveRefinement::drawSlices(const GladGLContext& gl, const std::function<void(DrawWindow&)>& drawLayer)
{
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        DrawWindow window(m_refined, m_refined + m_slice);
        drawLayer(window);
        m_refined = window.end();
        if (window.finishesLayer())
            return true;
        if (m_milliseconds <= 0.0)
            return false;
        gl.Finish();
        if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >=
            m_milliseconds)
            return false;
    }
}

bool ProgressiveRefinement::ensurePreview(const GladGLContext& gl, const RenderTarget& draw)
{
    return m_preview.ensureSizedAs(gl, draw, 0);
}

void ProgressiveRefinement::previewKept(const SceneKey& key)
{
    m_previewKey = key;
    m_previewValid = true;
    m_previewDepthResolved = false;
}

void ProgressiveRefinement::destroy(const GladGLContext& gl)
{
    m_preview.destroy(gl);
    reset();
}

}  // namespace fdp::render
