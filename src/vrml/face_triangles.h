#pragma once

// The faces of an IndexedFaceSet as triangles, for the surface builders (surface_builder.cpp,
// per_point_surface.cpp). Internal to src/vrml.

#include "builder_support.h"
#include "triangulate.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fdp::vrml {

// At least as many triangles as the faces of `coordIndex` give: k - 2 for a face of k >= 3 corners.
inline std::size_t triangleBound(const std::vector<std::int32_t>& coordIndex)
{
    std::size_t bound = 0, run = 0;
    for (const std::int32_t v : coordIndex) {
        if (v >= 0) {
            ++run;
            continue;
        }
        bound += run > 2 ? run - 2 : 0;
        run = 0;
    }
    return bound + (run > 2 ? run - 2 : 0);
}

// The faces of `coordIndex` split into triangles: calls `emit(a, b, c, face)` with the places in coordIndex of
// each triangle's corners, wound as the surface is drawn (`flip` reverses them), and the face's number. Faces
// with a bad index or a non-finite point (`finite` is empty when every point is), and faces of fewer than three
// corners, are reported and skipped.
template <typename Emit>
void forEachTriangle(const std::vector<std::int32_t>& coordIndex, const std::vector<glm::vec3>& positions,
                     const std::vector<bool>& finite, bool convex, bool flip, WarningSink& warn,
                     SourcePos coordIndexPos, Emit&& emit)
{
    const std::size_t n = positions.size();
    std::vector<glm::vec3> polygon;
    std::vector<std::uint32_t> slots;
    std::vector<std::array<std::uint32_t, 3>> local;
    std::uint32_t face = 0;
    std::size_t k = n == 0 ? coordIndex.size() : 0;  // without points every face would be reported: say it once
    const std::int32_t* const index = coordIndex.data();
    const std::size_t size = coordIndex.size();
    const bool allFinite = finite.empty();
    while (k < size) {
        // The common face first: a triangle of points in range (a negative one fails the unsigned test) and
        // finite, ended by -1.
        if (k + 3 < size && index[k + 3] == -1) {
            const auto a = std::uint32_t(index[k]), b = std::uint32_t(index[k + 1]), c = std::uint32_t(index[k + 2]);
            if (a < n && b < n && c < n && (allFinite || (finite[a] && finite[b] && finite[c]))) {
                const auto slot = std::uint32_t(k);
                emit(slot, flip ? slot + 2 : slot + 1, flip ? slot + 1 : slot + 2, face);
                k += 4;
                ++face;
                continue;
            }
        }
        slots.clear();
        bool bad = false;
        for (; k < coordIndex.size() && coordIndex[k] >= 0; ++k)
            slots.push_back(std::uint32_t(k));
        const bool terminated = k < coordIndex.size();
        if (terminated && coordIndex[k] != -1) {
            warn.add(coordIndexPos, "face " + std::to_string(face) + " ends with " + std::to_string(coordIndex[k]) +
                                        " instead of -1; the face is skipped");
            bad = true;
        }
        ++k;
        for (std::uint32_t s : slots) {
            const std::int32_t v = coordIndex[s];
            if (std::size_t(v) >= n) {
                warn.add(coordIndexPos, "face " + std::to_string(face) + " uses vertex " + std::to_string(v) +
                                            " but the Coordinate has " + std::to_string(n) +
                                            " points; the face is skipped");
                bad = true;
                break;
            }
            if (!allFinite && !finite[std::size_t(v)])
                bad = true;
        }
        if (!bad && slots.size() == 3) {
            emit(slots[0], slots[flip ? 2 : 1], slots[flip ? 1 : 2], face);
        } else if (!bad && slots.size() > 3) {
            polygon.clear();
            for (std::uint32_t s : slots)
                polygon.push_back(positions[std::size_t(coordIndex[s])]);
            local.clear();
            triangulatePolygon(polygon, convex, local);
            for (const auto& t : local) {
                std::array<std::uint32_t, 3> tri{slots[t[0]], slots[t[1]], slots[t[2]]};
                if (flip)
                    std::swap(tri[1], tri[2]);
                emit(tri[0], tri[1], tri[2], face);
            }
        } else if (!bad && !slots.empty()) {
            warn.add(coordIndexPos, "face " + std::to_string(face) + " has " + std::to_string(slots.size()) +
                                        " vertices; a face needs at least 3 and is skipped");
        }
        ++face;
    }
}

}  // namespace fdp::vrml
