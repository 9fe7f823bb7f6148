#include "render_target.h"

namespace fdp::render {

void RenderTarget::makeRenderbuffers(const GladGLContext& gl, int samples)
{
    const auto storage = [&](GLenum format) {
        if (samples > 0)
            gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, m_width, m_height);
        else
            gl.RenderbufferStorage(GL_RENDERBUFFER, format, m_width, m_height);
    };
    gl.GenRenderbuffers(1, &m_color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, m_color);
    storage(GL_RGBA8);
    gl.GenRenderbuffers(1, &m_depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, m_depth);
    storage(GL_DEPTH24_STENCIL8);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.GenFramebuffers(1, &m_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depth);
}

void RenderTarget::makeTextures(const GladGLContext& gl)
{
    const auto texture = [&](GLuint& id, GLenum internalFormat, GLenum format, GLenum type) {
        gl.GenTextures(1, &id);
        gl.BindTexture(GL_TEXTURE_2D, id);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), m_width, m_height, 0, format, type, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    };
    texture(m_color, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    texture(m_depth, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.GenFramebuffers(1, &m_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_color, 0);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, m_depth, 0);
}

bool RenderTarget::create(const GladGLContext& gl, int width, int height, int samples, Attachments attachments)
{
    destroy(gl);
    m_width = width;
    m_height = height;
    m_attachments = attachments;
    if (attachments == Attachments::Textures)
        makeTextures(gl);
    else
        makeRenderbuffers(gl, samples);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE)
        return true;
    destroy(gl);  // deleting the bound framebuffer binds 0
    return false;
}

bool RenderTarget::ensureSizedAs(const GladGLContext& gl, const RenderTarget& like, int samples)
{
    if (created())
        return true;
    const bool ok = create(gl, like.width(), like.height(), samples, Attachments::Renderbuffers);
    like.bind(gl);
    return ok;
}

void RenderTarget::destroy(const GladGLContext& gl)
{
    if (m_fbo)
        gl.DeleteFramebuffers(1, &m_fbo);
    const GLuint attachments[] = {m_color, m_depth};  // glDelete* ignores the name 0
    if (m_attachments == Attachments::Textures)
        gl.DeleteTextures(2, attachments);
    else
        gl.DeleteRenderbuffers(2, attachments);
    m_fbo = m_color = m_depth = 0;
    m_width = m_height = 0;
}

void RenderTarget::bind(const GladGLContext& gl) const { gl.BindFramebuffer(GL_FRAMEBUFFER, m_fbo); }

void RenderTarget::copyFrom(const GladGLContext& gl, const RenderTarget& from, GLbitfield buffers) const
{
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, from.m_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m_fbo);
    gl.BlitFramebuffer(0, 0, from.m_width, from.m_height, 0, 0, m_width, m_height, buffers, GL_NEAREST);
}

}  // namespace fdp::render
