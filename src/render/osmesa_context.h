#pragma once

#include "renderer.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct osmesa_context;

namespace fdp::render {

// An off-screen OpenGL 3.3+ core context in main memory (Mesa's OSMesa, llvmpipe): for fdptool render and the
// image tests. Its own library target (fdp_render_headless), so the Qt views never link OSMesa. One thread at a
// time; the context is current on the thread that last called makeCurrent.
class OsMesaContext {
public:
    // Creates a core-profile context of at least OpenGL 3.3 with a 24-bit depth buffer, `width` x `height`
    // pixels (1..16384 each), and makes it current. Returns null and sets `error` when Mesa cannot.
    static std::unique_ptr<OsMesaContext> create(int width, int height, std::string* error);
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    // Binds the context and its colour buffer to this thread. False when Mesa refuses.
    bool makeCurrent();
    // Reallocates the colour buffer and makes the context current at the new size. False when the size is out
    // of range or Mesa refuses; the old size then stays.
    bool resize(int width, int height);

    int width() const { return m_width; }
    int height() const { return m_height; }

    // OSMesaGetProcAddress, in the form Renderer::create takes.
    static GetProcAddress procAddress();

private:
    OsMesaContext() = default;
    osmesa_context* m_context = nullptr;
    std::vector<std::uint8_t> m_buffer;  // RGBA8, bottom row first, as OSMesa writes it
    int m_width = 0;
    int m_height = 0;
};

}  // namespace fdp::render
