#pragma once

// A model drawn off-screen (OSMesa) by the project's renderer, for detection: the picture, and the world point
// under any of its pixels from the depth buffer. Create it on the thread that will use it. No Qt.

#include "detect/landmark_model.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/renderer.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fdp::render {
class OsMesaContext;
}
namespace fdp::vrml {
struct Scene;
}

namespace fdp::detect {

class OffscreenView {
public:
    // `scene` and `textures` must outlive the view. Null with `error` set when no GL context can be made.
    static std::unique_ptr<OffscreenView> create(const vrml::Scene& scene,
                                                 std::span<const image::TextureImage> textures, int size,
                                                 std::string* error);
    ~OffscreenView();

    // Draws the model from `camera` in `mode` (a square image of the view's size) and keeps the frame.
    bool draw(const render::Camera& camera, render::RenderMode mode);

    const render::Camera& camera() const { return m_camera; }
    render::Viewport viewport() const { return {m_size, m_size, 1.0f}; }
    int size() const { return m_size; }
    // The last frame: RGBA8 and as grey (luma), rows from the top.
    const std::vector<std::uint8_t>& rgba() const { return m_rgba; }
    GreyImage grey() const;
    // Share of the frame's pixels the model covers.
    float coverage() const;

    // The world point drawn at `pixel` (continuous, top-left origin). Where nothing was drawn there, the nearest
    // covered pixel within `searchRadius` pixels is used (a jaw landmark just off the silhouette); nullopt when
    // there is none.
    std::optional<glm::vec3> surfacePoint(glm::vec2 pixel, int searchRadius = 0) const;
    // The ray through `pixel`.
    render::Ray ray(glm::vec2 pixel) const { return m_camera.screenRay(pixel, viewport()); }

private:
    OffscreenView() = default;
    std::unique_ptr<render::OsMesaContext> m_context;
    std::unique_ptr<render::Renderer> m_renderer;
    render::Camera m_camera;
    int m_size = 0;
    std::vector<std::uint8_t> m_rgba;
    std::vector<float> m_depth;
};

}  // namespace fdp::detect
