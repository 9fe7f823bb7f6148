#include "gpu_mesh.h"

#include "vrml/scene.h"

#include <algorithm>
#include <iterator>
#include <cstring>
#include <vector>

namespace fdp::render {

namespace {

struct Vertex {
    float position[3];
    float normal[3];
    float texCoord[2];
    float color[4];
};
static_assert(sizeof(Vertex) == 12 * sizeof(float));

void setVertexLayout(const GladGLContext& gl)
{
    const auto attribute = [&](GLuint index, GLint size, std::size_t offset) {
        gl.EnableVertexAttribArray(index);
        gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offset));
    };
    attribute(0, 3, offsetof(Vertex, position));
    attribute(1, 3, offsetof(Vertex, normal));
    attribute(2, 2, offsetof(Vertex, texCoord));
    attribute(3, 4, offsetof(Vertex, color));
}

// The unique edges of a triangle list as index pairs, each pair (low, high), sorted.
std::vector<std::uint32_t> uniqueEdges(const std::uint32_t* indices, std::size_t triangleCount)
{
    std::vector<std::uint64_t> keys;
    keys.reserve(triangleCount * 3);
    for (std::size_t t = 0; t < triangleCount; ++t)
        for (int e = 0; e < 3; ++e) {
            std::uint32_t a = indices[3 * t + std::size_t(e)], b = indices[3 * t + std::size_t((e + 1) % 3)];
            if (a == b)
                continue;
            if (a > b)
                std::swap(a, b);
            keys.push_back(std::uint64_t(a) << 32 | b);
        }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<std::uint32_t> pairs;
    pairs.reserve(keys.size() * 2);
    for (std::uint64_t k : keys) {
        pairs.push_back(std::uint32_t(k >> 32));
        pairs.push_back(std::uint32_t(k));
    }
    return pairs;
}

void uploadPositions(const GladGLContext& gl, GpuMesh& mesh, const std::vector<glm::vec3>& positions,
                     const std::vector<glm::vec4>* colors)
{
    gl.GenBuffers(1, &mesh.positionVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.positionVbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(glm::vec3)), positions.data(), GL_STATIC_DRAW);
    if (colors && colors->size() == positions.size()) {
        gl.GenBuffers(1, &mesh.colorVbo);
        gl.BindBuffer(GL_ARRAY_BUFFER, mesh.colorVbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(colors->size() * sizeof(glm::vec4)), colors->data(), GL_STATIC_DRAW);
        mesh.hasColors = true;
    }
    const auto bindAttributes = [&] {
        gl.BindBuffer(GL_ARRAY_BUFFER, mesh.positionVbo);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        if (mesh.colorVbo) {
            gl.BindBuffer(GL_ARRAY_BUFFER, mesh.colorVbo);
            gl.EnableVertexAttribArray(3);
            gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
        }
    };
    gl.GenVertexArrays(1, &mesh.pointVao);
    gl.BindVertexArray(mesh.pointVao);
    bindAttributes();
    mesh.points = GLsizei(positions.size());
    gl.GenVertexArrays(1, &mesh.edgeVao);
    gl.BindVertexArray(mesh.edgeVao);
    bindAttributes();
    gl.BindVertexArray(0);
}

void uploadEdges(const GladGLContext& gl, GpuMesh& mesh, const std::vector<std::uint32_t>& pairs)
{
    gl.BindVertexArray(mesh.edgeVao);
    gl.GenBuffers(1, &mesh.edgeIbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.edgeIbo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(pairs.size() * sizeof(std::uint32_t)), pairs.data(),
                  GL_STATIC_DRAW);
    mesh.edgeIndices = GLsizei(pairs.size());
    gl.BindVertexArray(0);
}

void uploadTriangles(const GladGLContext& gl, GpuMesh& mesh, const std::vector<Vertex>& vertices,
                     const std::uint32_t* indices, std::size_t indexCount)
{
    gl.GenVertexArrays(1, &mesh.triangleVao);
    gl.BindVertexArray(mesh.triangleVao);
    gl.GenBuffers(1, &mesh.triangleVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.triangleVbo);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), GL_STATIC_DRAW);
    setVertexLayout(gl);
    gl.GenBuffers(1, &mesh.triangleIbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.triangleIbo);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indexCount * sizeof(std::uint32_t)), indices, GL_STATIC_DRAW);
    mesh.triangleIndices = GLsizei(indexCount);
    gl.BindVertexArray(0);
}

// Uploads RGBA8 rows bottom first (GL's and VRML's texture origin), with mipmaps.
GLuint uploadTexture(const GladGLContext& gl, int width, int height, const std::uint8_t* bottomUpRows, bool repeatS,
                     bool repeatT)
{
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, bottomUpRows);
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, repeatS ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, repeatT ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

void inspectPixels(const std::uint8_t* rgba, std::size_t count, GpuMesh& mesh)
{
    bool grey = true, alpha = false;
    for (std::size_t i = 0; i < count; ++i, rgba += 4) {
        grey = grey && rgba[0] == rgba[1] && rgba[1] == rgba[2];
        alpha = alpha || rgba[3] != 255;
    }
    mesh.textureModulates = grey;
    mesh.textureHasAlpha = alpha;
}

}  // namespace

GpuMesh uploadSurface(const GladGLContext& gl, const vrml::Surface& surface, const TextureImage& image)
{
    GpuMesh mesh;
    const vrml::RenderMesh& r = surface.render;
    const std::size_t n = r.positionOf.size();
    std::vector<Vertex> vertices(n);
    const bool hasUv = r.texCoords.size() == n;
    const bool hasNormals = r.normals.size() == n;
    mesh.hasColors = r.colors.size() == n && n > 0;
    for (std::size_t i = 0; i < n; ++i) {
        Vertex& v = vertices[i];
        const std::uint32_t p = r.positionOf[i];
        const glm::vec3 pos = p < surface.positions.size() ? surface.positions[p] : glm::vec3(0.0f);
        std::memcpy(v.position, &pos, sizeof v.position);
        const glm::vec3 normal = hasNormals ? r.normals[i] : glm::vec3(0.0f);
        std::memcpy(v.normal, &normal, sizeof v.normal);
        const glm::vec2 uv = hasUv ? r.texCoords[i] : glm::vec2(0.0f);
        std::memcpy(v.texCoord, &uv, sizeof v.texCoord);
        const glm::vec4 color = mesh.hasColors ? r.colors[i] : glm::vec4(1.0f);
        std::memcpy(v.color, &color, sizeof v.color);
    }
    // Triangles that name a render vertex that does not exist are dropped rather than read out of bounds.
    std::vector<std::uint32_t> indices;
    indices.reserve(r.triangles.size() * 3);
    for (const vrml::Triangle& t : r.triangles)
        if (t.v[0] < n && t.v[1] < n && t.v[2] < n)
            indices.insert(indices.end(), {t.v[0], t.v[1], t.v[2]});
    uploadTriangles(gl, mesh, vertices, indices.data(), indices.size());
    const bool hadColors = mesh.hasColors;
    uploadPositions(gl, mesh, surface.positions, nullptr);
    mesh.hasColors = hadColors;

    std::vector<std::uint32_t> surfaceIndices;
    surfaceIndices.reserve(surface.triangles.size() * 3);
    const std::size_t positions = surface.positions.size();
    for (const vrml::Triangle& t : surface.triangles)
        if (t.v[0] < positions && t.v[1] < positions && t.v[2] < positions)
            surfaceIndices.insert(surfaceIndices.end(), {t.v[0], t.v[1], t.v[2]});
    uploadEdges(gl, mesh, uniqueEdges(surfaceIndices.data(), surfaceIndices.size() / 3));

    if (surface.hasTexture && hasUv) {
        const vrml::Texture& tex = surface.texture;
        if (image.width > 0 && image.height > 0 &&
            image.rgba.size() == std::size_t(image.width) * std::size_t(image.height) * 4) {
            const std::size_t stride = std::size_t(image.width) * 4;
            std::vector<std::uint8_t> flipped(image.rgba.size());
            for (int y = 0; y < image.height; ++y)
                std::memcpy(flipped.data() + stride * std::size_t(y),
                            image.rgba.data() + stride * std::size_t(image.height - 1 - y), stride);
            mesh.texture = uploadTexture(gl, image.width, image.height, flipped.data(), tex.repeatS, tex.repeatT);
            inspectPixels(image.rgba.data(), std::size_t(image.width) * std::size_t(image.height), mesh);
        } else if (tex.isPixelTexture() && tex.pixels.size() == std::size_t(tex.width) * std::size_t(tex.height) * 4) {
            mesh.texture = uploadTexture(gl, tex.width, tex.height, tex.pixels.data(), tex.repeatS, tex.repeatT);
            inspectPixels(tex.pixels.data(), std::size_t(tex.width) * std::size_t(tex.height), mesh);
        }
    }

    glm::dvec3 sum(0.0);
    for (const glm::vec3& p : surface.positions)
        sum += glm::dvec3(p);
    if (!surface.positions.empty())
        mesh.centroid = glm::vec3(sum / double(surface.positions.size()));
    mesh.translucent =
        (surface.hasMaterial && surface.material.transparency > 0.0f) || (mesh.texture && mesh.textureHasAlpha);
    return mesh;
}

GpuMesh uploadDecoration(const GladGLContext& gl, const vrml::Decoration& d)
{
    GpuMesh mesh;
    const std::size_t n = d.positions.size();
    const bool colors = d.colors.size() == n && n > 0;
    uploadPositions(gl, mesh, d.positions, colors ? &d.colors : nullptr);

    std::vector<std::uint32_t> indices;
    const std::size_t group = d.kind == vrml::DecorationKind::Lines ? 2 : 3;
    if (d.kind != vrml::DecorationKind::Points) {
        indices.reserve(d.indices.size());
        for (std::size_t i = 0; i + group <= d.indices.size(); i += group) {
            bool ok = true;
            for (std::size_t k = 0; k < group; ++k)
                ok = ok && d.indices[i + k] < n;
            if (ok)
                indices.insert(indices.end(), d.indices.begin() + std::ptrdiff_t(i),
                               d.indices.begin() + std::ptrdiff_t(i + group));
        }
    }
    if (d.kind == vrml::DecorationKind::Lines) {
        uploadEdges(gl, mesh, indices);
    } else if (d.kind == vrml::DecorationKind::Triangles) {
        std::vector<Vertex> vertices(n);
        const bool normals = d.normals.size() == n;
        for (std::size_t i = 0; i < n; ++i) {
            Vertex& v = vertices[i];
            std::memcpy(v.position, &d.positions[i], sizeof v.position);
            const glm::vec3 normal = normals ? d.normals[i] : glm::vec3(0.0f);
            std::memcpy(v.normal, &normal, sizeof v.normal);
            v.texCoord[0] = v.texCoord[1] = 0.0f;
            const glm::vec4 color = colors ? d.colors[i] : glm::vec4(1.0f);
            std::memcpy(v.color, &color, sizeof v.color);
        }
        uploadTriangles(gl, mesh, vertices, indices.data(), indices.size());
        uploadEdges(gl, mesh, uniqueEdges(indices.data(), indices.size() / 3));
    }
    glm::dvec3 sum(0.0);
    for (const glm::vec3& p : d.positions)
        sum += glm::dvec3(p);
    if (n)
        mesh.centroid = glm::vec3(sum / double(n));
    mesh.translucent = d.hasMaterial && d.material.transparency > 0.0f;
    return mesh;
}

void destroy(const GladGLContext& gl, GpuMesh& mesh)
{
    // glDelete* ignores the name 0, so objects never created need no check.
    const GLuint buffers[] = {mesh.triangleVbo, mesh.triangleIbo, mesh.positionVbo, mesh.colorVbo, mesh.edgeIbo};
    gl.DeleteBuffers(GLsizei(std::size(buffers)), buffers);
    const GLuint arrays[] = {mesh.triangleVao, mesh.pointVao, mesh.edgeVao};
    gl.DeleteVertexArrays(GLsizei(std::size(arrays)), arrays);
    gl.DeleteTextures(1, &mesh.texture);
    mesh = GpuMesh{};
}

}  // namespace fdp::render
