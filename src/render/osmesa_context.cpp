#include "osmesa_context.h"

#include <GL/osmesa.h>

// Mesa 22's OSMesaMakeCurrent leaks 480 bytes that OSMesaDestroyContext never frees (a plain C program that
// creates, binds and destroys one context shows it too). LeakSanitizer reads this hook in every program that
// links the off-screen context; without a sanitizer it is an unused function.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace fdp::render {

namespace {

constexpr int kMaxSide = 16384;

}  // namespace

std::unique_ptr<OsMesaContext> OsMesaContext::create(int width, int height, std::string* error)
{
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
        if (error)
            *error =
                "off-screen context: size " + std::to_string(width) + "x" + std::to_string(height) + " out of range";
        return nullptr;
    }
    // Mesa hands out the highest core version it supports for a 3.3 request.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) {
        if (error)
            *error = "off-screen context: OSMesa could not create an OpenGL 3.3 core context";
        return nullptr;
    }
    std::unique_ptr<OsMesaContext> result(new OsMesaContext);
    result->m_context = context;
    if (!result->resize(width, height)) {
        if (error)
            *error = "off-screen context: OSMesa could not make the context current";
        return nullptr;
    }
    return result;
}

OsMesaContext::~OsMesaContext()
{
    if (!m_context)
        return;
    // Unbinding first lets Mesa free the framebuffer it made for our buffer (destroying a current context leaks it).
    if (OSMesaGetCurrentContext() == m_context)
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(m_context);
}

bool OsMesaContext::makeCurrent()
{
    return OSMesaMakeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, m_width, m_height) == GL_TRUE;
}

bool OsMesaContext::resize(int width, int height)
{
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
        return false;
    std::vector<std::uint8_t> buffer(std::size_t(width) * std::size_t(height) * 4);
    if (OSMesaMakeCurrent(m_context, buffer.data(), GL_UNSIGNED_BYTE, width, height) != GL_TRUE) {
        if (!m_buffer.empty())
            makeCurrent();
        return false;
    }
    m_buffer.swap(buffer);
    m_width = width;
    m_height = height;
    return true;
}

GetProcAddress OsMesaContext::procAddress() { return &OSMesaGetProcAddress; }

}  // namespace fdp::render
