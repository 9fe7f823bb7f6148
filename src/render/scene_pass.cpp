#include "scene_pass.h"

#include "camera.h"

#include "vrml/scene.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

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

float devicePixelRatio(const ScenePass::Frame& f) { return std::max(f.viewport->devicePixelRatio, 0.25f); }

void setLineWidth(const GladGLContext& gl, float dpr)
{
    GLfloat lineRange[2] = {1.0f, 1.0f};
    gl.GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineRange);
    gl.LineWidth(std::clamp(dpr >= 1.5f ? dpr : 1.0f, lineRange[0], lineRange[1]));
}

void enableBlending(const GladGLContext& gl)
{
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

}  // namespace

struct ScenePass::Items {
    struct Item {
        const GpuMesh* mesh;
        const vrml::Material* material;
        bool lit;
        float depth;
    };
    std::vector<Item> opaque, translucent, lines, points;
};

bool ScenePass::create(const GladGLContext& gl, std::string* error)
{
    return m_background.build(gl, "background", shaders::kFullscreenVertex, shaders::kBackgroundFragment, error) &&
           m_mesh.build(gl, "mesh", shaders::kMeshVertex, shaders::kMeshFragment, error) &&
           m_flat.build(gl, "flat", shaders::kFlatVertex, shaders::kFlatFragment, error);
}

void ScenePass::destroy(const GladGLContext& gl)
{
    for (GlProgram* p : {&m_background, &m_mesh, &m_flat})
        p->destroy(gl);
}

void ScenePass::draw(const GladGLContext& gl, const Frame& frame, const Meshes& meshes)
{
    if (frame.window->startsLayer())
        drawBackground(gl, frame);
    setLineWidth(gl, devicePixelRatio(frame));
    const Items items = collectItems(frame, meshes);

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_CLIP_DISTANCE0);
    const RenderMode mode = frame.settings->mode;
    if (mode == RenderMode::Textured || mode == RenderMode::Solid || mode == RenderMode::SolidWireframe)
        drawShaded(gl, frame, items);
    else
        drawEdgesOrPoints(gl, frame, items);
    gl.Disable(GL_PROGRAM_POINT_SIZE);
}

void ScenePass::leaveStateAsDrawn(const GladGLContext& gl)
{
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Enable(GL_CLIP_DISTANCE0);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_TRUE);
}

void ScenePass::drawBackground(const GladGLContext& gl, const Frame& frame)
{
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(m_background.id());
    gl.Uniform3fv(m_background.location(gl, "uTop"), 1, glm::value_ptr(frame.settings->backgroundTop));
    gl.Uniform3fv(m_background.location(gl, "uBottom"), 1, glm::value_ptr(frame.settings->backgroundBottom));
    gl.BindVertexArray(frame.emptyVao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

ScenePass::Items ScenePass::collectItems(const Frame& frame, const Meshes& meshes)
{
    Items items;
    const vrml::Scene* scene = meshes.scene;
    if (!scene)
        return items;
    const RenderSettings& settings = *frame.settings;
    const auto itemOf = [&](const GpuMesh& m, bool hasMaterial, const vrml::Material& material) {
        return Items::Item{&m, hasMaterial ? &material : nullptr, hasMaterial,
                           (frame.view * glm::vec4(m.centroid, 1.0f)).z};
    };
    for (std::size_t i = 0; i < meshes.surfaces.size() && i < scene->surfaces.size(); ++i) {
        if (!settings.surfaceVisible(i))
            continue;
        const vrml::Surface& s = scene->surfaces[i];
        const GpuMesh& m = meshes.surfaces[i];
        (m.translucent ? items.translucent : items.opaque).push_back(itemOf(m, s.hasMaterial, s.material));
    }
    if (settings.showDecorations && settings.isolatedSurface < 0) {
        for (std::size_t i = 0; i < meshes.decorations.size() && i < scene->decorations.size(); ++i) {
            const vrml::Decoration& deco = scene->decorations[i];
            const GpuMesh& m = meshes.decorations[i];
            const Items::Item item = itemOf(m, deco.hasMaterial, deco.material);
            if (deco.kind == vrml::DecorationKind::Triangles)
                (m.translucent ? items.translucent : items.opaque).push_back(item);
            else if (deco.kind == vrml::DecorationKind::Lines)
                items.lines.push_back(item);
            else
                items.points.push_back(item);
        }
    }
    // Farthest first; view-space z is negative in front of the camera.
    std::stable_sort(items.translucent.begin(), items.translucent.end(),
                     [](const Items::Item& a, const Items::Item& b) { return a.depth < b.depth; });
    return items;
}

void ScenePass::drawShaded(const GladGLContext& gl, const Frame& frame, const Items& items)
{
    drawSurfaces(gl, frame, items);
    useFlat(gl, frame);
    if (frame.settings->mode == RenderMode::SolidWireframe)
        drawSurfaceEdges(gl, frame, items);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    drawDecorationLinesAndPoints(gl, frame, items, 0.0f, 3.0f * devicePixelRatio(frame));
}

// Opaque surfaces, then translucent ones back to front, each one's back faces before its front faces, blended
// over what is behind without hiding one another. Leaves blending on and depth writes off.
void ScenePass::drawSurfaces(const GladGLContext& gl, const Frame& frame, const Items& items)
{
    const RenderSettings& settings = *frame.settings;
    gl.UseProgram(m_mesh.id());
    gl.Uniform4fv(m_mesh.location(gl, "uClipPlane"), 1, glm::value_ptr(settings.clipPlane));
    gl.UniformMatrix4fv(m_mesh.location(gl, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(frame.viewProjection));
    gl.UniformMatrix4fv(m_mesh.location(gl, "uView"), 1, GL_FALSE, glm::value_ptr(frame.view));
    gl.Uniform1i(m_mesh.location(gl, "uOrtho"), frame.ortho);
    gl.Uniform1i(m_mesh.location(gl, "uTexture"), 0);
    // Edges then pass the depth test where they lie on their own surface.
    if (settings.mode == RenderMode::SolidWireframe) {
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.0f, 1.0f);
    }
    for (const Items::Item& item : items.opaque)
        drawTriangles(gl, frame, *item.mesh, item.material, item.lit);

    enableBlending(gl);
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_CULL_FACE);
    for (const Items::Item& item : items.translucent) {
        gl.CullFace(GL_FRONT);
        drawTriangles(gl, frame, *item.mesh, item.material, item.lit);
        gl.CullFace(GL_BACK);
        drawTriangles(gl, frame, *item.mesh, item.material, item.lit);
    }
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
}

// Solid with wireframe: the surfaces' edges over them, with the flat program in use.
void ScenePass::drawSurfaceEdges(const GladGLContext& gl, const Frame& frame, const Items& items)
{
    gl.DepthFunc(GL_LEQUAL);
    const glm::vec4 wire(frame.settings->wireColor, 0.55f);
    for (const Items::Item& item : items.opaque)
        drawFlat(gl, frame, *item.mesh, GL_LINES, wire, 0.0f, 1.0f);
    for (const Items::Item& item : items.translucent)
        drawFlat(gl, frame, *item.mesh, GL_LINES, wire, 0.0f, 1.0f);
    gl.DepthFunc(GL_LESS);
}

// Lines and points of decorations carry their own colour (Color node, else emissive, else diffuse). Leaves
// program point size on.
void ScenePass::drawDecorationLinesAndPoints(const GladGLContext& gl, const Frame& frame, const Items& items, float cue,
                                             float pointSize)
{
    const auto colorOf = [](const Items::Item& item) {
        if (!item.material)
            return glm::vec4(1.0f);
        const vrml::Material& m = *item.material;
        const glm::vec3 c = glm::length(m.emissiveColor) > 0.0f ? m.emissiveColor : m.diffuseColor;
        return glm::vec4(c, 1.0f - m.transparency);
    };
    for (const Items::Item& item : items.lines)
        drawFlat(gl, frame, *item.mesh, GL_LINES, colorOf(item), cue, 1.0f);
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    for (const Items::Item& item : items.points)
        drawFlat(gl, frame, *item.mesh, GL_POINTS, colorOf(item), cue, pointSize);
}

// Wireframe and points show everything, hidden or not, dimmed with depth so front reads from back.
void ScenePass::drawEdgesOrPoints(const GladGLContext& gl, const Frame& frame, const Items& items)
{
    const RenderMode mode = frame.settings->mode;
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    enableBlending(gl);
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    useFlat(gl, frame);
    const glm::vec4 color(contrastingLineColor(*frame.settings), mode == RenderMode::Wireframe ? 0.7f : 0.9f);
    const GLenum primitive = mode == RenderMode::Wireframe ? GL_LINES : GL_POINTS;
    const float pointSize = 3.0f * devicePixelRatio(frame);
    for (const auto* list : {&items.opaque, &items.translucent})
        for (const Items::Item& item : *list)
            drawFlat(gl, frame, *item.mesh, primitive, color, 0.65f, pointSize);
    drawDecorationLinesAndPoints(gl, frame, items, 0.65f, pointSize);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
}

void ScenePass::useFlat(const GladGLContext& gl, const Frame& frame)
{
    gl.UseProgram(m_flat.id());
    gl.UniformMatrix4fv(m_flat.location(gl, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(frame.viewProjection));
    gl.UniformMatrix4fv(m_flat.location(gl, "uView"), 1, GL_FALSE, glm::value_ptr(frame.view));
    gl.Uniform2fv(m_flat.location(gl, "uCueRange"), 1, glm::value_ptr(frame.cueRange));
    gl.Uniform4fv(m_flat.location(gl, "uClipPlane"), 1, glm::value_ptr(frame.settings->clipPlane));
}

void ScenePass::drawTriangles(const GladGLContext& gl, const Frame& frame, const GpuMesh& m,
                              const vrml::Material* material, bool lit)
{
    if (!m.triangleVao || m.triangleIndices == 0)
        return;
    const bool coarse = frame.coarse && m.coarseIndices > 0;
    const DrawWindow::Range part = frame.window->take(std::size_t(coarse ? m.coarseIndices : m.triangleIndices) / 3);
    if (part.count == 0)
        return;
    const bool clay = frame.settings->mode != RenderMode::Textured;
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
    gl.Uniform1i(m_mesh.location(gl, "uShading"), shading);
    gl.Uniform3fv(m_mesh.location(gl, "uDiffuse"), 1, glm::value_ptr(diffuse));
    const vrml::Material defaults;
    const vrml::Material& mat = material ? *material : defaults;
    gl.Uniform1f(m_mesh.location(gl, "uAmbientIntensity"), mat.ambientIntensity);
    gl.Uniform3fv(m_mesh.location(gl, "uEmissive"), 1, glm::value_ptr(mat.emissiveColor));
    gl.Uniform3fv(m_mesh.location(gl, "uSpecular"), 1, glm::value_ptr(mat.specularColor));
    gl.Uniform1f(m_mesh.location(gl, "uShininess"), mat.shininess);
    gl.Uniform1f(m_mesh.location(gl, "uAlpha"), alpha);
    // VRML97: an RGB texture replaces the colours of a Color node; an intensity texture modulates them.
    gl.Uniform1i(m_mesh.location(gl, "uUseColor"), !clay && m.hasColors && (!textured || m.textureModulates));
    gl.Uniform1i(m_mesh.location(gl, "uUseTexture"), textured);
    gl.Uniform1i(m_mesh.location(gl, "uTextureModulates"), m.textureModulates);
    if (textured) {
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, m.texture);
    }
    gl.BindVertexArray(coarse ? m.coarseVao : m.triangleVao);
    gl.DrawElements(GL_TRIANGLES, GLsizei(3 * part.count), GL_UNSIGNED_INT,
                    reinterpret_cast<const void*>(3 * part.first * sizeof(GLuint)));
}

void ScenePass::drawFlat(const GladGLContext& gl, const Frame& frame, const GpuMesh& m, GLenum primitive,
                         const glm::vec4& color, float cue, float pointSize)
{
    const bool points = primitive == GL_POINTS;
    if (points ? m.points == 0 : m.edgeIndices == 0)
        return;
    const DrawWindow::Range part = frame.window->take(points ? std::size_t(m.points) : std::size_t(m.edgeIndices) / 2);
    if (part.count == 0)
        return;
    gl.Uniform4fv(m_flat.location(gl, "uColor"), 1, glm::value_ptr(color));
    gl.Uniform1i(m_flat.location(gl, "uUseColor"), m.colorVbo != 0);
    gl.Uniform1f(m_flat.location(gl, "uCue"), cue);
    gl.Uniform1f(m_flat.location(gl, "uPointSize"), pointSize);
    gl.Uniform1i(m_flat.location(gl, "uRoundPoints"), points);
    if (points) {
        gl.BindVertexArray(m.pointVao);
        gl.DrawArrays(GL_POINTS, GLint(part.first), GLsizei(part.count));
    } else {
        gl.BindVertexArray(m.edgeVao);
        gl.DrawElements(GL_LINES, GLsizei(2 * part.count), GL_UNSIGNED_INT,
                        reinterpret_cast<const void*>(2 * part.first * sizeof(GLuint)));
    }
}

}  // namespace fdp::render
