#include "normals.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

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

bool inRange(const Triangle& tri, std::size_t vertCount)
{
    return tri.v[0] < vertCount && tri.v[1] < vertCount && tri.v[2] < vertCount;
}

// The polygon of each triangle as a dense number: faceOf's when it matches the triangles and its numbers are
// dense, renumbered when they are sparse (not polygon numbers: renumbering costs less than storage per possible
// number), the triangle's own when faceOf is empty or does not match (ignored rather than read out of bounds).
class FaceNumbering {
public:
    FaceNumbering(std::span<const std::uint32_t> faceOf, std::size_t triCount)
        : m_grouped(faceOf.size() == triCount), m_count(triCount), m_ids(faceOf)
    {
        if (!m_grouped)
            return;
        m_count = static_cast<std::size_t>(*std::max_element(faceOf.begin(), faceOf.end())) + 1;
        if (m_count <= 2 * triCount + 16)
            return;
        std::vector<std::uint32_t> ids(faceOf.begin(), faceOf.end());
        std::sort(ids.begin(), ids.end());
        ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
        m_compacted.resize(triCount);
        for (std::size_t t = 0; t < triCount; ++t) {
            m_compacted[t] =
                static_cast<std::uint32_t>(std::lower_bound(ids.begin(), ids.end(), faceOf[t]) - ids.begin());
        }
        m_ids = m_compacted;
        m_count = ids.size();
    }
    FaceNumbering(const FaceNumbering&) = delete;
    FaceNumbering& operator=(const FaceNumbering&) = delete;

    // Whether triangles are grouped into polygons at all.
    bool grouped() const { return m_grouped; }
    std::size_t count() const { return m_count; }
    std::uint32_t operator()(std::size_t t) const { return m_grouped ? m_ids[t] : static_cast<std::uint32_t>(t); }

private:
    bool m_grouped;
    std::size_t m_count;
    std::vector<std::uint32_t> m_compacted;
    std::span<const std::uint32_t> m_ids;  // faceOf, or m_compacted
};

// The common flat case, each triangle its own face: no per-face storage at all; at 2M triangles the
// allocations would cost more than the arithmetic.
void flatTriangleNormals(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                         std::vector<glm::vec3>& corners)
{
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const glm::vec3 n = inRange(triangles[t], positions.size())
                                ? safeNormalize(triangleCross(positions, triangles[t]))
                                : glm::vec3(0.0f);
        corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = isZero(n) ? kFallbackNormal : n;
    }
}

// The unnormalised sum of a polygon's triangle cross products is twice its area along its normal, which is
// both the area weight and (for a non-planar polygon) its best-fit direction.
std::vector<glm::vec3> faceSums(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                                const FaceNumbering& faces)
{
    std::vector<glm::vec3> faceSum(faces.count(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        if (inRange(triangles[t], positions.size()))
            faceSum[faces(t)] += triangleCross(positions, triangles[t]);
    }
    return faceSum;
}

// Vertex -> incident triangles as one CSR array: the triangles of vertex v are incident[offsets[v]] up to
// incident[offsets[v + 1]].
struct IncidentTriangles {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> incident;
};

// Filled in triangle order, so that the triangles of one polygon (which the flattener emits consecutively) are
// adjacent in each vertex's list.
IncidentTriangles incidentTriangles(std::span<const Triangle> triangles, std::size_t vertCount)
{
    IncidentTriangles csr;
    std::vector<std::size_t>& offsets = csr.offsets;
    offsets.assign(vertCount + 1, 0);
    for (const Triangle& tri : triangles) {
        if (!inRange(tri, vertCount))
            continue;
        for (std::uint32_t v : tri.v)
            ++offsets[v + 1];
    }
    for (std::size_t v = 0; v < vertCount; ++v)
        offsets[v + 1] += offsets[v];
    csr.incident.resize(offsets[vertCount]);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        if (!inRange(tri, vertCount))
            continue;
        for (std::uint32_t v : tri.v)
            csr.incident[offsets[v]++] = static_cast<std::uint32_t>(t);
    }
    // The fill advanced every start to the next vertex's start; shift back.
    for (std::size_t v = vertCount; v > 0; --v)
        offsets[v] = offsets[v - 1];
    offsets[0] = 0;
    return csr;
}

// Each corner: the sum of the faces around its vertex within the crease angle of its own face.
void smoothCornerNormals(std::span<const Triangle> triangles, std::size_t vertCount, const FaceNumbering& faces,
                         const std::vector<glm::vec3>& faceSum, float creaseAngle, std::vector<glm::vec3>& corners)
{
    // Lengths rather than unit normals: the crease test becomes dot(own, sum) > cos * length, and the sums are
    // what gets accumulated, so one vec3 and one float per face suffice.
    std::vector<float> faceLength(faces.count());
    for (std::size_t f = 0; f < faces.count(); ++f)
        faceLength[f] = glm::dot(safeNormalize(faceSum[f]), faceSum[f]);
    const IncidentTriangles csr = incidentTriangles(triangles, vertCount);

    // The float comparison against cos(pi) could reject exactly opposite faces, so "fully smooth" is explicit.
    const bool smoothAll = creaseAngle >= 3.14159265f;
    const float cosCrease = std::cos(creaseAngle);

    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        const std::uint32_t f = faces(t);
        const glm::vec3 own = safeNormalize(faceSum[f]);
        if (!inRange(tri, vertCount) || isZero(own)) {
            // No direction to compare against: the sum over "faces within the crease angle" is empty.
            corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = kFallbackNormal;
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = tri.v[k];
            glm::vec3 sum(0.0f);
            std::uint32_t lastFace = kNoFace;
            for (std::size_t e = csr.offsets[v]; e < csr.offsets[v + 1]; ++e) {
                const std::uint32_t f2 = faces(csr.incident[e]);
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
}

}  // namespace

std::vector<glm::vec3> computeCornerNormals(std::span<const glm::vec3> positions, std::span<const Triangle> triangles,
                                            float creaseAngle, std::span<const std::uint32_t> faceOf)
{
    const std::size_t triCount = triangles.size();
    std::vector<glm::vec3> corners(triCount * 3);
    if (triCount == 0)
        return corners;
    const FaceNumbering faces(faceOf, triCount);
    const bool flat = !(creaseAngle > 0.0f);
    if (flat && !faces.grouped()) {
        flatTriangleNormals(positions, triangles, corners);
        return corners;
    }
    const std::vector<glm::vec3> faceSum = faceSums(positions, triangles, faces);
    if (flat) {
        for (std::size_t t = 0; t < triCount; ++t) {
            const glm::vec3 n = safeNormalize(faceSum[faces(t)]);
            corners[3 * t] = corners[3 * t + 1] = corners[3 * t + 2] = isZero(n) ? kFallbackNormal : n;
        }
        return corners;
    }
    smoothCornerNormals(triangles, positions.size(), faces, faceSum, creaseAngle, corners);
    return corners;
}

}  // namespace fdp::vrml
