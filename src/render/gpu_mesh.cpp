#include "gpu_mesh.h"

#include "vrml/scene.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <memory>
#include <span>
#include <vector>

namespace fdp::render {

namespace {

// The triangles' vertex buffer interleaves position and normal, then the texture coordinate and the colour only
// when the mesh has them: a disabled attribute reads as its default (0, 0, 0, 1), which the shaders never use
// (uUseTexture and uUseColor are off then). 32 bytes a vertex for a textured scan instead of 48.
struct VertexLayout {
    bool texCoord = false;
    bool color = false;

    std::size_t texCoordOffset() const { return 6 * sizeof(float); }
    std::size_t colorOffset() const { return texCoordOffset() + (texCoord ? 2 * sizeof(float) : 0); }
    std::size_t stride() const { return colorOffset() + (color ? 4 * sizeof(float) : 0); }
};

void setVertexLayout(const GladGLContext& gl, const VertexLayout& layout)
{
    const auto stride = GLsizei(layout.stride());
    const auto attribute = [&](GLuint index, GLint size, std::size_t offset) {
        gl.EnableVertexAttribArray(index);
        gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
    };
    attribute(0, 3, 0);
    attribute(1, 3, 3 * sizeof(float));
    if (layout.texCoord)
        attribute(2, 2, layout.texCoordOffset());
    if (layout.color)
        attribute(3, 4, layout.colorOffset());
}

// Creates the buffer bound to `target` with `bytes` bytes that `fill(char*)` writes: straight into the mapped
// buffer (no copy in main memory, which on llvmpipe is where the buffer lives), or through a temporary when the
// driver cannot map it.
template <typename Fill>
void bufferFilledBy(const GladGLContext& gl, GLenum target, std::size_t bytes, Fill&& fill)
{
    gl.BufferData(target, GLsizeiptr(bytes), nullptr, GL_STATIC_DRAW);
    if (bytes == 0)
        return;
    if (void* mapped =
            gl.MapBufferRange(target, 0, GLsizeiptr(bytes), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT)) {
        fill(static_cast<char*>(mapped));
        if (gl.UnmapBuffer(target) == GL_TRUE)
            return;
        // The store was lost (a mode switch, per the specification): write it again the slow way.
    }
    std::vector<char> staging(bytes);
    fill(staging.data());
    gl.BufferSubData(target, 0, GLsizeiptr(bytes), staging.data());
}

// Creates an index buffer holding `indices`, bound to the vertex array bound now; returns its count for the draw.
GLsizei uploadIndices(const GladGLContext& gl, GLuint& buffer, std::span<const std::uint32_t> indices)
{
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                  GL_STATIC_DRAW);
    return GLsizei(indices.size());
}

// The unique edges of a triangle list over `vertexCount` vertices (every index below it), grouped by their low
// end: the edges of vertex v are (v, high[i]) for i in [start[v], start[v + 1]), the high ends ascending.
struct EdgeList {
    std::vector<std::uint32_t> start;
    std::unique_ptr<std::uint32_t[]> high;

    std::size_t size() const { return start.empty() ? 0 : start.back(); }
};

// A counting sort by the low end, then each vertex's few high ends sorted in place and deduplicated: linear in
// the triangles, where sorting one 64-bit key per corner took two thirds of uploading a scan.
EdgeList uniqueEdges(const std::uint32_t* indices, std::size_t triangleCount, std::size_t vertexCount)
{
    EdgeList edges;
    std::vector<std::uint32_t>& start = edges.start;
    start.assign(vertexCount + 1, 0);
    const auto forEachEdge = [&](auto&& visit) {
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint32_t* v = indices + 3 * t;
            for (int e = 0; e < 3; ++e) {
                const std::uint32_t a = v[e], b = v[e == 2 ? 0 : e + 1];
                if (a != b)
                    visit(std::min(a, b), std::max(a, b));
            }
        }
    };
    forEachEdge([&](std::uint32_t low, std::uint32_t) { ++start[low + 1]; });
    for (std::size_t v = 0; v < vertexCount; ++v)
        start[v + 1] += start[v];
    edges.high = std::make_unique_for_overwrite<std::uint32_t[]>(start[vertexCount]);
    std::uint32_t* const high = edges.high.get();
    {
        std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
        forEachEdge([&](std::uint32_t low, std::uint32_t h) { high[cursor[low]++] = h; });
    }
    // Sort and deduplicate each vertex's ends, compacting `high`; `start` then delimits the compacted runs.
    std::uint32_t kept = 0;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        std::uint32_t* const begin = high + start[v];
        std::uint32_t* const end = high + start[v + 1];
        if (end - begin > 16) {
            std::sort(begin, end);  // the centre of a fan: a pole or a convex cap
        } else {
            for (std::uint32_t* i = begin + 1; i < end; ++i)
                for (std::uint32_t* j = i; j > begin && j[-1] > j[0]; --j)
                    std::swap(j[-1], j[0]);
        }
        start[v] = kept;
        for (std::uint32_t* i = begin; i < end; ++i)
            if (i == begin || *i != i[-1])
                high[kept++] = *i;
    }
    start[vertexCount] = kept;
    return edges;
}

// The triangles' corner indices, all below `vertexCount`: the triangles themselves when every one is in range
// (no copy), else the ones that are, in `kept`. Triangles that name a vertex that does not exist are dropped
// rather than read out of bounds.
std::span<const std::uint32_t> validTriangles(const std::vector<vrml::Triangle>& triangles, std::size_t vertexCount,
                                              std::vector<std::uint32_t>& kept)
{
    static_assert(sizeof(vrml::Triangle) == 3 * sizeof(std::uint32_t));
    const auto inRange = [&](const vrml::Triangle& t) {
        return t.v[0] < vertexCount && t.v[1] < vertexCount && t.v[2] < vertexCount;
    };
    if (std::all_of(triangles.begin(), triangles.end(), inRange))
        return {triangles.empty() ? nullptr : triangles.front().v, triangles.size() * 3};
    kept.reserve(triangles.size() * 3);
    for (const vrml::Triangle& t : triangles)
        if (inRange(t))
            kept.insert(kept.end(), {t.v[0], t.v[1], t.v[2]});
    return kept;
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

// The edges as index pairs (low, high), sorted: drawn in the same order whatever the triangles' order.
void uploadEdges(const GladGLContext& gl, GpuMesh& mesh, const EdgeList& edges)
{
    gl.BindVertexArray(mesh.edgeVao);
    gl.GenBuffers(1, &mesh.edgeIbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.edgeIbo);
    bufferFilledBy(gl, GL_ELEMENT_ARRAY_BUFFER, edges.size() * 2 * sizeof(std::uint32_t), [&](char* bytes) {
        std::uint32_t* out = reinterpret_cast<std::uint32_t*>(bytes);
        for (std::size_t v = 0; v + 1 < edges.start.size(); ++v)
            for (std::uint32_t i = edges.start[v]; i < edges.start[v + 1]; ++i) {
                *out++ = std::uint32_t(v);
                *out++ = edges.high[i];
            }
    });
    mesh.edgeIndices = GLsizei(edges.size() * 2);
    gl.BindVertexArray(0);
}

// Line segments given as index pairs, as they are.
void uploadEdges(const GladGLContext& gl, GpuMesh& mesh, std::span<const std::uint32_t> pairs)
{
    gl.BindVertexArray(mesh.edgeVao);
    mesh.edgeIndices = uploadIndices(gl, mesh.edgeIbo, pairs);
    gl.BindVertexArray(0);
}

// The triangles' vertex buffer, `count` vertices that `writeVertex(i, char*)` writes in `layout`, and their
// corner indices.
template <typename WriteVertex>
void uploadTriangles(const GladGLContext& gl, GpuMesh& mesh, const VertexLayout& layout, std::size_t count,
                     WriteVertex&& writeVertex, std::span<const std::uint32_t> indices)
{
    gl.GenVertexArrays(1, &mesh.triangleVao);
    gl.BindVertexArray(mesh.triangleVao);
    gl.GenBuffers(1, &mesh.triangleVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.triangleVbo);
    const std::size_t stride = layout.stride();
    bufferFilledBy(gl, GL_ARRAY_BUFFER, count * stride, [&](char* out) {
        for (std::size_t i = 0; i < count; ++i)
            writeVertex(i, out + i * stride);
    });
    setVertexLayout(gl, layout);
    mesh.triangleIndices = uploadIndices(gl, mesh.triangleIbo, indices);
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

namespace {

VertexLayout layoutOf(const vrml::Surface& surface)
{
    const vrml::RenderMesh& r = surface.render;
    const std::size_t n = r.positionOf.size();
    VertexLayout layout;
    layout.texCoord = r.texCoords.size() == n && surface.hasTexture;
    layout.color = r.colors.size() == n && n > 0;
    return layout;
}

}  // namespace

bool uploadsTexCoords(const vrml::Surface& surface) { return layoutOf(surface).texCoord; }

// A second index buffer over the triangles' vertex buffer, with its own vertex array.
void uploadCoarseTriangles(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface,
                           const std::vector<std::uint32_t>& indices)
{
    if (indices.empty() || !mesh.triangleVbo)
        return;
    gl.GenVertexArrays(1, &mesh.coarseVao);
    gl.BindVertexArray(mesh.coarseVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.triangleVbo);
    setVertexLayout(gl, layoutOf(surface));
    mesh.coarseIndices = uploadIndices(gl, mesh.coarseIbo, indices);
    gl.BindVertexArray(0);
}

namespace {

// Writes render vertex i of `surface` in `layout`, its position taken from `positions` (the surface's own, or posed
// ones of the same count) and its normal from `normals` (one per render vertex, or empty for none).
struct SurfaceVertexWriter {
    const vrml::Surface& surface;
    VertexLayout layout;
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;

    void operator()(std::size_t i, char* v) const
    {
        const vrml::RenderMesh& r = surface.render;
        const std::uint32_t p = r.positionOf[i];
        const glm::vec3 pos = p < positions.size() ? positions[p] : glm::vec3(0.0f);
        std::memcpy(v, &pos, sizeof pos);
        const glm::vec3 normal = i < normals.size() ? normals[i] : glm::vec3(0.0f);
        std::memcpy(v + sizeof pos, &normal, sizeof normal);
        if (layout.texCoord)
            std::memcpy(v + layout.texCoordOffset(), &r.texCoords[i], sizeof(glm::vec2));
        if (layout.color)
            std::memcpy(v + layout.colorOffset(), &r.colors[i], sizeof(glm::vec4));
    }
};

std::span<const glm::vec3> ownNormals(const vrml::Surface& surface)
{
    const vrml::RenderMesh& r = surface.render;
    return r.normals.size() == r.positionOf.size() ? std::span<const glm::vec3>(r.normals)
                                                   : std::span<const glm::vec3>();
}

}  // namespace

void rewriteSurfaceVertices(const GladGLContext& gl, GpuMesh& mesh, const vrml::Surface& surface,
                            std::span<const glm::vec3> positions, std::span<const glm::vec3> renderNormals)
{
    const std::size_t n = surface.render.positionOf.size();
    if (!mesh.triangleVbo || positions.size() != surface.positions.size())
        return;
    const VertexLayout layout = layoutOf(surface);
    const SurfaceVertexWriter write{surface, layout, positions,
                                    renderNormals.size() == n ? renderNormals : ownNormals(surface)};
    const std::size_t stride = layout.stride();
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.triangleVbo);
    bufferFilledBy(gl, GL_ARRAY_BUFFER, n * stride, [&](char* out) {
        for (std::size_t i = 0; i < n; ++i)
            write(i, out + i * stride);
    });
    if (mesh.positionVbo) {
        gl.BindBuffer(GL_ARRAY_BUFFER, mesh.positionVbo);
        gl.BufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(positions.size() * sizeof(glm::vec3)), positions.data());
    }
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
}

GpuMesh uploadSurface(const GladGLContext& gl, const vrml::Surface& surface, const TextureImage& image)
{
    GpuMesh mesh;
    const vrml::RenderMesh& r = surface.render;
    const std::size_t n = r.positionOf.size();
    const bool hasUv = r.texCoords.size() == n;
    const VertexLayout layout = layoutOf(surface);
    mesh.hasColors = layout.color;
    const std::size_t positions = surface.positions.size();
    const SurfaceVertexWriter writeVertex{surface, layout, surface.positions, ownNormals(surface)};
    std::vector<std::uint32_t> kept;
    uploadTriangles(gl, mesh, layout, n, writeVertex, validTriangles(surface.renderTriangles(), n, kept));
    const bool hadColors = mesh.hasColors;
    uploadPositions(gl, mesh, surface.positions, nullptr);
    mesh.hasColors = hadColors;

    kept.clear();
    const std::span<const std::uint32_t> surfaceIndices = validTriangles(surface.triangles, positions, kept);
    uploadEdges(gl, mesh, uniqueEdges(surfaceIndices.data(), surfaceIndices.size() / 3, positions));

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
        VertexLayout layout;
        layout.color = colors;
        const bool normals = d.normals.size() == n;
        const auto writeVertex = [&](std::size_t i, char* v) {
            std::memcpy(v, &d.positions[i], sizeof(glm::vec3));
            const glm::vec3 normal = normals ? d.normals[i] : glm::vec3(0.0f);
            std::memcpy(v + sizeof(glm::vec3), &normal, sizeof normal);
            if (colors)
                std::memcpy(v + layout.colorOffset(), &d.colors[i], sizeof(glm::vec4));
        };
        uploadTriangles(gl, mesh, layout, n, writeVertex, indices);
        uploadEdges(gl, mesh, uniqueEdges(indices.data(), indices.size() / 3, n));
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
    const GLuint buffers[] = {mesh.triangleVbo, mesh.triangleIbo, mesh.coarseIbo,
                              mesh.positionVbo, mesh.colorVbo,    mesh.edgeIbo};
    gl.DeleteBuffers(GLsizei(std::size(buffers)), buffers);
    const GLuint arrays[] = {mesh.triangleVao, mesh.coarseVao, mesh.pointVao, mesh.edgeVao};
    gl.DeleteVertexArrays(GLsizei(std::size(arrays)), arrays);
    gl.DeleteTextures(1, &mesh.texture);
    mesh = GpuMesh{};
}

}  // namespace fdp::render
