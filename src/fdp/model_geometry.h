#pragma once

// The model as the point tools see it: per surface (in the model's surface order) its name, its vertex
// positions in world space and its triangles. A view, not a copy: the spans point into the caller's scene, which
// must outlive it.

#include "fdp/fdp_file.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace fdp {

// The triangles of a surface without copying them and without knowing the scene's triangle type: a pointer to the
// caller's contiguous triangles and a reader generated for their type. Element types: anything with `v[3]`
// (vrml::Triangle) or indexable as `t[0..2]` (std::array<std::uint32_t, 3>). Indices are not checked here: a
// user must skip a triangle whose index is not below the surface's vertex count.
class TriangleView {
public:
    using Triangle = std::array<std::uint32_t, 3>;

    TriangleView() = default;
    template <typename T>
    static TriangleView of(std::span<const T> triangles)
    {
        TriangleView view;
        view.m_data = triangles.data();
        view.m_size = triangles.size();
        view.m_read = [](const void* data, std::size_t i) -> Triangle {
            const T& t = static_cast<const T*>(data)[i];
            if constexpr (requires { t.v[2]; })
                return {std::uint32_t(t.v[0]), std::uint32_t(t.v[1]), std::uint32_t(t.v[2])};
            else
                return {std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])};
        };
        return view;
    }
    template <typename T>
    static TriangleView of(const std::vector<T>& triangles)
    {
        return of(std::span<const T>(triangles));
    }

    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    Triangle operator[](std::size_t i) const { return m_read(m_data, i); }

private:
    const void* m_data = nullptr;
    std::size_t m_size = 0;
    Triangle (*m_read)(const void*, std::size_t) = nullptr;
};

struct SurfaceGeometry {
    // A constructor rather than an aggregate, so the older {name, positions} form stays warning-free.
    SurfaceGeometry(std::string_view name = {}, std::span<const glm::vec3> positions = {}, TriangleView triangles = {})
        : name(name), positions(positions), triangles(triangles)
    {}

    std::string_view name;
    std::span<const glm::vec3> positions;
    TriangleView triangles;  // empty when the scene type has none (facegen's FaceModel has polygons)
};

using ModelGeometry = std::vector<SurfaceGeometry>;

// Any scene type with `surfaces[i].name` and `surfaces[i].positions` (vrml::Scene, facegen's FaceModel); the
// triangles come along when its surfaces have a contiguous `triangles` (vrml::Scene), else they stay empty.
template <typename SceneT>
ModelGeometry geometryOf(const SceneT& scene)
{
    ModelGeometry geometry;
    geometry.reserve(scene.surfaces.size());
    for (const auto& surface : scene.surfaces) {
        SurfaceGeometry g{surface.name, surface.positions, {}};
        if constexpr (requires { TriangleView::of(surface.triangles); })
            g.triangles = TriangleView::of(surface.triangles);
        geometry.push_back(g);
    }
    return geometry;
}

// One record per surface, in order, for FdpFile::surfaces: what a writer should store so that a later re-match
// knows the layout the points were placed on. Line breaks in names become spaces; trailing
// blanks are dropped (the file cannot keep them).
std::vector<FdpFile::SurfaceRecord> surfaceRecords(const ModelGeometry& model);

}  // namespace fdp
