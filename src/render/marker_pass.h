#pragma once

#include "render_settings.h"

#include "gl_program.h"

#include <glm/mat4x4.hpp>

#include <span>
#include <string>

namespace fdp::render {

struct Viewport;

// Feature point markers and their labels: screen-aligned, sized in device-independent pixels and scaled by depth
// with the depth cue around the hover ring (marker_depth.h), one instanced draw for the markers and one for the
// glyphs.
class MarkerPass {
public:
    bool create(const GladGLContext& gl, std::string* error);
    void destroy(const GladGLContext& gl);

    struct Frame {
        glm::mat4 view{1.0f};
        glm::mat4 projection{1.0f};
        const Viewport* viewport = nullptr;
        const RenderSettings* settings = nullptr;
        GLuint sceneDepth = 0;     // depth texture of the frame so far (not attached to the bound framebuffer)
        float targetDepth = 1.0f;  // the eye's distance to the camera's target (MarkerView)
    };
    // Draws into the bound framebuffer. A marker is hidden, with its label, when the mesh at its centre pixel is
    // nearer than it (by more than a few pixels' worth of distance); it is never cut in part by the surface
    // around it. With x-ray, hidden markers are drawn fainter instead.
    void draw(const GladGLContext& gl, const Frame& frame, std::span<const Marker> markers);

private:
    // The program in use with the frame's matrices and viewport, and the scene depth it tests markers against.
    static void useProgram(const GladGLContext& gl, GlProgram& program, const Frame& frame);
    void useMarkerProgram(const GladGLContext& gl, const Frame& frame, float radius, float dpr);
    void useLabelProgram(const GladGLContext& gl, const Frame& frame, float scale, float dpr);

    GlProgram m_markerProgram;
    GlProgram m_labelProgram;
    GLuint m_markerVao = 0, m_markerVbo = 0;
    GLuint m_labelVao = 0, m_labelVbo = 0;
    GLuint m_atlas = 0;
};

}  // namespace fdp::render
