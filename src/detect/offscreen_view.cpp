#include "offscreen_view.h"

#include "render/osmesa_context.h"
#include "vrml/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include <cmath>

namespace fdp::detect {

std::unique_ptr<OffscreenView> OffscreenView::create(const vrml::Scene& scene,
                                                     std::span<const image::TextureImage> textures, int size,
                                                     std::string* error)
{
    std::unique_ptr<OffscreenView> view(new OffscreenView());
    view->m_size = size;
    view->m_context = render::OsMesaContext::create(size, size, error);
    if (!view->m_context)
        return nullptr;
    view->m_renderer = render::Renderer::create(render::OsMesaContext::procAddress(), error);
    if (!view->m_renderer)
        return nullptr;
    view->m_renderer->setScene(&scene, textures);
    return view;
}

OffscreenView::~OffscreenView()
{
    if (m_renderer && m_context && m_context->makeCurrent())
        m_renderer->releaseGL();
}

bool OffscreenView::draw(const render::Camera& camera, render::RenderMode mode)
{
    if (!m_context->makeCurrent())
        return false;
    m_camera = camera;
    render::RenderSettings settings;
    settings.mode = mode;
    settings.showDecorations = false;
    // A plain mid-grey backdrop: the detector sees the face's outline against it in clay and textured renders.
    settings.backgroundTop = settings.backgroundBottom = glm::vec3(0.35f);
    m_renderer->render(camera, viewport(), settings, {});
    m_rgba = m_renderer->readPixels(viewport());
    m_depth = m_renderer->readDepthImage(viewport());
    return !m_rgba.empty() && !m_depth.empty();
}

GreyImage OffscreenView::grey() const
{
    GreyImage g;
    g.width = g.height = m_size;
    g.pixels.resize(std::size_t(m_size) * std::size_t(m_size));
    for (std::size_t i = 0; i < g.pixels.size() && 4 * i + 2 < m_rgba.size(); ++i)
        g.pixels[i] = std::uint8_t((299 * m_rgba[4 * i] + 587 * m_rgba[4 * i + 1] + 114 * m_rgba[4 * i + 2]) / 1000);
    return g;
}

float OffscreenView::coverage() const
{
    std::size_t covered = 0;
    for (float d : m_depth)
        covered += d < 1.0f;
    return m_depth.empty() ? 0.0f : float(covered) / float(m_depth.size());
}

std::optional<glm::vec3> OffscreenView::surfacePoint(glm::vec2 pixel, int searchRadius) const
{
    if (m_depth.empty())
        return std::nullopt;
    const int cx = int(std::floor(pixel.x)), cy = int(std::floor(pixel.y));
    int bestX = -1, bestY = -1, bestD2 = 1 << 30;
    for (int dy = -searchRadius; dy <= searchRadius; ++dy)
        for (int dx = -searchRadius; dx <= searchRadius; ++dx) {
            const int x = cx + dx, y = cy + dy;
            if (x < 0 || y < 0 || x >= m_size || y >= m_size || dx * dx + dy * dy >= bestD2)
                continue;
            if (m_depth[std::size_t(y) * std::size_t(m_size) + std::size_t(x)] < 1.0f) {
                bestX = x;
                bestY = y;
                bestD2 = dx * dx + dy * dy;
            }
        }
    if (bestX < 0)
        return std::nullopt;
    const float depth = m_depth[std::size_t(bestY) * std::size_t(m_size) + std::size_t(bestX)];
    // The sub-pixel position is kept when the pixel itself is covered.
    const glm::vec2 at = bestD2 == 0 ? pixel : glm::vec2(float(bestX) + 0.5f, float(bestY) + 0.5f);
    // screenMatrix maps world to (x w, y w, depth w, w): its inverse takes (x, y, depth, 1) back, up to w. In
    // double: the depth's precision matters at the far side of the depth range.
    const glm::dmat4 toWindow(m_camera.screenMatrix(viewport()));
    const glm::dvec4 world = glm::inverse(toWindow) * glm::dvec4(at.x, at.y, depth, 1.0);
    if (std::abs(world.w) < 1e-300)
        return std::nullopt;
    return glm::vec3(glm::dvec3(world) / world.w);
}

}  // namespace fdp::detect
