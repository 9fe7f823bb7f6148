#pragma once

// Dense surfaces built in code, for the coarse-triangle (mesh_lod) tests: far more triangles than a VRML text in a
// test would comfortably hold.
#include "vrml/scene.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace fdp::render::test {

// A UV sphere of `radius` around `centre`, `rings` x `segments` quads, each two triangles, counter-clockwise seen
// from outside. One render vertex per position (the identity render mesh), normals pointing outwards.
inline vrml::Surface sphere(int rings, int segments, float radius = 1.0f, glm::vec3 centre = glm::vec3(0.0f))
{
    vrml::Surface s;
    s.name = "sphere";
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * double(r) / rings;
        for (int g = 0; g < segments; ++g) {
            const double phi = 2.0 * std::numbers::pi * double(g) / segments;
            const glm::vec3 n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                              float(std::sin(theta) * std::sin(phi)));
            s.positions.push_back(centre + radius * n);
            s.render.normals.push_back(n);
        }
    }
    const auto at = [&](int r, int g) { return std::uint32_t(r * segments + (g % segments)); };
    for (int r = 0; r < rings; ++r)
        for (int g = 0; g < segments; ++g) {
            const std::uint32_t a = at(r, g), b = at(r, g + 1), c = at(r + 1, g + 1), d = at(r + 1, g);
            if (r > 0)
                s.triangles.push_back({{a, b, c}});
            if (r + 1 < rings)
                s.triangles.push_back({{a, c, d}});
        }
    for (std::uint32_t i = 0; i < s.positions.size(); ++i)
        s.render.positionOf.push_back(i);
    s.render.triangles = s.triangles;
    return s;
}

// A square sheet in the plane y = `height`, `cells` x `cells` quads over [-1, 1] in x and z, facing +y
// (`up`) or -y. Appended to `s`: positions, triangles and identity render vertices.
inline void appendSheet(vrml::Surface& s, int cells, float height, bool up)
{
    const auto base = std::uint32_t(s.positions.size());
    for (int i = 0; i <= cells; ++i)
        for (int j = 0; j <= cells; ++j) {
            s.positions.emplace_back(-1.0f + 2.0f * float(j) / float(cells), height,
                                     -1.0f + 2.0f * float(i) / float(cells));
            s.render.normals.emplace_back(0.0f, up ? 1.0f : -1.0f, 0.0f);
            s.render.positionOf.push_back(std::uint32_t(s.positions.size() - 1));
        }
    const auto at = [&](int i, int j) { return base + std::uint32_t(i * (cells + 1) + j); };
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
            const std::uint32_t a = at(i, j), b = at(i, j + 1), c = at(i + 1, j + 1), d = at(i + 1, j);
            // Counter-clockwise seen from +y is a, d, c (z grows towards the viewer looking down -y).
            if (up) {
                s.triangles.push_back({{a, d, c}});
                s.triangles.push_back({{a, c, b}});
            } else {
                s.triangles.push_back({{a, c, d}});
                s.triangles.push_back({{a, b, c}});
            }
        }
    s.render.triangles = s.triangles;
}

}  // namespace fdp::render::test
