#include "marker_pass.h"

#include "camera.h"
#include "label_font.h"
#include "marker_depth.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <iterator>
#include <cmath>
#include <vector>

namespace fdp::render {

namespace {

struct MarkerInstance {
    float center[3];
    float color[4];
    float kind;
    float look[4];  // scale of the size, halo (0 or 1), dim (0..1): MarkerLook; on top (0 or 1): Marker::onTop
};

struct GlyphInstance {
    float anchor[3];
    float offset[2];
    float glyph;
    float look[3];  // its marker's radius (device pixels), for the same visibility test; its marker's dim, on top
};

glm::vec4 colorOf(const MarkerStyle& style, MarkerKind kind)
{
    switch (kind) {
        case MarkerKind::Defined: return style.defined;
        case MarkerKind::Current: return style.current;
        case MarkerKind::Candidate: return style.candidate;
        case MarkerKind::Attention: return style.attention;
        case MarkerKind::Hover: return style.hover;
        case MarkerKind::Ghost: return style.ghost;
        case MarkerKind::LipUpper: return style.lipUpper;
        case MarkerKind::LipLower: return style.lipLower;
        case MarkerKind::LipDoubtful: return style.lipDoubtful;
        case MarkerKind::Selected: return style.selected;
    }
    return style.defined;
}

// Drawn after the others so that they sit on top where markers overlap.
// The light ring outside the front marker's outline, device-independent pixels.
constexpr float kHaloWidth = 1.75f;

int layer(MarkerKind kind)
{
    switch (kind) {
        case MarkerKind::LipUpper:
        case MarkerKind::LipLower: return -2;
        case MarkerKind::LipDoubtful: return -1;
        case MarkerKind::Selected: return 6;
        case MarkerKind::Ghost: return 0;
        case MarkerKind::Defined: return 1;
        case MarkerKind::Attention: return 2;
        case MarkerKind::Candidate: return 3;
        case MarkerKind::Current: return 4;
        case MarkerKind::Hover: return 5;
    }
    return 1;
}

}  // namespace

bool MarkerPass::create(const GladGLContext& gl, std::string* error)
{
    if (!m_markerProgram.build(gl, "marker", shaders::kMarkerVertex, shaders::kMarkerFragment, error) ||
        !m_labelProgram.build(gl, "label", shaders::kLabelVertex, shaders::kLabelFragment, error))
        return false;

    // One attribute of a per-instance vertex layout.
    const auto instanced = [&gl](GLuint index, GLint size, GLsizei stride, std::size_t offset) {
        gl.EnableVertexAttribArray(index);
        gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
        gl.VertexAttribDivisor(index, 1);
    };
    gl.GenVertexArrays(1, &m_markerVao);
    gl.GenBuffers(1, &m_markerVbo);
    gl.BindVertexArray(m_markerVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m_markerVbo);
    instanced(0, 3, sizeof(MarkerInstance), offsetof(MarkerInstance, center));
    instanced(1, 4, sizeof(MarkerInstance), offsetof(MarkerInstance, color));
    instanced(2, 1, sizeof(MarkerInstance), offsetof(MarkerInstance, kind));
    instanced(3, 4, sizeof(MarkerInstance), offsetof(MarkerInstance, look));

    gl.GenVertexArrays(1, &m_labelVao);
    gl.GenBuffers(1, &m_labelVbo);
    gl.BindVertexArray(m_labelVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m_labelVbo);
    instanced(0, 3, sizeof(GlyphInstance), offsetof(GlyphInstance, anchor));
    instanced(1, 2, sizeof(GlyphInstance), offsetof(GlyphInstance, offset));
    instanced(2, 1, sizeof(GlyphInstance), offsetof(GlyphInstance, glyph));
    instanced(3, 3, sizeof(GlyphInstance), offsetof(GlyphInstance, look));
    gl.BindVertexArray(0);

    const font::Atlas atlas = font::buildAtlas();
    gl.GenTextures(1, &m_atlas);
    gl.BindTexture(GL_TEXTURE_2D, m_atlas);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width, atlas.height, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.pixels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return true;
}

void MarkerPass::destroy(const GladGLContext& gl)
{
    m_markerProgram.destroy(gl);
    m_labelProgram.destroy(gl);
    const GLuint buffers[] = {m_markerVbo, m_labelVbo};  // glDelete* ignores the name 0
    gl.DeleteBuffers(GLsizei(std::size(buffers)), buffers);
    const GLuint arrays[] = {m_markerVao, m_labelVao};
    gl.DeleteVertexArrays(GLsizei(std::size(arrays)), arrays);
    gl.DeleteTextures(1, &m_atlas);
    m_markerVao = m_markerVbo = m_labelVao = m_labelVbo = m_atlas = 0;
}

namespace {

// Back to front by layer, then by depth, so that overlapping markers blend in order. The front marker of the
// hover cluster goes over the other point markers whatever their kind, under the candidate and the ring.
std::vector<std::size_t> drawOrder(std::span<const Marker> markers, const std::vector<MarkerLook>& looks,
                                   const glm::mat4& view)
{
    const auto layerOf = [&](std::size_t i) {
        return looks[i].front ? 2 * layer(MarkerKind::Attention) + 1 : 2 * layer(markers[i].kind);
    };
    std::vector<std::size_t> order(markers.size());
    std::vector<float> depth(markers.size());
    for (std::size_t i = 0; i < markers.size(); ++i) {
        order[i] = i;
        depth[i] = (view * glm::vec4(markers[i].position, 1.0f)).z;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const int la = layerOf(a), lb = layerOf(b);
        return la != lb ? la < lb : depth[a] < depth[b];
    });
    return order;
}

std::vector<MarkerInstance> markerInstances(std::span<const Marker> markers, const std::vector<std::size_t>& order,
                                            const std::vector<MarkerLook>& looks, const MarkerStyle& style)
{
    std::vector<MarkerInstance> instances;
    instances.reserve(markers.size());
    for (std::size_t i : order) {
        const Marker& m = markers[i];
        const glm::vec4 c = colorOf(style, m.kind);
        const MarkerLook& l = looks[i];
        instances.push_back({{m.position.x, m.position.y, m.position.z},
                             {c.r, c.g, c.b, c.a},
                             float(m.kind),
                             {l.scale, l.halo ? 1.0f : 0.0f, l.dim, m.onTop ? 1.0f : 0.0f}});
    }
    return instances;
}

// Labels right of the marker, centred on it vertically, `scale` device pixels to a font pixel.
std::vector<GlyphInstance> labelGlyphs(std::span<const Marker> markers, const std::vector<std::size_t>& order,
                                       const std::vector<MarkerLook>& looks, float radius, float dpr, float scale)
{
    std::vector<GlyphInstance> glyphs;
    for (std::size_t i : order) {
        const Marker& m = markers[i];
        if (m.label.empty() || m.kind == MarkerKind::Hover)
            continue;
        const float r = radius * looks[i].scale;
        const float halo = looks[i].halo ? kHaloWidth * dpr : 0.0f;
        float x = std::round(markerReach(m.kind, r, dpr) + halo + 2.0f * dpr);
        const float y = std::round(-0.5f * font::kCellHeight * scale);
        for (char ch : m.label) {
            const int g = font::glyphIndex(ch);
            if (g >= 0 && ch != ' ')
                glyphs.push_back({{m.position.x, m.position.y, m.position.z},
                                  {x - scale, y},
                                  float(g),
                                  {r, looks[i].dim, m.onTop ? 1.0f : 0.0f}});
            x += font::kAdvance * scale;
        }
    }
    return glyphs;
}

// One instanced draw of the quads of `instances`, through the vertex array whose per-instance buffer is `vbo`.
template <typename Instance>
void drawInstances(const GladGLContext& gl, GLuint vao, GLuint vbo, const std::vector<Instance>& instances)
{
    gl.BindVertexArray(vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances.size() * sizeof(Instance)), instances.data(), GL_STREAM_DRAW);
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(instances.size()));
}

}  // namespace

void MarkerPass::draw(const GladGLContext& gl, const Frame& frame, std::span<const Marker> markers)
{
    if (markers.empty())
        return;
    const Viewport& viewport = *frame.viewport;
    const RenderSettings& settings = *frame.settings;
    const float dpr = std::max(viewport.devicePixelRatio, 0.25f);
    const float radius = 0.5f * std::max(settings.markers.size, 1.0f) * dpr;

    const std::vector<MarkerLook> looks =
        markerLooks(markers, MarkerView{frame.view, frame.projection, frame.targetDepth}, viewport, settings.markers);
    const std::vector<std::size_t> order = drawOrder(markers, looks, frame.view);
    const std::vector<MarkerInstance> instances = markerInstances(markers, order, looks, settings.markers);
    // Integer scaling keeps the pixel font crisp.
    const float scale = std::max(1.0f, std::round(dpr));
    const std::vector<GlyphInstance> glyphs =
        settings.markers.labels ? labelGlyphs(markers, order, looks, radius, dpr, scale) : std::vector<GlyphInstance>{};

    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.DepthMask(GL_FALSE);
    gl.Disable(GL_DEPTH_TEST);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, frame.sceneDepth);
    gl.ActiveTexture(GL_TEXTURE0);

    useMarkerProgram(gl, frame, radius, dpr);
    drawInstances(gl, m_markerVao, m_markerVbo, instances);
    if (!glyphs.empty()) {
        useLabelProgram(gl, frame, scale, dpr);
        gl.BindTexture(GL_TEXTURE_2D, m_atlas);
        drawInstances(gl, m_labelVao, m_labelVbo, glyphs);
        gl.BindTexture(GL_TEXTURE_2D, 0);
    }
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.ActiveTexture(GL_TEXTURE0);

    gl.BindVertexArray(0);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
}

void MarkerPass::useProgram(const GladGLContext& gl, GlProgram& program, const Frame& frame)
{
    gl.UseProgram(program.id());
    const glm::mat4 viewProjection = frame.projection * frame.view;
    gl.UniformMatrix4fv(program.location(gl, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    gl.UniformMatrix4fv(program.location(gl, "uView"), 1, GL_FALSE, glm::value_ptr(frame.view));
    gl.UniformMatrix4fv(program.location(gl, "uProjection"), 1, GL_FALSE, glm::value_ptr(frame.projection));
    gl.Uniform2f(program.location(gl, "uViewport"), float(frame.viewport->width), float(frame.viewport->height));
    gl.Uniform1i(program.location(gl, "uSceneDepth"), 1);
    gl.Uniform1f(program.location(gl, "uHiddenOpacity"), frame.settings->xray ? 0.55f : 0.0f);
}

void MarkerPass::useMarkerProgram(const GladGLContext& gl, const Frame& frame, float radius, float dpr)
{
    const float pulse = frame.settings->pulsePhase;
    useProgram(gl, m_markerProgram, frame);
    gl.Uniform1f(m_markerProgram.location(gl, "uRadius"), radius);
    gl.Uniform1f(m_markerProgram.location(gl, "uDpr"), dpr);
    gl.Uniform1f(m_markerProgram.location(gl, "uPulse"), pulse - std::floor(pulse));
    gl.Uniform1f(m_markerProgram.location(gl, "uHaloWidth"), kHaloWidth);
}

void MarkerPass::useLabelProgram(const GladGLContext& gl, const Frame& frame, float scale, float dpr)
{
    useProgram(gl, m_labelProgram, frame);
    gl.Uniform2f(m_labelProgram.location(gl, "uCell"), float(font::kCellWidth), float(font::kCellHeight));
    gl.Uniform1f(m_labelProgram.location(gl, "uScale"), scale);
    gl.Uniform1f(m_labelProgram.location(gl, "uDpr"), dpr);
    gl.Uniform3f(m_labelProgram.location(gl, "uTextColor"), 0.96f, 0.96f, 0.94f);
    gl.Uniform1i(m_labelProgram.location(gl, "uAtlas"), 0);
}

}  // namespace fdp::render
