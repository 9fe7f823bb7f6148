#pragma once

// The model as the point tools see it: per surface (in the model's surface order) its name and its vertex
// positions in world space. A view, not a copy: the spans point into the caller's scene, which must outlive it.

#include "fdp/fdp_file.h"

#include <glm/vec3.hpp>

#include <span>
#include <string_view>
#include <vector>

namespace fdp {

struct SurfaceGeometry {
    std::string_view name;
    std::span<const glm::vec3> positions;
};

using ModelGeometry = std::vector<SurfaceGeometry>;

// Any scene type with `surfaces[i].name` and `surfaces[i].positions` (vrml::Scene, facegen's FaceModel).
template <typename SceneT>
ModelGeometry geometryOf(const SceneT& scene)
{
    ModelGeometry geometry;
    geometry.reserve(scene.surfaces.size());
    for (const auto& surface : scene.surfaces)
        geometry.push_back({surface.name, surface.positions});
    return geometry;
}

// One record per surface, in order, for FdpFile::surfaces: what a writer should store so that a later re-match
// knows the layout the points were placed on. Line breaks in names become spaces; trailing
// blanks are dropped (the file cannot keep them).
std::vector<FdpFile::SurfaceRecord> surfaceRecords(const ModelGeometry& model);

}  // namespace fdp
