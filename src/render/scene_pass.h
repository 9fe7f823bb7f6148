#pragma once

// The scene layer: the background gradient and the scene's surfaces and decorations, in the render mode's style.
// Private to src/render/.
#include "draw_window.h"
#include "gl_program.h"
#include "gpu_mesh.h"
#include "render_settings.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <span>
#include <string>

namespace fdp::vrml {
struct Scene;
struct Material;
}  // namespace fdp::vrml

namespace fdp::render {

struct Viewport;

class ScenePass {
public:
    bool create(const GladGLContext& gl, std::string* error);
    void destroy(const GladGLContext& gl);

    struct Frame {
        glm::mat4 view{1.0f}, projection{1.0f}, viewProjection{1.0f};
        const Viewport* viewport = nullptr;
        const RenderSettings* settings = nullptr;
        bool ortho = false;
        glm::vec2 cueRange{0.0f, 1.0f};  // view-space distances of the scene's nearest and farthest bounds
        bool coarse = false;             // draw surfaces' coarse triangles where they have them
        DrawWindow* window = nullptr;    // the part of the layer to draw
        GLuint emptyVao = 0;             // for the background's full-screen triangle
    };
    // What is drawn: the scene (for the materials and decoration kinds) and its uploaded meshes, by index.
    struct Meshes {
        const vrml::Scene* scene = nullptr;
        std::span<const GpuMesh> surfaces;
        std::span<const GpuMesh> decorations;
    };

    // Background and meshes into the bound target, or the part of them in frame.window; leaves depth test
    // (GL_LESS), clip distance 0 and depth writes on, blending off.
    void draw(const GladGLContext& gl, const Frame& frame, const Meshes& meshes);
    // The state the marker pass expects, as draw() leaves it, for a layer copied in instead of drawn.
    static void leaveStateAsDrawn(const GladGLContext& gl);

private:
    struct Items;  // the visible meshes, by how they are drawn
    static Items collectItems(const Frame& frame, const Meshes& meshes);
    void drawBackground(const GladGLContext& gl, const Frame& frame);
    void drawShaded(const GladGLContext& gl, const Frame& frame, const Items& items);
    void drawSurfaces(const GladGLContext& gl, const Frame& frame, const Items& items);
    void drawSurfaceEdges(const GladGLContext& gl, const Frame& frame, const Items& items);
    void drawDecorationLinesAndPoints(const GladGLContext& gl, const Frame& frame, const Items& items, float cue,
                                      float pointSize);
    void drawEdgesOrPoints(const GladGLContext& gl, const Frame& frame, const Items& items);
    void useFlat(const GladGLContext& gl, const Frame& frame);
    void drawTriangles(const GladGLContext& gl, const Frame& frame, const GpuMesh& m, const vrml::Material* material,
                       bool lit);
    void drawFlat(const GladGLContext& gl, const Frame& frame, const GpuMesh& m, GLenum primitive,
                  const glm::vec4& color, float cue, float pointSize);

    GlProgram m_background, m_mesh, m_flat;
};

}  // namespace fdp::render
