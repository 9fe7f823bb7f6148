#pragma once

// An off-screen framebuffer the renderer draws into: a framebuffer object with a colour (RGBA8) and a depth-stencil
// (24/8) attachment of one size. Private to src/render/.
#include "gl_program.h"

namespace fdp::render {

class RenderTarget {
public:
    enum class Attachments {
        Renderbuffers,  // drawn into and blitted from, multisampled or not
        Textures,       // single-sampled, for shaders to sample (the marker pass's depth, the present pass's colour)
    };

    // Makes the attachments and the framebuffer, which is left bound. Returns false, with nothing made and
    // framebuffer 0 bound, when the driver does not accept them (the framebuffer is incomplete). `samples` 0 is
    // single-sampled; textures are always single-sampled.
    bool create(const GladGLContext& gl, int width, int height, int samples, Attachments attachments);
    // Made on first use, renderbuffers of `like`'s size, and kept afterwards; false when it cannot be made. Leaves
    // `like` bound when it makes this target.
    bool ensureSizedAs(const GladGLContext& gl, const RenderTarget& like, int samples);
    // Frees the GL objects; a target never created, or destroyed already, is left as it is.
    void destroy(const GladGLContext& gl);

    bool created() const { return m_fbo != 0; }
    GLuint fbo() const { return m_fbo; }
    // The attachments: renderbuffer or texture names, as made.
    GLuint color() const { return m_color; }
    GLuint depth() const { return m_depth; }
    int width() const { return m_width; }
    int height() const { return m_height; }

    void bind(const GladGLContext& gl) const;
    // Copies `buffers` of the whole of `from` into this target of the same size (a multisample resolve when
    // `from` is multisampled and this target not). Leaves the read and draw framebuffers bound to the two.
    void copyFrom(const GladGLContext& gl, const RenderTarget& from, GLbitfield buffers) const;

private:
    void makeRenderbuffers(const GladGLContext& gl, int samples);
    void makeTextures(const GladGLContext& gl);

    GLuint m_fbo = 0, m_color = 0, m_depth = 0;
    int m_width = 0, m_height = 0;
    Attachments m_attachments = Attachments::Renderbuffers;
};

}  // namespace fdp::render
