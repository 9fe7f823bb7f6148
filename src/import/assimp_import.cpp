#include "assimp_import.h"

#include "assimp_material.h"
#include "mesh_numbering.h"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>
#include <optional>
#include <stdexcept>
#include <system_error>

// Debian builds Assimp with its internal checks on, and a failed check aborts the process. Defined here, the
// handler interposes on the library's (it calls it through the PLT) and turns the failure into an exception,
// which Importer::ReadFile catches and reports as a read error: a hostile file cannot take the editor down.
namespace Assimp {
void aiAssertViolation(const char* expression, const char* file, int line)
{
    throw std::runtime_error(std::string("Assimp's internal check '") + expression + "' failed (" + file + ":" +
                             std::to_string(line) + ")");
}
}  // namespace Assimp

namespace fdp::import {

namespace {

using vrml::Diagnostic;
using vrml::Severity;

class ProgressRelay : public Assimp::ProgressHandler {
public:
    explicit ProgressRelay(const std::function<bool(double)>& report) : m_report(report) {}

    // Assimp reports fractions (0..1) from its reading and post-processing steps, or -1 when it cannot say.
    bool Update(float fraction) override
    {
        if (!m_report || m_cancelled)
            return !m_cancelled;
        m_cancelled = !m_report(std::clamp(double(fraction) * 0.9, 0.0, 0.9));
        return !m_cancelled;
    }
    bool cancelled() const { return m_cancelled; }

private:
    std::function<bool(double)> m_report;
    bool m_cancelled = false;
};

// Some readers (PLY in Assimp 5.2) mark triangle meshes as polygon meshes, which trips the triangulation's check;
// the face sizes say what the mesh holds.
void recomputePrimitiveTypes(aiScene& scene)
{
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        aiMesh* mesh = scene.mMeshes[m];
        if (!mesh || !mesh->mFaces)
            continue;
        unsigned types = 0;
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const unsigned n = mesh->mFaces[f].mNumIndices;
            types |= n == 1   ? aiPrimitiveType_POINT
                     : n == 2 ? aiPrimitiveType_LINE
                     : n == 3 ? aiPrimitiveType_TRIANGLE
                              : aiPrimitiveType_POLYGON;
        }
        mesh->mPrimitiveTypes = types;
    }
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Walks the node tree depth-first and turns each mesh reference into a surface (triangles) or a decoration
// (lines, points), as the VRML flattener does for Shapes.
class SceneBuilder {
public:
    SceneBuilder(const aiScene& scene, const std::string& path, const vrml::LoadOptions& options, vrml::Scene& out,
                 vrml::Diagnostics& diagnostics)
        : m_scene(scene), m_path(path), m_options(options), m_out(out), m_diagnostics(diagnostics)
    {}

    // False after an error diagnostic (a limit, a bad number) or a cancel.
    bool build()
    {
        visit(*m_scene.mRootNode, aiMatrix4x4(), 0);
        return !m_failed;
    }
    bool cancelled() const { return m_cancelled; }

private:
    void fail(const std::string& message)
    {
        if (!m_failed)
            m_diagnostics.push_back({Severity::Error, m_path, {}, message});
        m_failed = true;
    }

    void visit(const aiNode& node, const aiMatrix4x4& parent, int depth)
    {
        if (m_failed)
            return;
        if (depth > m_options.limits.maxNodeDepth)
            return fail("the node hierarchy is nested deeper than " + std::to_string(m_options.limits.maxNodeDepth) +
                        " levels");
        const aiMatrix4x4 world = parent * node.mTransformation;
        for (unsigned k = 0; k < node.mNumMeshes && !m_failed; ++k) {
            const unsigned index = node.mMeshes[k];
            if (index >= m_scene.mNumMeshes || !m_scene.mMeshes[index])
                continue;
            addMesh(*m_scene.mMeshes[index], world, nameOf(node, *m_scene.mMeshes[index], k));
        }
        for (unsigned c = 0; c < node.mNumChildren && !m_failed; ++c)
            if (node.mChildren[c])
                visit(*node.mChildren[c], world, depth + 1);
    }

    // The node's name (what the artist named the object); the mesh's name when the node carries several meshes
    // (one per material in most importers) or has no name itself.
    std::string nameOf(const aiNode& node, const aiMesh& mesh, unsigned k) const
    {
        const std::string nodeName = node.mName.C_Str();
        const std::string meshName = mesh.mName.C_Str();
        if (node.mNumMeshes == 1 && !nodeName.empty())
            return nodeName;
        if (!meshName.empty() && meshName != nodeName)
            return node.mNumMeshes == 1 || nodeName.empty() ? meshName : nodeName + "_" + meshName;
        if (!nodeName.empty())
            return nodeName + "_" + std::to_string(k + 1);
        return "surface " + std::to_string(m_out.surfaces.size());
    }

    bool checkLimits(const aiMesh& mesh)
    {
        m_worldVertices += mesh.mNumVertices;
        if (m_worldVertices > m_options.limits.maxWorldVertices) {
            fail("the model has more than " + std::to_string(m_options.limits.maxWorldVertices) +
                 " vertices; fdpedit stops there");
            return false;
        }
        if (++m_instances > m_options.limits.maxShapeInstances) {
            fail("the model has more than " + std::to_string(m_options.limits.maxShapeInstances) + " mesh instances");
            return false;
        }
        if (m_options.progress && !m_options.progress(0.9)) {
            m_cancelled = true;
            fail("loading was cancelled");
            return false;
        }
        return true;
    }

    std::optional<std::vector<glm::vec3>> worldPositions(const aiMesh& mesh, const aiMatrix4x4& world,
                                                         const std::string& name)
    {
        std::vector<glm::vec3> positions(mesh.mNumVertices);
        for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
            const aiVector3D p = world * mesh.mVertices[i];
            positions[i] = {p.x, p.y, p.z};
            if (!finite(positions[i])) {
                fail("vertex " + std::to_string(i) + " of mesh '" + name +
                     "' has a coordinate that is not a finite number (in the file or after its transform)");
                return std::nullopt;
            }
        }
        return positions;
    }

    void addMesh(const aiMesh& mesh, const aiMatrix4x4& world, const std::string& name)
    {
        if (!checkLimits(mesh))
            return;
        std::optional<std::vector<glm::vec3>> positions = worldPositions(mesh, world, name);
        if (!positions)
            return;
        const aiMaterial* material =
            mesh.mMaterialIndex < m_scene.mNumMaterials ? m_scene.mMaterials[mesh.mMaterialIndex] : nullptr;
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            return addDecoration(mesh, std::move(*positions), material, name);

        // A mirroring transform turns the winding around; swapping two corners keeps the front faces in front.
        const bool mirrored = world.Determinant() < 0.0f;
        std::vector<vrml::Triangle> triangles;
        triangles.reserve(mesh.mNumFaces);
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            vrml::Triangle t{{face.mIndices[0], face.mIndices[1], face.mIndices[2]}};
            if (mirrored)
                std::swap(t.v[1], t.v[2]);
            triangles.push_back(t);
        }
        std::vector<glm::vec3> normals;
        if (mesh.mNormals) {
            aiMatrix3x3 normalMatrix(world);
            normalMatrix.Inverse().Transpose();
            normals.resize(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
                const aiVector3D n = normalMatrix * mesh.mNormals[i];
                const glm::vec3 v(n.x, n.y, n.z);
                const float length = glm::length(v);
                normals[i] = std::isfinite(length) && length > 0.0f ? v / length : glm::vec3(0.0f, 0.0f, 1.0f);
            }
        }
        std::vector<glm::vec2> uvs;
        if (mesh.mTextureCoords[0]) {
            uvs.resize(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i)
                uvs[i] = {mesh.mTextureCoords[0][i].x, mesh.mTextureCoords[0][i].y};
        }
        std::vector<glm::vec4> colors;
        if (mesh.mColors[0]) {
            colors.resize(mesh.mNumVertices);
            for (unsigned i = 0; i < mesh.mNumVertices; ++i)
                colors[i] = {mesh.mColors[0][i].r, mesh.mColors[0][i].g, mesh.mColors[0][i].b, mesh.mColors[0][i].a};
        }

        vrml::Surface surface;
        surface.name = name;
        // Meshes from modelling tools are often open or inconsistently wound: draw both sides, as those tools do.
        surface.solid = false;
        numberSurface({*positions, normals, uvs, colors, triangles}, surface);
        if (material) {
            surface.hasMaterial = true;
            surface.material = materialOf(*material);
            surface.hasTexture = textureOf(m_scene, *material, m_path, surface.texture, m_diagnostics);
            if (surface.hasTexture && uvs.empty()) {
                m_diagnostics.push_back(
                    {Severity::Warning,
                     m_path,
                     {},
                     "surface '" + name + "' has a texture but no texture coordinates; it is drawn untextured"});
                surface.hasTexture = false;
                surface.texture = {};
            }
        }
        m_out.surfaces.push_back(std::move(surface));
    }

    void addDecoration(const aiMesh& mesh, std::vector<glm::vec3> positions, const aiMaterial* material,
                       const std::string& name)
    {
        vrml::Decoration d;
        const bool lines = mesh.mPrimitiveTypes & aiPrimitiveType_LINE;
        d.kind = lines ? vrml::DecorationKind::Lines : vrml::DecorationKind::Points;
        d.nodeType = lines ? "IndexedLineSet" : "PointSet";
        d.name = name;
        d.positions = std::move(positions);
        if (lines)
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                if (mesh.mFaces[f].mNumIndices == 2)
                    d.indices.insert(d.indices.end(), mesh.mFaces[f].mIndices, mesh.mFaces[f].mIndices + 2);
        if (material) {
            d.hasMaterial = true;
            d.material = materialOf(*material);
        }
        m_out.decorations.push_back(std::move(d));
    }

    const aiScene& m_scene;
    const std::string& m_path;
    const vrml::LoadOptions& m_options;
    vrml::Scene& m_out;
    vrml::Diagnostics& m_diagnostics;
    std::size_t m_worldVertices = 0;
    std::size_t m_instances = 0;
    bool m_failed = false;
    bool m_cancelled = false;
};

vrml::LoadResult failure(const std::string& path, const std::string& message, bool cancelled = false)
{
    vrml::LoadResult result;
    result.diagnostics.push_back({Severity::Error, path, {}, message});
    result.cancelled = cancelled;
    return result;
}

}  // namespace

vrml::LoadResult loadWithAssimp(const std::string& path, const vrml::LoadOptions& options)
{
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return failure(path, "cannot open the file: No such file or directory");
    if (!std::filesystem::is_regular_file(path, ec))
        return failure(path, "cannot open the file: it is not a regular file");
    try {
        Assimp::Importer importer;
        auto* progress = new ProgressRelay(options.progress);
        importer.SetProgressHandler(progress);  // the importer owns and deletes it
        importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
        const unsigned steps = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                               aiProcess_ValidateDataStructure;
        const aiScene* read = importer.ReadFile(path, 0);
        if (read && !progress->cancelled()) {
            recomputePrimitiveTypes(*const_cast<aiScene*>(read));
            read = importer.ApplyPostProcessing(steps);
        }
        if (progress->cancelled())
            return failure(path, "loading was cancelled", true);
        if (!read || !read->mRootNode) {
            const std::string why = importer.GetErrorString();
            return failure(path,
                           "cannot read the model: " + (why.empty() ? std::string("Assimp gave no reason") : why));
        }
        vrml::LoadResult result;
        vrml::Scene scene;
        scene.sourcePath = path;
        SceneBuilder builder(*read, path, options, scene, result.diagnostics);
        if (!builder.build()) {
            result.cancelled = builder.cancelled();
            return result;
        }
        if (scene.surfaces.empty())
            result.diagnostics.push_back({Severity::Warning, path, {}, "the model has no triangle meshes"});
        if (options.progress)
            options.progress(1.0);
        result.scene = std::move(scene);
        return result;
    } catch (const std::bad_alloc&) {
        return failure(path, "cannot read the model: not enough memory");
    } catch (const std::exception& e) {
        return failure(path, std::string("cannot read the model: ") + e.what());
    }
}

}  // namespace fdp::import
