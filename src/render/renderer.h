#pragma once

#include "camera.h"
#include "image/texture_image.h"
#include "render_settings.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace fdp::vrml {
struct Scene;
}

namespace fdp::render {

// The renderer takes decoded pixels (image/texture_image.h); decoding is the caller's business.
using image::TextureImage;

// The function a GL context hands out for its entry points (Qt's QOpenGLContext::getProcAddress, OSMesa's
// OSMesaGetProcAddress).
using GetProcAddress = void (*(*)(const char* name))();

// Draws a scene with OpenGL 3.3 core. One instance per view and per context: it holds its own function table
// (glad --mx), so two views never share state. Makes no Qt call; every GL call of the project lives in
// src/render/. All methods must be called with the renderer's context current.
class Renderer {
public:
    // How the frames so far were made: the scene layer (background and meshes) drawn afresh, or reused.
    struct FrameStats {
        std::uint64_t sceneDraws = 0;
        std::uint64_t reusedFrames = 0;
        std::uint64_t interactiveFrames = 0;  // drawn single-sampled while the camera moved
        std::uint64_t coarseFrames = 0;       // of those, drawn with the coarse triangles (mesh_lod.h)
        std::uint64_t refineSteps = 0;        // frames that drew slices of a progressive frame at rest
        std::uint64_t previewFrames = 0;      // frames that showed the preview while a progressive frame was drawn
    };
    // What these defaults cost and save, in memory and frame times: docs/performance.md, "The renderer".
    // Scenes of at least this many triangles are heavy. They keep their scene layer between frames: a frame whose
    // camera, viewport, scene and mesh settings are unchanged only draws the markers. While
    // RenderSettings::interactive is set they are drawn without multisampling.
    static constexpr std::size_t kDefaultSceneCacheTriangles = 100'000;
    // While the camera moves, textured and solid frames of a scene of more than twice this many triangles draw
    // a coarse version of its big surfaces instead, about this many triangles in all; the frame after the camera
    // rests is drawn in full again. Wireframe and points modes always show every vertex and edge.
    static constexpr std::size_t kDefaultInteractiveTriangles = 150'000;
    // With RenderSettings::progressive, the full-quality frame of a heavy textured or solid scene whose camera
    // has come to rest is drawn over several frames, in slices of this many triangles, as many slices a frame
    // as kDefaultRefineMilliseconds allow. Until it is complete, frames show the coarse single-sampled layer of
    // the same view with the markers over it, so the window keeps answering.
    static constexpr std::size_t kDefaultRefineSlice = 20'000;
    static constexpr double kDefaultRefineMilliseconds = 20.0;

    // Loads the GL entry points through `getProcAddress`. Returns null and sets `error` when the context is
    // not OpenGL 3.3 core or better.
    static std::unique_ptr<Renderer> create(GetProcAddress getProcAddress, std::string* error);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads the scene's surfaces and decorations. `textures[i]` is surface i's image (empty: none; a
    // PixelTexture is then taken from the surface itself). The scene must outlive the renderer or the next
    // setScene: the renderer keeps a pointer to it for the materials.
    void setScene(const vrml::Scene* scene, std::span<const TextureImage> textures = {});

    // Posing (the editor's Motion panel): draws surface `surface` of the current scene at `positions` (one per
    // vertex, world space, as Surface::positions) instead of its own, until resetSurfacePositions or the next
    // setScene. Rewrites the surface's vertex buffers in place (triangles with normals recomputed from the posed
    // triangles, area-weighted; edges; points) and draws the next frame afresh; far cheaper than setScene
    // (bench/render_bench, BM_PoseSurface). The scene's bounds, and so the depth cue, stay the neutral ones.
    // Returns false and changes nothing when there is no such surface or the count differs.
    bool setSurfacePositions(int surface, std::span<const glm::vec3> positions);
    // Every posed surface back to the scene's own positions and normals, exactly as setScene uploaded them.
    void resetSurfacePositions();
    bool posed() const;

    // Draws into framebuffer `framebuffer` (QOpenGLWidget's own, or 0) of the given size. The frame is drawn
    // multisampled (4x where the driver has it) into the renderer's own buffers, then copied with a full-screen
    // triangle, so the target needs no depth buffer and no multisampling of its own; its depth is not written.
    void render(const Camera& camera, const Viewport& viewport, const RenderSettings& settings,
                std::span<const Marker> markers, unsigned framebuffer = 0);

    // Window depth at a device pixel (top-left origin) of the last frame; 1 where nothing was drawn, outside the
    // last viewport, and in wireframe and points modes (which write no depth, so every vertex can be picked).
    // Read from the renderer's own copy of the frame: `framebuffer` is accepted for symmetry and not used.
    float readDepth(int x, int y, unsigned framebuffer = 0);
    // The colour buffer of the last frame as RGBA8, rows from the top; empty when `viewport` is not the size of
    // the last frame or there is none. Also read from the renderer's own copy.
    std::vector<std::uint8_t> readPixels(const Viewport& viewport, unsigned framebuffer = 0);
    // The depth buffer of the last frame (window depth, 1 where nothing was drawn), rows from the top; empty as
    // readPixels. One read for many look-ups (automatic detection takes dozens of landmarks back to the mesh).
    std::vector<float> readDepthImage(const Viewport& viewport);

    // Frees every GL object; call before the context goes away (QOpenGLContext::aboutToBeDestroyed). Afterwards
    // every method is a no-op and the destructor makes no GL call. Without it, the destructor frees the objects
    // and needs the context current.
    void releaseGL();

    const FrameStats& frameStats() const;
    // A progressive frame at rest is incomplete: the caller should draw again (the next window) soon.
    bool refining() const;
    // The slices of a progressive frame at rest (kDefaultRefineSlice triangles, kDefaultRefineMilliseconds a
    // frame). A slice of 0 draws every frame whole; 0 milliseconds draws exactly one slice a frame.
    void setRefineBudget(std::size_t sliceTriangles, double milliseconds);
    // 0 keeps every scene's layer; SIZE_MAX none.
    void setSceneCacheThreshold(std::size_t triangles);
    // The coarse versions' budget (kDefaultInteractiveTriangles); 0 makes none. Applies from the next setScene.
    void setInteractiveTriangleBudget(std::size_t triangles);

    // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)": for About boxes and bug reports.
    std::string glDescription() const;

private:
    Renderer();
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace fdp::render
