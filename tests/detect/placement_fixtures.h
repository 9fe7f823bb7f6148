#pragma once

// What the geometric refinement tests share: positions of points, the face size, a placement made of a truth as
// if the guide had placed every point, and a point moved off its place.

#include "assist/mesh_index.h"
#include "detect/placement.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "vrml/loader.h"

#include <filesystem>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace fdp::detect::testing {

inline glm::vec3 at(const FdpFile& file, FeaturePointId id)
{
    const FeaturePoint* p = file.find(id);
    return p ? glm::vec3(p->position.x, p->position.y, p->position.z) : glm::vec3(0.0f);
}

inline glm::vec3 at(const Placement& placement, FeaturePointId id)
{
    const PlacedPoint* p = placement.find(id);
    return p ? glm::vec3(p->point.position.x, p->point.position.y, p->point.position.z) : glm::vec3(0.0f);
}

inline float faceSize(const FdpFile& truth) { return glm::length(at(truth, {3, 5}) - at(truth, {2, 1})); }

// Every true point, as if the guide had placed it.
inline Placement placementOf(const FdpFile& truth)
{
    Placement placement;
    for (const FeaturePoint& p : truth.points)
        placement.points.push_back({p, PointSource::Guide, 0.6f, false, "from the guide face"});
    return placement;
}

// Puts `id` on the vertex of its surface nearest `to`, as a misplaced guide point.
inline void displace(Placement& placement, const assist::MeshIndex& index, FeaturePointId id, const glm::vec3& to)
{
    for (PlacedPoint& p : placement.points)
        if (p.point.id() == id) {
            const VertexRef v = index.nearestOn(p.point.surface, to);
            const glm::vec3 q = index.position(v);
            p.point.vertex = v.vertex;
            p.point.position = {q.x, q.y, q.z};
        }
}

// The realistic head of ../shared/data with its truth (tests/data), its index and face size; `here` is false when
// the head is not on this machine (the test skips), `error` says why it could not be read.
struct RealisticHead {
    RealisticHead()
    {
        const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
        here = std::filesystem::exists(path);
        if (!here)
            return;
        load = vrml::loadFile(path);
        const ReadResult read = readFdpFile(std::string(FDP_TEST_DATA_DIR) + "/fdp/makehuman-head-truth.fdp");
        if (!load.ok() || !read.loaded) {
            error = load.ok() ? "the truth could not be read" : load.errorMessage();
            return;
        }
        truth = read.file;
        geometry = geometryOf(*load.scene);
        index.emplace(geometry);
        size = faceSize(truth);
    }
    bool ok() const { return index.has_value(); }

    bool here = false;
    std::string error;
    vrml::LoadResult load;
    ModelGeometry geometry;
    FdpFile truth;
    std::optional<assist::MeshIndex> index;
    float size = 0.0f;
};

}  // namespace fdp::detect::testing
