#include "renderer.h"

#include "draw_window.h"
#include "gl_program.h"
#include "gpu_mesh.h"
#include "marker_pass.h"
#include "mesh_lod.h"
#include "progressive_refinement.h"
#include "render_target.h"
#include "scene_layer_cache.h"
#include "scene_pass.h"
#include "surface_pose.h"

#include "vrml/scene.h"

#include <algorithm>
#include <cstring>
#include <future>
#include <utility>

namespace fdp::render {

struct Renderer::Impl {
    GladGLContext gl{};
    bool released = false;

    ScenePass scenePass;
    MarkerPass markers;
    GlProgram present;
    GLuint emptyVao = 0;

    // Frames are drawn multisampled into `draw`, resolved into `resolve` (its depth before the markers, which
    // test against it, its colour after), then copied to the caller's framebuffer. readDepth and readPixels read
    // `resolve`, so the caller's framebuffer format does not matter.
    int samples = 0;
    RenderTarget draw, resolve;
    // Single-sampled draw target for heavy scenes while the camera moves (RenderSettings::interactive).
    RenderTarget fast;
    Viewport lastViewport;
    bool hasFrame = false;

    SceneLayerCache cache;
    ProgressiveRefinement refinement{Renderer::kDefaultRefineSlice, Renderer::kDefaultRefineMilliseconds};
    std::uint64_t sceneGeneration = 0;
    std::size_t sceneTriangles = 0;
    std::size_t cacheThreshold = Renderer::kDefaultSceneCacheTriangles;
    std::size_t interactiveTriangles = Renderer::kDefaultInteractiveTriangles;
    FrameStats stats;

    const vrml::Scene* scene = nullptr;
    std::vector<GpuMesh> surfaces;
    std::vector<GpuMesh> decorations;
    SurfacePoses poses;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    bool hasBounds = false;

    // One render() call: how its scene layer is made, and where it ends up.
    struct Frame {
        ScenePass::Frame pass;
        DrawWindow everything;
        SceneKey key;
        bool heavy = false;                    // keeps its layer (kDefaultSceneCacheTriangles)
        bool fast = false;                     // drawn single-sampled into `fast`, the camera moving
        bool coarsens = false;                 // a textured or solid layer, which has a coarse version
        bool progressive = false;              // drawn in slices at rest
        const RenderTarget* target = nullptr;  // holds the layer, then the markers
        bool showsPreview = false;  // the target holds the preview layer (then its depth may be resolved already)
        bool depthResolved = false;
        Frame() = default;
        Frame(const Frame&) = delete;  // pass.window points at `everything`
    };

    bool createPrograms(std::string* error);
    void destroyTargets();
    bool ensureTargets(int width, int height);
    bool ensureFastTarget() { return fast.ensureSizedAs(gl, draw, 0); }
    void copyFrame(const RenderTarget& from, const RenderTarget& to);
    void clearScene();
    // The meshes' vertices changed (a new scene, a pose): no kept layer shows them any more.
    void geometryChanged()
    {
        ++sceneGeneration;
        cache.invalidate();
        refinement.reset();
    }

    // The frame's steps, in order.
    void planFrame(Frame& frame, const Camera& camera, const Viewport& viewport, const RenderSettings& settings);
    void bindFrameTarget(const Frame& frame, const Viewport& viewport);
    void makeSceneLayer(Frame& frame);
    void drawMarkers(const Frame& frame, const Camera& camera, std::span<const Marker> markers);
    void presentFrame(const Viewport& viewport, unsigned framebuffer);

    // The ways makeSceneLayer makes the layer.
    void drawMovingLayer(Frame& frame);
    void reuseCachedLayer();
    void refineLayer(Frame& frame);
    void drawPreviewLayer(Frame& frame);
    void drawLayerSlices(Frame& frame);
    void drawWholeLayer(Frame& frame);

    void drawLayer(const ScenePass::Frame& pass) { scenePass.draw(gl, pass, {scene, surfaces, decorations}); }
    glm::vec2 cueRange(const glm::mat4& view) const;
};

bool Renderer::Impl::createPrograms(std::string* error)
{
    if (!scenePass.create(gl, error) ||
        !present.build(gl, "present", shaders::kFullscreenVertex, shaders::kPresentFragment, error) ||
        !markers.create(gl, error))
        return false;
    gl.GenVertexArrays(1, &emptyVao);
    GLint maxSamples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::min(4, int(maxSamples));
    if (samples < 2)
        samples = 0;
    return true;
}

void Renderer::Impl::destroyTargets()
{
    for (RenderTarget* t : {&draw, &resolve, &fast})
        t->destroy(gl);
    cache.destroy(gl);
    refinement.destroy(gl);
}

void Renderer::Impl::copyFrame(const RenderTarget& from, const RenderTarget& to)
{
    to.copyFrom(gl, from, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    draw.bind(gl);
}

bool Renderer::Impl::ensureTargets(int width, int height)
{
    if (width == resolve.width() && height == resolve.height() && resolve.created())
        return true;
    destroyTargets();
    bool ok = resolve.create(gl, width, height, 0, RenderTarget::Attachments::Textures);
    // Without multisampling the frame is drawn single-sampled, but still apart from the resolve target, whose
    // depth the marker pass samples.
    if (ok && samples > 0 && !draw.create(gl, width, height, samples, RenderTarget::Attachments::Renderbuffers))
        samples = 0;
    if (ok && samples == 0)
        ok = draw.create(gl, width, height, 0, RenderTarget::Attachments::Renderbuffers);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
        destroyTargets();
        return false;
    }
    return true;
}

void Renderer::Impl::clearScene()
{
    for (GpuMesh& m : surfaces)
        destroy(gl, m);
    for (GpuMesh& m : decorations)
        destroy(gl, m);
    surfaces.clear();
    decorations.clear();
    scene = nullptr;
    hasBounds = false;
    sceneTriangles = 0;
    poses.clear();
    geometryChanged();
}

Renderer::Renderer() : m_impl(std::make_unique<Impl>()) {}

Renderer::~Renderer()
{
    if (m_impl && !m_impl->released)
        releaseGL();
}

std::unique_ptr<Renderer> Renderer::create(GetProcAddress getProcAddress, std::string* error)
{
    if (!getProcAddress) {
        if (error)
            *error = "no getProcAddress function";
        return nullptr;
    }
    std::unique_ptr<Renderer> r(new Renderer);
    Impl& d = *r->m_impl;
    const int version = gladLoadGLContext(&d.gl, reinterpret_cast<GLADloadfunc>(getProcAddress));
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (version == 0 || major < 3 || (major == 3 && minor < 3) || !d.gl.GetString) {
        if (error) {
            *error = version == 0 ? "could not load OpenGL (is a context current?)"
                                  : "OpenGL 3.3 core or newer is needed; this context has " + std::to_string(major) +
                                        "." + std::to_string(minor);
        }
        d.released = true;
        return nullptr;
    }
    if (!d.createPrograms(error)) {
        r->releaseGL();
        return nullptr;
    }
    return r;
}

std::string Renderer::glDescription() const
{
    const Impl& d = *m_impl;
    if (d.released || !d.gl.GetString)
        return {};
    const auto text = [&](GLenum name) {
        const GLubyte* s = d.gl.GetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

void Renderer::setScene(const vrml::Scene* scene, std::span<const TextureImage> textures)
{
    Impl& d = *m_impl;
    if (d.released)
        return;
    d.clearScene();
    d.scene = scene;
    if (!scene)
        return;
    const TextureImage none;
    // The interactive budget is shared by the surfaces in proportion to their triangles; a scene within twice
    // the budget is drawn in full while moving too. The coarse triangles are made on another thread while this
    // one uploads, then added to the surfaces' meshes.
    const std::size_t triangles = scene->triangleCount();
    const bool coarse = d.interactiveTriangles > 0 && triangles > 2 * d.interactiveTriangles;
    std::vector<std::pair<std::size_t, std::size_t>> shares;  // surface, triangles
    for (std::size_t i = 0; coarse && i < scene->surfaces.size(); ++i) {
        const std::size_t share = d.interactiveTriangles * scene->surfaces[i].triangles.size() / triangles;
        if (share > 0 && scene->surfaces[i].triangles.size() > 2 * share)
            shares.emplace_back(i, share);
    }
    std::future<std::vector<CoarseTriangles>> coarsening;
    if (!shares.empty())
        coarsening = std::async(std::launch::async, [scene, &shares] {
            std::vector<CoarseTriangles> out;
            for (const auto& [i, share] : shares)
                out.push_back(clusterSurface(scene->surfaces[i], share, uploadsTexCoords(scene->surfaces[i])));
            return out;
        });
    d.surfaces.reserve(scene->surfaces.size());
    for (std::size_t i = 0; i < scene->surfaces.size(); ++i)
        d.surfaces.push_back(uploadSurface(d.gl, scene->surfaces[i], i < textures.size() ? textures[i] : none));
    if (coarsening.valid()) {
        try {
            const std::vector<CoarseTriangles> made = coarsening.get();
            for (std::size_t k = 0; k < made.size(); ++k)
                uploadCoarseTriangles(d.gl, d.surfaces[shares[k].first], scene->surfaces[shares[k].first],
                                      made[k].indices);
        } catch (const std::exception&) {
            // Out of memory for the coarse triangles: moving frames draw every triangle, as before.
        }
    }
    d.decorations.reserve(scene->decorations.size());
    for (const vrml::Decoration& deco : scene->decorations)
        d.decorations.push_back(uploadDecoration(d.gl, deco));
    d.sceneTriangles = triangles;
    const vrml::Bounds b = scene->bounds(true);
    d.hasBounds = !b.empty;
    d.boundsMin = b.min;
    d.boundsMax = b.max;
}

bool Renderer::setSurfacePositions(int surface, std::span<const glm::vec3> positions)
{
    Impl& d = *m_impl;
    if (d.released || !d.scene || surface < 0 || std::size_t(surface) >= d.surfaces.size() ||
        std::size_t(surface) >= d.scene->surfaces.size())
        return false;
    const auto s = std::size_t(surface);
    if (!d.poses.set(d.gl, d.surfaces[s], d.scene->surfaces[s], s, positions))
        return false;
    d.geometryChanged();
    return true;
}

void Renderer::resetSurfacePositions()
{
    Impl& d = *m_impl;
    if (!d.released && d.scene && d.poses.reset(d.gl, d.surfaces, *d.scene))
        d.geometryChanged();
}

bool Renderer::posed() const { return m_impl->poses.any(); }

void Renderer::render(const Camera& camera, const Viewport& viewport, const RenderSettings& settings,
                      std::span<const Marker> markers, unsigned framebuffer)
{
    Impl& d = *m_impl;
    if (d.released || viewport.width < 1 || viewport.height < 1)
        return;
    if (!d.ensureTargets(viewport.width, viewport.height))
        return;
    d.lastViewport = viewport;
    d.hasFrame = true;

    Impl::Frame frame;
    d.planFrame(frame, camera, viewport, settings);
    d.bindFrameTarget(frame, viewport);
    d.makeSceneLayer(frame);
    d.drawMarkers(frame, camera, markers);
    d.presentFrame(viewport, framebuffer);
}

// The view-space distances of the nearest and farthest corners of the scene's bounds, for the depth cue.
glm::vec2 Renderer::Impl::cueRange(const glm::mat4& view) const
{
    if (!hasBounds)
        return glm::vec2(0.0f, 1.0f);
    float nearest = 1e30f, farthest = -1e30f;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 corner((c & 1) ? boundsMax.x : boundsMin.x, (c & 2) ? boundsMax.y : boundsMin.y,
                               (c & 4) ? boundsMax.z : boundsMin.z);
        const float z = -(view * glm::vec4(corner, 1.0f)).z;
        nearest = std::min(nearest, z);
        farthest = std::max(farthest, z);
    }
    return glm::vec2(nearest, farthest);
}

void Renderer::Impl::planFrame(Frame& frame, const Camera& camera, const Viewport& viewport,
                               const RenderSettings& settings)
{
    // Heavy scenes while the camera moves: single-sampled, several times cheaper on a software rasterizer.
    frame.heavy = scene && sceneTriangles >= cacheThreshold;
    frame.fast = frame.heavy && settings.interactive && samples > 0 && ensureFastTarget();
    frame.target = frame.fast ? &fast : &draw;
    frame.coarsens = settings.mode == RenderMode::Textured || settings.mode == RenderMode::Solid;

    ScenePass::Frame& f = frame.pass;
    f.view = camera.viewMatrix();
    f.projection = camera.projectionMatrix(viewport);
    f.viewProjection = f.projection * f.view;
    f.viewport = &viewport;
    f.settings = &settings;
    f.ortho = camera.projection() == Projection::Orthographic;
    f.cueRange = cueRange(f.view);
    f.coarse = frame.fast && frame.coarsens;
    f.window = &frame.everything;
    f.emptyVao = emptyVao;
    frame.key = SceneKey::of(f.view, f.projection, viewport, settings, sceneGeneration);

    // At rest, a textured or solid layer of more than a window's triangles is drawn over several frames.
    frame.progressive = frame.heavy && !frame.fast && settings.progressive && frame.coarsens &&
                        refinement.slices(sceneTriangles) && cache.ensure(gl, draw, samples) && ensureFastTarget() &&
                        refinement.ensurePreview(gl, draw);
}

// The frame's target bound, in the state every frame starts from whatever the caller left.
void Renderer::Impl::bindFrameTarget(const Frame& frame, const Viewport& viewport)
{
    frame.target->bind(gl);
    gl.Viewport(0, 0, viewport.width, viewport.height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    if (samples > 0 && !frame.fast)
        gl.Enable(GL_MULTISAMPLE);
}

// The scene layer: drawn afresh, or, for a heavy scene seen as in the last frame, copied back. Leaves the frame's
// target bound, as the scene pass leaves its state.
void Renderer::Impl::makeSceneLayer(Frame& frame)
{
    if (frame.fast)
        drawMovingLayer(frame);
    else if (frame.heavy && cache.holds(frame.key))
        reuseCachedLayer();
    else if (frame.progressive)
        refineLayer(frame);
    else
        drawWholeLayer(frame);
    frame.target->bind(gl);
}

void Renderer::Impl::drawMovingLayer(Frame& frame)
{
    drawLayer(frame.pass);
    ++stats.sceneDraws;
    ++stats.interactiveFrames;
    if (frame.pass.coarse &&
        std::any_of(surfaces.begin(), surfaces.end(), [](const GpuMesh& m) { return m.coarseIndices > 0; }))
        ++stats.coarseFrames;
    cache.invalidate();  // the layer kept is multisampled; the next frame at rest draws it afresh
    refinement.stop();
    // The preview of the progressive frame that follows when the camera rests here.
    if (frame.pass.settings->progressive && frame.coarsens && refinement.ensurePreview(gl, draw)) {
        copyFrame(fast, refinement.preview());
        refinement.previewKept(frame.key);
        frame.showsPreview = true;
    }
}

void Renderer::Impl::reuseCachedLayer()
{
    refinement.stop();  // a progressive frame, complete, shown from here on
    copyFrame(cache.target(), draw);
    ++stats.reusedFrames;
    ScenePass::leaveStateAsDrawn(gl);
}

void Renderer::Impl::refineLayer(Frame& frame)
{
    refinement.start(frame.key, cache);
    if (!refinement.hasPreviewOf(frame.key))
        drawPreviewLayer(frame);
    else
        drawLayerSlices(frame);
}

// Nothing to show yet for this view: first the coarse layer, single-sampled, as a moving frame.
void Renderer::Impl::drawPreviewLayer(Frame& frame)
{
    frame.target = &fast;
    fast.bind(gl);
    ScenePass::Frame preview = frame.pass;
    preview.coarse = true;
    drawLayer(preview);
    copyFrame(fast, refinement.preview());
    refinement.previewKept(frame.key);
    frame.showsPreview = true;
    ++stats.previewFrames;
}

// Slices of the layer into the cache until this frame's time is spent; the frame shows the preview meanwhile.
void Renderer::Impl::drawLayerSlices(Frame& frame)
{
    cache.target().bind(gl);
    const bool complete = refinement.drawSlices(gl, [&](DrawWindow& window) {
        ScenePass::Frame slice = frame.pass;
        slice.window = &window;
        drawLayer(slice);
    });
    if (complete) {
        // It is shown by the next frame, a reused one: copying the multisampled layer out and resolving it as
        // well would make this the longest frame of all.
        cache.store(frame.key);
        ++stats.sceneDraws;
    }
    ++stats.refineSteps;
    frame.target = &fast;
    copyFrame(refinement.preview(), fast);
    frame.showsPreview = true;
    frame.depthResolved = refinement.previewDepthResolved();  // the markers' depth: the preview's, as last frame
    ++stats.previewFrames;
    ScenePass::leaveStateAsDrawn(gl);
}

void Renderer::Impl::drawWholeLayer(Frame& frame)
{
    refinement.stop();
    drawLayer(frame.pass);
    ++stats.sceneDraws;
    cache.invalidate();
    if (frame.heavy && cache.ensure(gl, draw, samples)) {
        copyFrame(draw, cache.target());
        cache.store(std::move(frame.key));
    }
}

// The layer's depth into the resolve target for the markers to test against, the markers over the layer, and
// the whole frame's colour into the resolve target.
void Renderer::Impl::drawMarkers(const Frame& frame, const Camera& camera, std::span<const Marker> list)
{
    const auto resolveFrame = [&](GLbitfield buffers) {
        resolve.copyFrom(gl, *frame.target, buffers);
        frame.target->bind(gl);
    };
    if (!frame.depthResolved)
        resolveFrame(GL_DEPTH_BUFFER_BIT);
    refinement.depthResolved(frame.showsPreview);
    const ScenePass::Frame& f = frame.pass;
    markers.draw(gl, {f.view, f.projection, f.viewport, f.settings, resolve.depth(), camera.distance()}, list);
    resolveFrame(GL_COLOR_BUFFER_BIT);
}

// The resolved colour onto the caller's framebuffer with a full-screen triangle.
void Renderer::Impl::presentFrame(const Viewport& viewport, unsigned framebuffer)
{
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, viewport.width, viewport.height);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(present.id());
    gl.Uniform1i(present.location(gl, "uImage"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, resolve.color());
    gl.BindVertexArray(emptyVao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.Enable(GL_DEPTH_TEST);
}

const Renderer::FrameStats& Renderer::frameStats() const { return m_impl->stats; }

bool Renderer::refining() const { return m_impl->refinement.refining(); }

void Renderer::setRefineBudget(std::size_t sliceTriangles, double milliseconds)
{
    m_impl->refinement.setBudget(sliceTriangles, milliseconds);
}

void Renderer::setSceneCacheThreshold(std::size_t triangles)
{
    m_impl->cacheThreshold = triangles;
    m_impl->cache.invalidate();
}

void Renderer::setInteractiveTriangleBudget(std::size_t triangles) { m_impl->interactiveTriangles = triangles; }

float Renderer::readDepth(int x, int y, unsigned framebuffer)
{
    Impl& d = *m_impl;
    (void)framebuffer;  // the depth of the last frame is kept in the renderer's own resolve target
    if (d.released || !d.hasFrame || !d.resolve.created() || x < 0 || y < 0 || x >= d.resolve.width() ||
        y >= d.resolve.height())
        return 1.0f;
    GLfloat depth = 1.0f;
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolve.fbo());
    d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    d.gl.ReadPixels(x, d.lastViewport.height - 1 - y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return depth;
}

std::vector<std::uint8_t> Renderer::readPixels(const Viewport& viewport, unsigned framebuffer)
{
    Impl& d = *m_impl;
    (void)framebuffer;  // the last frame, as copied to the caller's framebuffer, is kept in the resolve target
    const int w = viewport.width, h = viewport.height;
    if (d.released || !d.hasFrame || w != d.resolve.width() || h != d.resolve.height())
        return {};
    std::vector<std::uint8_t> pixels(std::size_t(w) * std::size_t(h) * 4);
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolve.fbo());
    d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    d.gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    const std::size_t stride = std::size_t(w) * 4;
    std::vector<std::uint8_t> row(stride);
    for (int y = 0; y < h / 2; ++y) {
        std::uint8_t* a = pixels.data() + stride * std::size_t(y);
        std::uint8_t* b = pixels.data() + stride * std::size_t(h - 1 - y);
        std::memcpy(row.data(), a, stride);
        std::memcpy(a, b, stride);
        std::memcpy(b, row.data(), stride);
    }
    return pixels;
}

std::vector<float> Renderer::readDepthImage(const Viewport& viewport)
{
    Impl& d = *m_impl;
    const int w = viewport.width, h = viewport.height;
    if (d.released || !d.hasFrame || w != d.resolve.width() || h != d.resolve.height())
        return {};
    std::vector<float> depth(std::size_t(w) * std::size_t(h));
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolve.fbo());
    d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    d.gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    for (int y = 0; y < h / 2; ++y)
        std::swap_ranges(depth.begin() + std::ptrdiff_t(w) * y, depth.begin() + std::ptrdiff_t(w) * (y + 1),
                         depth.begin() + std::ptrdiff_t(w) * (h - 1 - y));
    return depth;
}

void Renderer::releaseGL()
{
    Impl& d = *m_impl;
    if (d.released)
        return;
    d.clearScene();
    d.markers.destroy(d.gl);
    d.scenePass.destroy(d.gl);
    d.present.destroy(d.gl);
    if (d.emptyVao)
        d.gl.DeleteVertexArrays(1, &d.emptyVao);
    d.emptyVao = 0;
    d.destroyTargets();
    d.hasFrame = false;
    d.released = true;
}

}  // namespace fdp::render
