#pragma once

// Faces for the cloning and motion-check tests: generated faces (with triangles, as a VRML scene has them, and
// their true points, and the model generateFace made, for facegen::generateMotion) and the realistic head when
// ../shared/data has it.

#include "facegen/face_fdp.h"
#include "facegen/face_motion.h"
#include "facegen/face_generator.h"
#include "fdp/face_frame.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "motion/motion_set.h"
#include "vrml/loader.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fdp::motion::testing {

// A model with its geometry view and points; positions owned here (generated) or by the scene (loaded).
struct Face {
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<std::string> names;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    std::optional<vrml::Scene> scene;
    std::optional<facegen::FaceModel> generated;  // as generateFace made it (before any `linear`)
    ModelGeometry geometry;
    FdpFile points;

    Face() = default;
    Face(const Face&) = delete;

    glm::vec3 point(const char* id) const
    {
        const FeaturePoint* p = points.find(*parseFeaturePointId(id));
        return geometry[std::size_t(p->surface)].positions[std::size_t(p->vertex)];
    }
    int surface(const std::string& name) const
    {
        for (std::size_t s = 0; s < geometry.size(); ++s)
            if (geometry[s].name == name)
                return int(s);
        return -1;
    }
    float mouthWidth() const { return glm::length(point("8.3") - point("8.4")); }
    glm::vec3 up() const
    {
        std::map<FeaturePointId, glm::vec3> map;
        for (const FeaturePoint& p : points.points)
            map[p.id()] = geometry[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        return buildFaceFrame(map).frame->up;
    }
    void rebuildGeometry()
    {
        geometry.clear();
        for (std::size_t s = 0; s < positions.size(); ++s)
            geometry.push_back({names[s], positions[s], TriangleView::of(triangles[s])});
    }
};

// `linear` is applied to every position and point after generation (a turn and a non-uniform scale).
inline std::unique_ptr<Face> generatedFace(int variant, std::size_t vertices, const glm::mat3& linear = glm::mat3(1))
{
    facegen::FaceOptions options;
    options.variant = variant;
    options.targetVertices = vertices;
    options.normals = false;
    options.texCoords = false;
    facegen::FaceModel model = facegen::generateFace(options);
    auto face = std::make_unique<Face>();
    face->generated = model;
    for (facegen::FaceSurface& s : model.surfaces) {
        for (glm::vec3& p : s.positions)
            p = linear * p;
        face->names.push_back(s.name);
        face->positions.push_back(s.positions);
        auto& tris = face->triangles.emplace_back();
        for (const std::vector<std::uint32_t>& f : s.faces)
            for (std::size_t k = 2; k < f.size(); ++k)
                tris.push_back({f[0], f[k - 1], f[k]});
    }
    for (facegen::Landmark& l : model.landmarks)
        l.position = linear * l.position;
    face->points = facegen::toFdpFile(model, "face");
    face->rebuildGeometry();
    return face;
}

inline const std::string& headPath()
{
    static const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
    return path;
}

// The guide of the cloning tests: variant 0 at 9000 vertices with its generated motion, made once per process.
struct Source {
    std::unique_ptr<Face> face = generatedFace(0, 9000);
    MotionSet motion = facegen::generateMotion(*face->generated);
};

inline const Source& source()
{
    static const Source s;
    return s;
}

// Null when the head or its truth is absent.
inline std::unique_ptr<Face> realisticHead()
{
    if (!std::filesystem::exists(headPath()))
        return nullptr;
    vrml::LoadResult loaded = vrml::loadFile(headPath());
    const ReadResult truth = readFdpFile(std::string(FDP_TEST_DATA_DIR) + "/fdp/makehuman-head-truth.fdp");
    if (!loaded.ok() || !truth.loaded)
        return nullptr;
    auto face = std::make_unique<Face>();
    face->scene = std::move(loaded.scene);
    face->geometry = geometryOf(*face->scene);
    face->points = truth.file;
    return face;
}

// Offsets of one morph target as dense per-surface arrays (zero where it moves nothing).
inline std::vector<std::vector<glm::vec3>> dense(const MorphTarget& t, const ModelGeometry& model)
{
    std::vector<std::vector<glm::vec3>> out(model.size());
    for (std::size_t s = 0; s < model.size(); ++s)
        out[s].assign(model[s].positions.size(), glm::vec3(0.0f));
    for (const SurfaceDisplacement& d : t.surfaces)
        for (std::size_t i = 0; i < d.vertices.size(); ++i)
            out[std::size_t(d.surface)][d.vertices[i]] = d.offsets[i];
    return out;
}

}  // namespace fdp::motion::testing
