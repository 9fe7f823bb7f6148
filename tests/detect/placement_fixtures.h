#pragma once

// What the geometric refinement tests share: positions of points, the face size, a placement made of a truth as
// if the guide had placed every point, and a point moved off its place.

#include "assist/mesh_index.h"
#include "detect/placement.h"
#include "fdp/fdp_file.h"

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

}  // namespace fdp::detect::testing
