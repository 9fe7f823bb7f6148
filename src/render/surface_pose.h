#pragma once

// The posed positions of a scene's surfaces (the editor's Motion panel, Renderer::setSurfacePositions): a posed
// surface's vertex buffers are rewritten in place, its normals recomputed from the posed triangles, and a surface
// set back to neutral is rewritten from the scene's own positions and normals, bit for bit. Private to src/render/.

#include "gpu_mesh.h"
#include "mesh_normals.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::vrml {
struct Scene;
}

namespace fdp::render {

class SurfacePoses {
public:
    // Rewrites `mesh`, surface `index` of the scene, with `positions`. False (nothing changed) when their count is
    // not the surface's vertex count.
    bool set(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface, std::size_t index,
             std::span<const glm::vec3> positions);
    // Every posed surface of `meshes` back to the scene's own vertices. Returns whether any was posed.
    bool reset(const GladGLContext& gl, std::vector<GpuMesh>& meshes, const vrml::Scene& scene);
    // A new scene: nothing posed, the cached neutral normals dropped.
    void clear();
    bool any() const;

private:
    std::vector<std::vector<glm::vec3>> m_neutralNormals;  // per surface, smooth per vertex; made on first pose
    std::vector<bool> m_posed;
    std::vector<glm::vec3> m_posedNormals, m_renderNormals;  // scratch, kept between slider moves
};

}  // namespace fdp::render
