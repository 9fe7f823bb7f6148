#include "renderer.h"

#include "draw_window.h"
#include "gl_program.h"
#include "gpu_mesh.h"
#include "marker_pass.h"
#include "mesh_lod.h"

#include "vrml/scene.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <future>
#include <iterator>
#include <cstring>

namespace fdp::render {

namespace {

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// The settings' wire colour where it stands out from the background; otherwise a light grey-blue (the default
// wire colour is dark, for lines over clay, and would vanish on the default dark background).
glm::vec3 contrastingLineColor(const RenderSettings& s)
{
    const float background = luminance(0.5f * (s.backgroundTop + s.backgroundBottom));
    if (std::abs(luminance(s.wireColor) - background) > 0.35f)
        return s.wireColor;
    return background < 0.5f ? glm::vec3(0.80f, 0.84f, 0.90f) : glm::vec3(0.10f, 0.11f, 0.13f);
}

}  // namespace

struct Renderer::Impl {
    GladGLContext gl{};
    bool released = false;

    GlProgram background, present, mesh, flat;
    GLuint emptyVao = 0;
    MarkerPass markers;

    // Frames are drawn multisampled into `draw`, resolved into `resolve` (its depth before the markers, which
    // test against it, its colour after), then copied to the caller's framebuffer. readDepth and readPixels read
    // `resolve`, so the caller's framebuffer format does not matter.
    int samples = 0;
    int targetWidth = 0, targetHeight = 0;
    GLuint drawFbo = 0, drawColor = 0, drawDepth = 0;
    GLuint resolveFbo = 0, resolveColor = 0, resolveDepth = 0;
    Viewport lastViewport;
    bool hasFrame = false;

    // The scene layer of the last frame (background and meshes, before the markers), kept for heavy scenes:
    // while the camera, the settings that change the meshes and the scene stay the same, a frame only copies
    // it back and draws the markers, so a pulsing point or the hover ring cost no mesh draw.
    struct SceneKey {
        glm::mat4 view{1.0f}, projection{1.0f};
        int width = 0, height = 0;
        float devicePixelRatio = 1.0f;
        RenderMode mode = RenderMode::Textured;
        glm::vec3 backgroundTop{0.0f}, backgroundBottom{0.0f};
        int isolatedSurface = -1;
        std::vector<bool> hiddenSurfaces;
        bool showDecorations = true;
        glm::vec4 clipPlane{0.0f};
        glm::vec3 wireColor{0.0f};
        std::uint64_t sceneGeneration = 0;
        bool operator==(const SceneKey&) const = default;
    };
    GLuint cacheFbo = 0, cacheColor = 0, cacheDepth = 0;
    bool cacheValid = false;
    // Single-sampled draw target for heavy scenes while the camera moves (RenderSettings::interactive).
    GLuint fastFbo = 0, fastColor = 0, fastDepth = 0;
    SceneKey cacheKey;
    // The progressive frame at rest (RenderSettings::progressive): a heavy layer is drawn into the cache in slices
    // of `refineSlice` triangles, as many a frame as `refineMilliseconds` allow; meanwhile frames show `preview`, the single-sampled
    // coarse layer of the same view (kept from the last moving frame, or drawn first), with the markers over it.
    GLuint previewFbo = 0, previewColor = 0, previewDepth = 0;
    bool previewValid = false;
    SceneKey previewKey;
    bool previewDepthResolved = false;  // the resolve target holds the preview's depth, from an earlier frame
    bool refining = false;
    SceneKey refineKey;
    std::size_t refined = 0;  // primitives of the layer drawn into the cache so far
    std::size_t refineSlice = Renderer::kDefaultRefineSlice;
    double refineMilliseconds = Renderer::kDefaultRefineMilliseconds;
    std::uint64_t sceneGeneration = 0;
    std::size_t sceneTriangles = 0;
    std::size_t cacheThreshold = Renderer::kDefaultSceneCacheTriangles;
    std::size_t interactiveTriangles = Renderer::kDefaultInteractiveTriangles;
    FrameStats stats;

    const vrml::Scene* scene = nullptr;
    std::vector<GpuMesh> surfaces;
    std::vector<GpuMesh> decorations;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};
    bool hasBounds = false;

    bool createPrograms(std::string* error);
    void destroyTargets();
    bool ensureTargets(int width, int height);
    bool createDrawTarget(int width, int height, int sampleCount);
    bool createTarget(GLuint& fbo, GLuint& color, GLuint& depth, int width, int height, int sampleCount);
    bool ensureTarget(GLuint& fbo, GLuint& color, GLuint& depth, int sampleCount);
    bool ensureCache() { return ensureTarget(cacheFbo, cacheColor, cacheDepth, samples); }
    bool ensureFastTarget() { return ensureTarget(fastFbo, fastColor, fastDepth, 0); }
    bool ensurePreview() { return ensureTarget(previewFbo, previewColor, previewDepth, 0); }
    void copyFrame(GLuint from, GLuint to);
    void clearScene();

    struct FrameState {
        glm::mat4 view, projection, viewProjection;
        const RenderSettings* settings;
        bool ortho;
        glm::vec2 cueRange;
        bool coarse = false;  // draw surfaces' coarse triangles where they have them
        DrawWindow* window = nullptr;  // the part of the layer to draw
    };
    void drawTriangles(const FrameState& f, const GpuMesh& m, const vrml::Material* material, bool lit);
    void drawFlat(const FrameState& f, const GpuMesh& m, GLenum primitive, const glm::vec4& color, float cue,
                  float pointSize);
    // Background and meshes into the bound target, or the part of them in f.window; leaves depth test
    // (GL_LESS), clip distance 0 and depth writes on, blending off.
    void drawSceneLayer(const FrameState& f, const Viewport& viewport, const RenderSettings& settings);
    // The state the marker pass expects, as drawSceneLayer leaves it, after a layer was copied in.
    void markerPassState();
};

bool Renderer::Impl::createPrograms(std::string* error)
{
    if (!background.build(gl, "background", shaders::kFullscreenVertex, shaders::kBackgroundFragment, error) ||
        !present.build(gl, "present", shaders::kFullscreenVertex, shaders::kPresentFragment, error) ||
        !mesh.build(gl, "mesh", shaders::kMeshVertex, shaders::kMeshFragment, error) ||
        !flat.build(gl, "flat", shaders::kFlatVertex, shaders::kFlatFragment, error) || !markers.create(gl, error))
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
    const GLuint fbos[] = {drawFbo, resolveFbo, cacheFbo, fastFbo, previewFbo};  // glDelete* ignores the name 0
    gl.DeleteFramebuffers(GLsizei(std::size(fbos)), fbos);
    const GLuint rbs[] = {drawColor, drawDepth, cacheColor, cacheDepth, fastColor, fastDepth, previewColor, previewDepth};
    gl.DeleteRenderbuffers(GLsizei(std::size(rbs)), rbs);
    cacheFbo = cacheColor = cacheDepth = 0;
    fastFbo = fastColor = fastDepth = 0;
    previewFbo = previewColor = previewDepth = 0;
    cacheValid = previewValid = previewDepthResolved = refining = false;
    const GLuint textures[] = {resolveColor, resolveDepth};
    gl.DeleteTextures(GLsizei(std::size(textures)), textures);
    drawFbo = drawColor = drawDepth = resolveFbo = resolveColor = resolveDepth = 0;
    targetWidth = targetHeight = 0;
}

bool Renderer::Impl::createTarget(GLuint& fbo, GLuint& color, GLuint& depth, int width, int height,
                                  int sampleCount)
{
    const auto storage = [&](GLenum format) {
        if (sampleCount > 0)
            gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount, format, width, height);
        else
            gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    };
    gl.GenRenderbuffers(1, &color);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color);
    storage(GL_RGBA8);
    gl.GenRenderbuffers(1, &depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
    storage(GL_DEPTH24_STENCIL8);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE)
        return true;
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteRenderbuffers(1, &color);
    gl.DeleteRenderbuffers(1, &depth);
    fbo = color = depth = 0;
    return false;
}

bool Renderer::Impl::createDrawTarget(int width, int height, int sampleCount)
{
    return createTarget(drawFbo, drawColor, drawDepth, width, height, sampleCount);
}

// A target of the draw target's size, made on first use; leaves the draw target bound. The cache has the draw
// target's sample count too, so a frame copies into and out of it with one blit.
bool Renderer::Impl::ensureTarget(GLuint& fbo, GLuint& color, GLuint& depth, int sampleCount)
{
    if (fbo)
        return true;
    const bool ok = createTarget(fbo, color, depth, targetWidth, targetHeight, sampleCount);
    gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo);
    return ok;
}

void Renderer::Impl::copyFrame(GLuint from, GLuint to)
{
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, from);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    gl.BlitFramebuffer(0, 0, targetWidth, targetHeight, 0, 0, targetWidth, targetHeight,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo);
}

bool Renderer::Impl::ensureTargets(int width, int height)
{
    if (width == targetWidth && height == targetHeight && resolveFbo)
        return true;
    destroyTargets();
    const auto texture = [&](GLuint& id, GLenum internalFormat, GLenum format, GLenum type) {
        gl.GenTextures(1, &id);
        gl.BindTexture(GL_TEXTURE_2D, id);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), width, height, 0, format, type, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    };
    texture(resolveColor, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    texture(resolveDepth, GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.GenFramebuffers(1, &resolveFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolveColor, 0);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, resolveDepth, 0);
    // Without multisampling the frame is drawn single-sampled, but still apart from the resolve target, whose
    // depth the marker pass samples.
    bool ok = gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (ok && samples > 0 && !createDrawTarget(width, height, samples))
        samples = 0;
    if (ok && samples == 0)
        ok = createDrawTarget(width, height, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
        destroyTargets();
        return false;
    }
    targetWidth = width;
    targetHeight = height;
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
    ++sceneGeneration;
    cacheValid = previewValid = previewDepthResolved = refining = false;
}

void Renderer::Impl::drawTriangles(const FrameState& f, const GpuMesh& m, const vrml::Material* material, bool lit)
{
    if (!m.triangleVao || m.triangleIndices == 0)
        return;
    const bool coarse = f.coarse && m.coarseIndices > 0;
    const DrawWindow::Range part = f.window->take(std::size_t(coarse ? m.coarseIndices : m.triangleIndices) / 3);
    if (part.count == 0)
        return;
    const RenderMode mode = f.settings->mode;
    const bool clay = mode != RenderMode::Textured;
    int shading = 0;
    glm::vec3 diffuse(1.0f);
    float alpha = 1.0f;
    if (material)
        alpha = 1.0f - std::clamp(material->transparency, 0.0f, 1.0f);
    if (clay)
        shading = 2;
    else if (lit && material)
        shading = 1;
    if (material && shading == 1)
        diffuse = material->diffuseColor;
    const bool textured = !clay && m.texture != 0;
    gl.Uniform1i(mesh.location(gl, "uShading"), shading);
    gl.Uniform3fv(mesh.location(gl, "uDiffuse"), 1, glm::value_ptr(diffuse));
    const vrml::Material defaults;
    const vrml::Material& mat = material ? *material : defaults;
    gl.Uniform1f(mesh.location(gl, "uAmbientIntensity"), mat.ambientIntensity);
    gl.Uniform3fv(mesh.location(gl, "uEmissive"), 1, glm::value_ptr(mat.emissiveColor));
    gl.Uniform3fv(mesh.location(gl, "uSpecular"), 1, glm::value_ptr(mat.specularColor));
    gl.Uniform1f(mesh.location(gl, "uShininess"), mat.shininess);
    gl.Uniform1f(mesh.location(gl, "uAlpha"), alpha);
    // VRML97: an RGB texture replaces the colours of a Color node; an intensity texture modulates them.
    gl.Uniform1i(mesh.location(gl, "uUseColor"), !clay && m.hasColors && (!textured || m.textureModulates));
    gl.Uniform1i(mesh.location(gl, "uUseTexture"), textured);
    gl.Uniform1i(mesh.location(gl, "uTextureModulates"), m.textureModulates);
    if (textured) {
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, m.texture);
    }
    gl.BindVertexArray(coarse ? m.coarseVao : m.triangleVao);
    gl.DrawElements(GL_TRIANGLES, GLsizei(3 * part.count), GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(3 * part.first * sizeof(GLuint)));
}

void Renderer::Impl::drawFlat(const FrameState& f, const GpuMesh& m, GLenum primitive, const glm::vec4& color,
                              float cue, float pointSize)
{
    const bool points = primitive == GL_POINTS;
    if (points ? m.points == 0 : m.edgeIndices == 0)
        return;
    const DrawWindow::Range part = f.window->take(points ? std::size_t(m.points) : std::size_t(m.edgeIndices) / 2);
    if (part.count == 0)
        return;
    gl.Uniform4fv(flat.location(gl, "uColor"), 1, glm::value_ptr(color));
    gl.Uniform1i(flat.location(gl, "uUseColor"), m.colorVbo != 0);
    gl.Uniform1f(flat.location(gl, "uCue"), cue);
    gl.Uniform1f(flat.location(gl, "uPointSize"), pointSize);
    gl.Uniform1i(flat.location(gl, "uRoundPoints"), points);
    if (points) {
        gl.BindVertexArray(m.pointVao);
        gl.DrawArrays(GL_POINTS, GLint(part.first), GLsizei(part.count));
    } else {
        gl.BindVertexArray(m.edgeVao);
        gl.DrawElements(GL_LINES, GLsizei(2 * part.count), GL_UNSIGNED_INT,
                        reinterpret_cast<const void*>(2 * part.first * sizeof(GLuint)));
    }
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

void Renderer::Impl::drawSceneLayer(const FrameState& f, const Viewport& viewport, const RenderSettings& settings)
{
    if (f.window->startsLayer()) {
        gl.ClearDepth(1.0);
        gl.Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        gl.Disable(GL_DEPTH_TEST);
        gl.UseProgram(background.id());
        gl.Uniform3fv(background.location(gl, "uTop"), 1, glm::value_ptr(settings.backgroundTop));
        gl.Uniform3fv(background.location(gl, "uBottom"), 1, glm::value_ptr(settings.backgroundBottom));
        gl.BindVertexArray(emptyVao);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }

    const RenderMode mode = settings.mode;
    const bool drawSurfaces =
        mode == RenderMode::Textured || mode == RenderMode::Solid || mode == RenderMode::SolidWireframe;
    const float dpr = std::max(viewport.devicePixelRatio, 0.25f);
    GLfloat lineRange[2] = {1.0f, 1.0f};
    gl.GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineRange);
    gl.LineWidth(std::clamp(dpr >= 1.5f ? dpr : 1.0f, lineRange[0], lineRange[1]));

    struct Item {
        const GpuMesh* mesh;
        const vrml::Material* material;
        bool lit;
        float depth;
    };
    std::vector<Item> opaque, translucent, lines, points;
    if (scene) {
        for (std::size_t i = 0; i < surfaces.size() && i < scene->surfaces.size(); ++i) {
            if (!settings.surfaceVisible(i))
                continue;
            const vrml::Surface& s = scene->surfaces[i];
            const GpuMesh& m = surfaces[i];
            const Item item{&m, s.hasMaterial ? &s.material : nullptr, s.hasMaterial,
                            (f.view * glm::vec4(m.centroid, 1.0f)).z};
            (m.translucent ? translucent : opaque).push_back(item);
        }
        if (settings.showDecorations && settings.isolatedSurface < 0) {
            for (std::size_t i = 0; i < decorations.size() && i < scene->decorations.size(); ++i) {
                const vrml::Decoration& deco = scene->decorations[i];
                const GpuMesh& m = decorations[i];
                const Item item{&m, deco.hasMaterial ? &deco.material : nullptr, deco.hasMaterial,
                                (f.view * glm::vec4(m.centroid, 1.0f)).z};
                if (deco.kind == vrml::DecorationKind::Triangles)
                    (m.translucent ? translucent : opaque).push_back(item);
                else if (deco.kind == vrml::DecorationKind::Lines)
                    lines.push_back(item);
                else
                    points.push_back(item);
            }
        }
    }
    // Farthest first; view-space z is negative in front of the camera.
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const Item& a, const Item& b) { return a.depth < b.depth; });

    const auto useFlat = [&] {
        gl.UseProgram(flat.id());
        gl.UniformMatrix4fv(flat.location(gl, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(f.viewProjection));
        gl.UniformMatrix4fv(flat.location(gl, "uView"), 1, GL_FALSE, glm::value_ptr(f.view));
        gl.Uniform2fv(flat.location(gl, "uCueRange"), 1, glm::value_ptr(f.cueRange));
        gl.Uniform4fv(flat.location(gl, "uClipPlane"), 1, glm::value_ptr(settings.clipPlane));
    };
    // Lines and points of decorations carry their own colour (Color node, else emissive, else diffuse).
    const auto decorationColor = [](const Item& item) {
        if (!item.material)
            return glm::vec4(1.0f);
        const vrml::Material& m = *item.material;
        const glm::vec3 c = glm::length(m.emissiveColor) > 0.0f ? m.emissiveColor : m.diffuseColor;
        return glm::vec4(c, 1.0f - m.transparency);
    };

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_CLIP_DISTANCE0);
    if (drawSurfaces) {
        gl.UseProgram(mesh.id());
        gl.Uniform4fv(mesh.location(gl, "uClipPlane"), 1, glm::value_ptr(settings.clipPlane));
        gl.UniformMatrix4fv(mesh.location(gl, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(f.viewProjection));
        gl.UniformMatrix4fv(mesh.location(gl, "uView"), 1, GL_FALSE, glm::value_ptr(f.view));
        gl.Uniform1i(mesh.location(gl, "uOrtho"), f.ortho);
        gl.Uniform1i(mesh.location(gl, "uTexture"), 0);
        // Edges then pass the depth test where they lie on their own surface.
        if (mode == RenderMode::SolidWireframe) {
            gl.Enable(GL_POLYGON_OFFSET_FILL);
            gl.PolygonOffset(1.0f, 1.0f);
        }
        for (const Item& item : opaque)
            drawTriangles(f, *item.mesh, item.material, item.lit);

        // Translucent surfaces back to front, each one's back faces before its front faces, blended over what is
        // behind without hiding one another.
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_CULL_FACE);
        for (const Item& item : translucent) {
            gl.CullFace(GL_FRONT);
            drawTriangles(f, *item.mesh, item.material, item.lit);
            gl.CullFace(GL_BACK);
            drawTriangles(f, *item.mesh, item.material, item.lit);
        }
        gl.Disable(GL_CULL_FACE);
        gl.Disable(GL_POLYGON_OFFSET_FILL);

        useFlat();
        if (mode == RenderMode::SolidWireframe) {
            gl.DepthFunc(GL_LEQUAL);
            const glm::vec4 wire(settings.wireColor, 0.55f);
            for (const Item& item : opaque)
                drawFlat(f, *item.mesh, GL_LINES, wire, 0.0f, 1.0f);
            for (const Item& item : translucent)
                drawFlat(f, *item.mesh, GL_LINES, wire, 0.0f, 1.0f);
            gl.DepthFunc(GL_LESS);
        }
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
        for (const Item& item : lines)
            drawFlat(f, *item.mesh, GL_LINES, decorationColor(item), 0.0f, 1.0f);
        gl.Enable(GL_PROGRAM_POINT_SIZE);
        for (const Item& item : points)
            drawFlat(f, *item.mesh, GL_POINTS, decorationColor(item), 0.0f, 3.0f * dpr);
    } else {
        // Wireframe and points show everything, hidden or not, dimmed with depth so front reads from back.
        gl.Disable(GL_DEPTH_TEST);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.Enable(GL_PROGRAM_POINT_SIZE);
        useFlat();
        const glm::vec4 color(contrastingLineColor(settings), mode == RenderMode::Wireframe ? 0.7f : 0.9f);
        const GLenum primitive = mode == RenderMode::Wireframe ? GL_LINES : GL_POINTS;
        const float pointSize = 3.0f * dpr;
        for (const auto* list : {&opaque, &translucent})
            for (const Item& item : *list)
                drawFlat(f, *item.mesh, primitive, color, 0.65f, pointSize);
        for (const Item& item : lines)
            drawFlat(f, *item.mesh, GL_LINES, decorationColor(item), 0.65f, pointSize);
        for (const Item& item : points)
            drawFlat(f, *item.mesh, GL_POINTS, decorationColor(item), 0.65f, pointSize);
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
        gl.Enable(GL_DEPTH_TEST);
    }
    gl.Disable(GL_PROGRAM_POINT_SIZE);
}

void Renderer::render(const Camera& camera, const Viewport& viewport, const RenderSettings& settings,
                      std::span<const Marker> markers, unsigned framebuffer)
{
    Impl& d = *m_impl;
    if (d.released || viewport.width < 1 || viewport.height < 1)
        return;
    GladGLContext& gl = d.gl;
    if (!d.ensureTargets(viewport.width, viewport.height))
        return;
    d.lastViewport = viewport;
    d.hasFrame = true;

    // Heavy scenes while the camera moves: single-sampled, several times cheaper on a software rasterizer.
    const bool heavy = d.scene && d.sceneTriangles >= d.cacheThreshold;
    const bool fast = heavy && settings.interactive && d.samples > 0 && d.ensureFastTarget();
    GLuint target = fast ? d.fastFbo : d.drawFbo;
    gl.BindFramebuffer(GL_FRAMEBUFFER, target);
    gl.Viewport(0, 0, viewport.width, viewport.height);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_BLEND);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    if (d.samples > 0 && !fast)
        gl.Enable(GL_MULTISAMPLE);
    Impl::FrameState f;
    f.view = camera.viewMatrix();
    f.projection = camera.projectionMatrix(viewport);
    f.viewProjection = f.projection * f.view;
    f.settings = &settings;
    f.ortho = camera.projection() == Projection::Orthographic;
    f.cueRange = glm::vec2(0.0f, 1.0f);
    const bool coarsens = settings.mode == RenderMode::Textured || settings.mode == RenderMode::Solid;
    f.coarse = fast && coarsens;
    DrawWindow everything;
    f.window = &everything;
    bool showsPreview = false;  // the target holds the preview layer (then its depth may be resolved already)
    bool depthResolved = false;
    if (d.hasBounds) {
        float nearest = 1e30f, farthest = -1e30f;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? d.boundsMax.x : d.boundsMin.x, (c & 2) ? d.boundsMax.y : d.boundsMin.y,
                                   (c & 4) ? d.boundsMax.z : d.boundsMin.z);
            const float z = -(f.view * glm::vec4(corner, 1.0f)).z;
            nearest = std::min(nearest, z);
            farthest = std::max(farthest, z);
        }
        f.cueRange = glm::vec2(nearest, farthest);
    }


    // The scene layer: drawn afresh, or, for a heavy scene seen as in the last frame, copied back.
    Impl::SceneKey key{f.view,
                       f.projection,
                       viewport.width,
                       viewport.height,
                       viewport.devicePixelRatio,
                       settings.mode,
                       settings.backgroundTop,
                       settings.backgroundBottom,
                       settings.isolatedSurface,
                       settings.hiddenSurfaces,
                       settings.showDecorations,
                       settings.clipPlane,
                       settings.wireColor,
                       d.sceneGeneration};
    const bool cacheable = heavy;
    // At rest, a textured or solid layer of more than a window's triangles is drawn over several frames.
    const bool progressive = cacheable && !fast && settings.progressive && coarsens && d.refineSlice > 0 &&
                             d.sceneTriangles > d.refineSlice && d.ensureCache() && d.ensureFastTarget() &&
                             d.ensurePreview();
    if (fast) {
        d.drawSceneLayer(f, viewport, settings);
        ++d.stats.sceneDraws;
        ++d.stats.interactiveFrames;
        if (f.coarse && std::any_of(d.surfaces.begin(), d.surfaces.end(),
                                    [](const GpuMesh& m) { return m.coarseIndices > 0; }))
            ++d.stats.coarseFrames;
        d.cacheValid = false;  // the layer kept is multisampled; the next frame at rest draws it afresh
        d.refining = false;
        // The preview of the progressive frame that follows when the camera rests here.
        if (settings.progressive && coarsens && d.ensurePreview()) {
            d.copyFrame(d.fastFbo, d.previewFbo);
            d.previewKey = key;
            d.previewValid = true;
            d.previewDepthResolved = false;
            showsPreview = true;
        }
    } else if (cacheable && d.cacheValid && key == d.cacheKey) {
        d.refining = false;  // a progressive frame, complete, shown from here on
        d.copyFrame(d.cacheFbo, d.drawFbo);
        ++d.stats.reusedFrames;
        d.markerPassState();
    } else if (progressive) {
        if (!d.refining || !(key == d.refineKey)) {
            d.refining = true;
            d.refineKey = key;
            d.refined = 0;
            d.cacheValid = false;
        }
        if (!d.previewValid || !(key == d.previewKey)) {
            // Nothing to show yet for this view: first the coarse layer, single-sampled, as a moving frame.
            target = d.fastFbo;
            gl.BindFramebuffer(GL_FRAMEBUFFER, target);
            Impl::FrameState preview = f;
            preview.coarse = true;
            d.drawSceneLayer(preview, viewport, settings);
            d.copyFrame(d.fastFbo, d.previewFbo);
            d.previewKey = key;
            d.previewValid = true;
            d.previewDepthResolved = false;
            showsPreview = true;
            ++d.stats.previewFrames;
        } else {
            // Slices of the layer into the cache until this frame's time is spent (waiting for each, to know).
            gl.BindFramebuffer(GL_FRAMEBUFFER, d.cacheFbo);
            const auto start = std::chrono::steady_clock::now();
            for (;;) {
                DrawWindow window(d.refined, d.refined + d.refineSlice);
                f.window = &window;
                d.drawSceneLayer(f, viewport, settings);
                d.refined = window.end();
                if (window.finishesLayer()) {
                    // Complete. It is shown by the next frame, a reused one: copying the multisampled layer out
                    // and resolving it as well would make this the longest frame of all.
                    d.cacheValid = true;
                    d.cacheKey = key;
                    ++d.stats.sceneDraws;
                    break;
                }
                if (d.refineMilliseconds <= 0.0)
                    break;
                gl.Finish();
                if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >=
                    d.refineMilliseconds)
                    break;
            }
            ++d.stats.refineSteps;
            target = d.fastFbo;
            d.copyFrame(d.previewFbo, d.fastFbo);
            showsPreview = true;
            depthResolved = d.previewDepthResolved;  // the markers' depth: the preview's, as in the last frame
            ++d.stats.previewFrames;
            d.markerPassState();
        }
    } else {
        d.refining = false;
        d.drawSceneLayer(f, viewport, settings);
        ++d.stats.sceneDraws;
        d.cacheValid = false;
        if (cacheable && d.ensureCache()) {
            d.copyFrame(d.drawFbo, d.cacheFbo);
            d.cacheKey = std::move(key);
            d.cacheValid = true;
        }
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, target);

    const auto resolve = [&](GLbitfield buffers) {
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, target);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, d.resolveFbo);
        gl.BlitFramebuffer(0, 0, viewport.width, viewport.height, 0, 0, viewport.width, viewport.height, buffers,
                           GL_NEAREST);
        gl.BindFramebuffer(GL_FRAMEBUFFER, target);
    };
    if (!depthResolved)
        resolve(GL_DEPTH_BUFFER_BIT);
    d.previewDepthResolved = showsPreview;
    d.markers.draw(gl, {f.view, f.projection, &viewport, &settings, d.resolveDepth, camera.distance()}, markers);
    resolve(GL_COLOR_BUFFER_BIT);

    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, viewport.width, viewport.height);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(d.present.id());
    gl.Uniform1i(d.present.location(gl, "uImage"), 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, d.resolveColor);
    gl.BindVertexArray(d.emptyVao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.Enable(GL_DEPTH_TEST);
}

void Renderer::Impl::markerPassState()
{
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_CLIP_DISTANCE0);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
}

const Renderer::FrameStats& Renderer::frameStats() const { return m_impl->stats; }

bool Renderer::refining() const { return m_impl->refining; }

void Renderer::setRefineBudget(std::size_t sliceTriangles, double milliseconds)
{
    m_impl->refineSlice = sliceTriangles;
    m_impl->refineMilliseconds = milliseconds;
    m_impl->refining = false;
}

void Renderer::setSceneCacheThreshold(std::size_t triangles)
{
    m_impl->cacheThreshold = triangles;
    m_impl->cacheValid = false;
}

void Renderer::setInteractiveTriangleBudget(std::size_t triangles) { m_impl->interactiveTriangles = triangles; }

float Renderer::readDepth(int x, int y, unsigned framebuffer)
{
    Impl& d = *m_impl;
    (void)framebuffer;  // the depth of the last frame is kept in the renderer's own resolve target
    if (d.released || !d.hasFrame || !d.resolveFbo || x < 0 || y < 0 || x >= d.targetWidth || y >= d.targetHeight)
        return 1.0f;
    GLfloat depth = 1.0f;
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolveFbo);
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
    if (d.released || !d.hasFrame || w != d.targetWidth || h != d.targetHeight)
        return {};
    std::vector<std::uint8_t> pixels(std::size_t(w) * std::size_t(h) * 4);
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolveFbo);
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
    if (d.released || !d.hasFrame || w != d.targetWidth || h != d.targetHeight)
        return {};
    std::vector<float> depth(std::size_t(w) * std::size_t(h));
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.resolveFbo);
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
    for (GlProgram* p : {&d.background, &d.present, &d.mesh, &d.flat})
        p->destroy(d.gl);
    if (d.emptyVao)
        d.gl.DeleteVertexArrays(1, &d.emptyVao);
    d.emptyVao = 0;
    d.destroyTargets();
    d.hasFrame = false;
    d.released = true;
}

}  // namespace fdp::render
