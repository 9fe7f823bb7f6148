#pragma once

// GL helpers shared by the renderer's passes. Private to src/render/: the only place with GL calls.
#include <glad/gl.h>

#include <string>
#include <unordered_map>

namespace fdp::render {

// A linked shader program and a cache of its uniform locations.
class GlProgram {
public:
    // Compiles and links; returns false with the compiler's log in `error`.
    bool build(const GladGLContext& gl, const char* name, const char* vertexSource, const char* fragmentSource,
               std::string* error);
    void destroy(const GladGLContext& gl);

    GLuint id() const { return m_id; }
    GLint location(const GladGLContext& gl, const char* uniform);

private:
    GLuint m_id = 0;
    std::unordered_map<std::string, GLint> m_locations;
};

// The shader sources (GLSL 330 core), one pair per pass.
namespace shaders {
extern const char* const kFullscreenVertex;
extern const char* const kBackgroundFragment;
extern const char* const kPresentFragment;
extern const char* const kMeshVertex;
extern const char* const kMeshFragment;
extern const char* const kFlatVertex;
extern const char* const kFlatFragment;
extern const char* const kMarkerVertex;
extern const char* const kMarkerFragment;
extern const char* const kLabelVertex;
extern const char* const kLabelFragment;
}  // namespace shaders

}  // namespace fdp::render
