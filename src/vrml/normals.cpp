#include "normals.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace fdp::vrml {

namespace {

constexpr std::uint32_t kNoFace = UINT32_MAX;
const glm::vec3 kFallbackNormal(0.0f, 0.0f, 1.0f);

bool isZero(const glm::vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

// Unit vector or zero. The rare tiny (sub-micrometre triangles) or huge vectors whose squared length would
// underflow or overflow are rescaled by their largest component first.
glm::vec3 safeNormalize(glm::vec3 v)
{
    const float len2 = glm::dot(v, v);
    if (len2 > 1e-30f && len2 < 1e30f)
        return v / std::sqrt(len2);
    const float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m > 0.0f) || !std::isfinite(m))
        return glm::vec3(0.0f);
    v /= m;
    return v / std::sqrt(glm::dot(v, v));
}

glm::vec3 triangleCross(std::span<const glm::vec3> positions, const Triangle& tri)
{
    const glm::vec3& a = positions[tri.v[0]];
    return glm::cross(positions[tri.v[1]] - a, positions[tri.v[2]] - a);
}

}  // namespace

std::vector<glm::vec3> computeCornerNormals(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                                            float creaseAngle, std::span<const std::uint32_t> faceOf)
{
    const std::size_t triCount = triangles.size();
    const std::size_t vertCount = positions.size();
    std::vector<glm::vec3> corners(triCount * 3);
    if (triCount == 0)
        return corners;

    // A faceOf that does not match the triangles is ignored rather than read out of bounds.
    const bool grouped = faceOf.size() == triCount;
    std::size_t faceCount = triCount;
    std::vector<std::uint32_t> compacted;
    std::span<const std::uint32_t> faceIds = faceOf;
    if (grouped) {
        faceCount = static_cast<std::size_t>(*std::max_element(faceOf.begin(), faceOf.end())) + 1;
        if (faceCount > 2 * triCount + 16) {
            // Sparse ids (not polygon numbers): renumber densely instead of allocating per possible id.
            std::vector<std::uint32_t> ids(faceOf.begin(), faceOf.end());
            std::sort(ids.begin(), ids.end());
            ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
            compacted.resize(triCount);
            for (std::size_t t = 0; t < triCount; ++t) {
                compacted[t] =
                    static_cast<std::uint32_t>(std::lower_bound(ids.begin(), ids.end(), faceOf[t]) - ids.begin());
            }
            faceIds = compacted;
            faceCount = ids.size();
        }
    }
    auto faceIndex = [&](std::size_t t) -> std::uint32_t {
        return grouped ? faceIds[t] : static_cast<std::uint32_t>(t);
    };
    auto valid = [&](const Triangle& tri) {
        return tri.v[0] < vertCount && tri.v[1] < vertCount && tri.v[2] < vertCount;
    };

    const bool flat = !(creaseAngle > 0.0f);
    if (flat && !grouped) {
        // The common flat case needs no per-face storage at all; at 2M triangles the allocations would cost
        // more than the arithmetic.
        for (std::size_t t = 0; t < triCount; ++t) {
            const glm::vec3 n =
                valid(triangles[t]) ? safeNormalize(triangleCross(positions, triangles[t])) : glm::vec3(0.0f);
            corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = isZero(n) ? kFallbackNormal : n;
        }
        return corners;
    }

    // The unnormalised sum of a polygon's triangle cross products is twice its area along its normal, which is
    // both the area weight and (for a non-planar polygon) its best-fit direction.
    std::vector<glm::vec3> faceSum(faceCount, glm::vec3(0.0f));
    for (std::size_t t = 0; t < triCount; ++t) {
        if (valid(triangles[t]))
            faceSum[faceIndex(t)] += triangleCross(positions, triangles[t]);
    }

    if (flat) {
        for (std::size_t t = 0; t < triCount; ++t) {
            const glm::vec3 n = safeNormalize(faceSum[faceIndex(t)]);
            corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = isZero(n) ? kFallbackNormal : n;
        }
        return corners;
    }

    // Lengths rather than unit normals: the crease test becomes dot(own, sum) > cos * length, and the sums are
    // what gets accumulated, so one vec3 and one float per face suffice.
    std::vector<float> faceLength(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f)
        faceLength[f] = glm::dot(safeNormalize(faceSum[f]), faceSum[f]);

    // Vertex -> incident triangles as one CSR array, filled in triangle order so that the triangles of one
    // polygon (which the flattener emits consecutively) are adjacent in each vertex's list.
    std::vector<std::size_t> offsets(vertCount + 1, 0);
    for (const Triangle& tri : triangles) {
        if (!valid(tri))
            continue;
        for (std::uint32_t v : tri.v)
            ++offsets[v + 1];
    }
    for (std::size_t v = 0; v < vertCount; ++v)
        offsets[v + 1] += offsets[v];
    std::vector<std::uint32_t> incident(offsets[vertCount]);
    for (std::size_t t = 0; t < triCount; ++t) {
        const Triangle& tri = triangles[t];
        if (!valid(tri))
            continue;
        for (std::uint32_t v : tri.v)
            incident[offsets[v]++] = static_cast<std::uint32_t>(t);
    }
    // The fill advanced every start to the next vertex's start; shift back.
    for (std::size_t v = vertCount; v > 0; --v)
        offsets[v] = offsets[v - 1];
    offsets[0] = 0;

    // The float comparison against cos(pi) could reject exactly opposite faces, so "fully smooth" is explicit.
    const bool smoothAll = creaseAngle >= 3.14159265f;
    const float cosCrease = std::cos(creaseAngle);

    for (std::size_t t = 0; t < triCount; ++t) {
        const Triangle& tri = triangles[t];
        const std::uint32_t f = faceIndex(t);
        const glm::vec3 own = safeNormalize(faceSum[f]);
        if (!valid(tri) || isZero(own)) {
            // No direction to compare against: the sum over "faces within the crease angle" is empty.
            corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = kFallbackNormal;
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = tri.v[k];
            glm::vec3 sum(0.0f);
            std::uint32_t lastFace = kNoFace;
            for (std::size_t e = offsets[v]; e < offsets[v + 1]; ++e) {
                const std::uint32_t f2 = faceIndex(incident[e]);
                // A polygon fanned around this vertex lists several triangles here; it is one face.
                if (f2 == lastFace)
                    continue;
                lastFace = f2;
                const glm::vec3& other = faceSum[f2];
                // VRML97: smooth across faces whose normals differ by less than the crease angle.
                if (f2 == f || smoothAll || glm::dot(own, other) > cosCrease * faceLength[f2])
                    sum += other;
            }
            const glm::vec3 n = safeNormalize(sum);
            corners[3 * t + k] = isZero(n) ? own : n;
        }
    }
    return corners;
}

}  // namespace fdp::vrml
