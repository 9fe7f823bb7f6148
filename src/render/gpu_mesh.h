#pragma once

#include "renderer.h"

#include "gl_program.h"

#include <glm/vec3.hpp>

#include <span>

namespace fdp::vrml {
struct Surface;
struct Decoration;
}  // namespace fdp::vrml

namespace fdp::render {

// The GL objects for one surface or decoration. Triangles are drawn from the render vertices (interleaved
// position, normal, texture coordinate, colour); edges and points from a separate buffer of the positions
// themselves, so that an edge split at a crease or a seam is drawn once and every numbered vertex is one point.
struct GpuMesh {
    GLuint triangleVao = 0, triangleVbo = 0, triangleIbo = 0;
    GLsizei triangleIndices = 0;
    // The coarse triangles drawn while the camera moves (mesh_lod.h): indices into the same vertex buffer.
    GLuint coarseVao = 0, coarseIbo = 0;
    GLsizei coarseIndices = 0;
    GLuint positionVbo = 0, colorVbo = 0;
    GLuint pointVao = 0;
    GLsizei points = 0;
    GLuint edgeVao = 0, edgeIbo = 0;
    GLsizei edgeIndices = 0;

    GLuint texture = 0;
    bool textureModulates = false;  // a grey texture: intensity, modulates the diffuse colour (VRML97 4.14)
    bool textureHasAlpha = false;
    bool hasColors = false;

    glm::vec3 centroid{0.0f};
    bool translucent = false;  // blended and sorted: transparency, or a texture with alpha
};

// Uploads a surface. `image` is its decoded texture (may be empty); a PixelTexture is taken from the surface.
GpuMesh uploadSurface(const GladGLContext& gl, const vrml::Surface& surface, const TextureImage& image);
// Whether the surface's vertex buffer carries texture coordinates: it has them and a texture to apply them to.
bool uploadsTexCoords(const vrml::Surface& surface);
// Adds coarse triangles (mesh_lod.h, indices into the surface's render vertices) to its uploaded mesh.
void uploadCoarseTriangles(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface,
                           const std::vector<std::uint32_t>& indices);
// Uploads a decoration: Triangles like a surface (edges from its triangles), Lines as edges, Points as points.
GpuMesh uploadDecoration(const GladGLContext& gl, const vrml::Decoration& decoration);
void destroy(const GladGLContext& gl, GpuMesh& mesh);
// Rewrites an uploaded surface's vertices with `positions` (one per surface vertex) and `renderNormals` (one per
// render vertex; empty: the surface's own normals), keeping its texture coordinates, colours and indices: the
// triangles' buffer (which the coarse triangles share) and the edges' and points' positions. For posing
// (surface_pose.h); `positions` must have the surface's vertex count.
void rewriteSurfaceVertices(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface,
                            std::span<const glm::vec3> positions, std::span<const glm::vec3> renderNormals);

}  // namespace fdp::render
