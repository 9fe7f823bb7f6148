// Tests of the pure-geometry parts of the VRML library: polygon triangulation, crease-angle normals and the
// tessellated primitives.

#include "vrml/normals.h"
#include "vrml/primitives.h"
#include "vrml/scene.h"
#include "vrml/triangulate.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace fdp::vrml {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
using Tris = std::vector<std::array<std::uint32_t, 3>>;

// ---------------------------------------------------------------------------------------------------------------
// Triangulation

// Twice the signed area of a 2D polygon (shoelace), independent of the code under test.
double shoelace(const std::vector<glm::dvec2>& p)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2& a = p[i];
        const glm::dvec2& b = p[(i + 1) % p.size()];
        sum += a.x * b.y - a.y * b.x;
    }
    return sum;
}

double distanceToBoundary(const std::vector<glm::dvec2>& poly, glm::dvec2 q)
{
    double best = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const glm::dvec2 ab = b - a;
        const double len2 = glm::dot(ab, ab);
        const double t = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(q - (a + t * ab)));
    }
    return best;
}

bool insidePolygon2d(const std::vector<glm::dvec2>& poly, glm::dvec2 q)
{
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const glm::dvec2& a = poly[i];
        const glm::dvec2& b = poly[j];
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
            inside = !inside;
    }
    return inside;
}

// A 2D polygon placed in 3D: identity in the XY plane, or on a tilted plane far from the origin.
struct Placement {
    std::string name;
    glm::dvec3 origin;
    glm::dvec3 normal;
    bool reversed;  // feed the corners clockwise
};

std::vector<glm::vec3> place(const std::vector<glm::dvec2>& poly, const Placement& pl)
{
    const glm::dvec3 n = glm::normalize(pl.normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 v = glm::cross(n, u);  // u x v == n: CCW in 2D stays CCW around n
    std::vector<glm::vec3> out;
    for (const glm::dvec2& p : poly)
        out.emplace_back(pl.origin + p.x * u + p.y * v);
    if (pl.reversed)
        std::reverse(out.begin(), out.end());
    return out;
}

struct PolygonCase {
    std::string name;
    std::vector<glm::dvec2> points;  // counter-clockwise, simple
};

std::vector<glm::dvec2> star(int points, double outer, double inner)
{
    std::vector<glm::dvec2> p;
    for (int i = 0; i < 2 * points; ++i) {
        const double r = i % 2 == 0 ? outer : inner;
        const double a = std::numbers::pi * i / points + 0.3;
        p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return p;
}

// A comb with `teeth` teeth pointing up: many reflex corners, all of them on a common line.
std::vector<glm::dvec2> comb(int teeth)
{
    std::vector<glm::dvec2> p{{0, 0}, {2.0 * teeth - 1, 0}};
    for (int k = teeth - 1; k >= 0; --k) {
        const double x = 2.0 * k;
        p.emplace_back(x + 1, 3);
        p.emplace_back(x, 3);
        if (k > 0) {
            p.emplace_back(x, 1);
            p.emplace_back(x - 1, 1);
        }
    }
    return p;
}

// A thin spiral strip: most ear candidates are blocked by reflex corners of the neighbouring turn.
std::vector<glm::dvec2> spiral(int turns)
{
    std::vector<glm::dvec2> outer, inner;
    for (int i = 0; i < 4 * turns; ++i) {
        const double a = std::numbers::pi / 2 * i;
        const double r = 2.0 + i;
        outer.emplace_back(r * std::cos(a), r * std::sin(a));
        inner.emplace_back((r - 0.8) * std::cos(a), (r - 0.8) * std::sin(a));
    }
    std::vector<glm::dvec2> p(outer.rbegin(), outer.rend());
    p.insert(p.end(), inner.begin(), inner.end());
    if (shoelace(p) < 0)
        std::reverse(p.begin(), p.end());
    return p;
}

std::vector<PolygonCase> polygonCases()
{
    return {
        {"square", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}},
        {"hexagon", star(3, 2.0, 2.0)},
        {"l_shape", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}},
        {"star", star(5, 1.0, 0.4)},
        {"u_shape", {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}},
        {"comb", comb(6)},
        {"collinear_edges", {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {1.5, 2}, {0, 2}, {0, 1}}},
        {"collinear_concave", {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 1}, {0, 2}, {0, 1}}},
        // Square with a square hole joined by a bridge whose two corners each appear twice.
        {"keyhole", {{0, 0}, {1, 1}, {1, 3}, {3, 3}, {3, 1}, {1, 1}, {0, 0}, {4, 0}, {4, 4}, {0, 4}}},
        {"duplicated_corners", {{0, 0}, {0, 0}, {2, 0}, {2, 1}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 2}}},
        {"arrow", {{0, 0}, {2, 1}, {4, 0}, {2, 4}}},
        {"spiral", spiral(4)},
        {"big_comb", comb(150)},
    };
}

std::vector<Placement> placements()
{
    return {
        {"xy", {0, 0, 0}, {0, 0, 1}, false},
        {"xy_clockwise", {0, 0, 0}, {0, 0, 1}, true},
        {"yz_downward", {0, 0, 0}, {-1, 0, 0}, false},
        {"tilted_far", {1000, -250, 40}, {0.3, -0.5, 0.81}, false},
        {"tilted_far_clockwise", {-30, 70, 900}, {-0.7, 0.2, -0.4}, true},
    };
}

struct Triangulated {
    Tris tris;
    std::size_t returned = 0;
};

Triangulated triangulate(const std::vector<glm::vec3>& pts, bool convex)
{
    Triangulated r;
    r.returned = triangulatePolygon(pts, convex, r.tris);
    return r;
}

// Checks valid, distinct indices and that every corner appears in some triangle.
void expectWellFormed(const Tris& tris, std::size_t n)
{
    ASSERT_EQ(tris.size(), n >= 3 ? n - 2 : 0);
    std::vector<bool> used(n, false);
    for (const auto& t : tris) {
        for (std::uint32_t i : t) {
            ASSERT_LT(i, n);
            used[i] = true;
        }
        EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    }
    if (n >= 3) {
        EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
    }
}

TEST(Triangulate, ConcavePolygonsInAnyPlaneAndWinding)
{
    for (const PolygonCase& pc : polygonCases()) {
        for (const Placement& pl : placements()) {
            SCOPED_TRACE(pc.name + " / " + pl.name);
            const std::vector<glm::vec3> pts = place(pc.points, pl);
            const Triangulated r = triangulate(pts, false);
            EXPECT_EQ(r.returned, pts.size() - 2);
            expectWellFormed(r.tris, pts.size());

            ASSERT_GT(shoelace(pc.points), 0.0);
            // The float corners far from the origin are not exactly the 2D polygon, so the reference area is
            // their own vector area, computed here in double; the exact 2D area only has to agree loosely.
            glm::dvec3 vectorArea(0.0);
            for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
                vectorArea += 0.5 * glm::cross(glm::dvec3(pts[i]) - glm::dvec3(pts[0]),
                                               glm::dvec3(pts[i + 1]) - glm::dvec3(pts[0]));
            }
            const double area = glm::length(vectorArea);
            EXPECT_NEAR(area, 0.5 * shoelace(pc.points), 1e-3 * area);
            const glm::dvec3 newell(newellNormal(pts));
            EXPECT_NEAR(0.5 * glm::length(newell), area, 1e-5 * area);
            EXPECT_GT(glm::dot(glm::normalize(newell), glm::normalize(vectorArea)), 1.0 - 1e-9);
            const glm::dvec3 axis = glm::normalize(vectorArea);
            // The input's facing is reversed for clockwise placements, so the Newell normal must follow.
            const double facing = glm::dot(axis, glm::normalize(pl.normal));
            EXPECT_NEAR(facing, pl.reversed ? -1.0 : 1.0, 1e-5);

            // Corner numbers refer to the fed order; map them back to the 2D polygon for the containment check.
            std::vector<glm::dvec2> corner2 = pc.points;
            if (pl.reversed)
                std::reverse(corner2.begin(), corner2.end());

            double signedSum = 0.0, absSum = 0.0;
            for (const auto& t : r.tris) {
                const glm::dvec3 a(pts[t[0]]), b(pts[t[1]]), c(pts[t[2]]);
                const glm::dvec3 cr = glm::cross(b - a, c - a);
                const double s = 0.5 * glm::dot(cr, axis);
                signedSum += s;
                absSum += 0.5 * glm::length(cr);
                // Winding kept: no triangle faces against the polygon (slivers may be ~0 either way).
                EXPECT_GE(s, -1e-5 * area);
                if (s > 1e-6 * area) {
                    const glm::dvec2 centroid = (corner2[t[0]] + corner2[t[1]] + corner2[t[2]]) / 3.0;
                    // Corners meant to be collinear are off by float rounding far from the origin, so their
                    // (real, tiny) sliver triangles may sit on the boundary rather than strictly inside.
                    EXPECT_TRUE(insidePolygon2d(pc.points, centroid) || distanceToBoundary(pc.points, centroid) < 1e-4)
                        << "triangle " << t[0] << "," << t[1] << "," << t[2] << " lies outside";
                }
            }
            EXPECT_NEAR(signedSum, area, 1e-6 * area);
            // Equal absolute and signed sums: no overlapping or inside-out triangles hiding behind cancellation.
            EXPECT_NEAR(absSum, area, 1e-5 * area);
        }
    }
}

TEST(Triangulate, ConvexFlagGivesFanFromCornerZero)
{
    const std::vector<glm::vec3> hex = place(star(3, 1.0, 1.0), placements()[3]);
    const Triangulated r = triangulate(hex, true);
    ASSERT_EQ(r.returned, 4u);
    expectWellFormed(r.tris, 6);
    for (std::size_t i = 0; i < r.tris.size(); ++i) {
        EXPECT_EQ(r.tris[i], (std::array<std::uint32_t, 3>{0u, static_cast<std::uint32_t>(i + 1),
                                                           static_cast<std::uint32_t>(i + 2)}));
    }
}

TEST(Triangulate, AppendsWithoutClearingAndCountsOnlyNewTriangles)
{
    Tris out{{7u, 8u, 9u}};
    const std::vector<glm::vec3> l{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
    EXPECT_EQ(triangulatePolygon(l, false, out), 4u);
    ASSERT_EQ(out.size(), 5u);
    EXPECT_EQ(out[0], (std::array<std::uint32_t, 3>{7u, 8u, 9u}));
}

TEST(Triangulate, FewerThanThreeCorners)
{
    for (std::size_t n = 0; n < 3; ++n) {
        std::vector<glm::vec3> pts(n, glm::vec3(1.0f));
        for (bool convex : {false, true}) {
            Tris out;
            EXPECT_EQ(triangulatePolygon(pts, convex, out), 0u);
            EXPECT_TRUE(out.empty());
        }
    }
    EXPECT_EQ(newellNormal(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}}), glm::vec3(0.0f));
}

struct DegenerateCase {
    std::string name;
    std::vector<glm::vec3> points;
};

std::vector<glm::vec3> randomPolygon(unsigned seed, int n)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    std::vector<glm::vec3> p;
    for (int i = 0; i < n; ++i)
        p.emplace_back(d(rng), d(rng), 0.1f * d(rng));
    return p;
}

TEST(Triangulate, DegenerateInputTerminatesWithNMinusTwoTriangles)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<DegenerateCase> cases{
        {"collinear", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {5, 5, 5}}},
        {"collinear_back_and_forth", {{0, 0, 0}, {3, 0, 0}, {1, 0, 0}, {4, 0, 0}, {2, 0, 0}}},
        {"all_same", std::vector<glm::vec3>(7, glm::vec3(1, 2, 3))},
        {"figure_eight", {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}}},
        {"unbalanced_figure_eight", {{0, 0, 0}, {3, 3, 0}, {3, 0, 0}, {0, 1, 0}}},
        {"bowtie", {{0, 0, 0}, {2, 0, 0}, {-1, 1.5f, 0}, {-1, -0.5f, 0}}},
        {"crossed_star", {{0, 0, 0}, {2, 1, 0}, {-1, 1, 0}, {2, 0, 0}, {0, 2, 0}, {1, -1, 0}}},
        {"spike", {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 2, 0}, {1, 5, 0}, {1, 2, 0}, {0, 2, 0}}},
        {"non_planar", {{0, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 1, 1}, {0.5f, 0.5f, -3}}},
        {"nan_corner", {{0, 0, 0}, {1, 0, 0}, {nan, 1, 0}, {0, 1, 0}}},
        {"huge_and_tiny", {{0, 0, 0}, {1e30f, 0, 0}, {1e30f, 1e-30f, 0}, {1, 1e-30f, 0}, {0, 1e30f, 0}}},
        {"random_40", randomPolygon(1, 40)},
        {"random_300", randomPolygon(2, 300)},
        {"random_1000", randomPolygon(3, 1000)},
    };
    for (const DegenerateCase& dc : cases) {
        for (bool convex : {false, true}) {
            SCOPED_TRACE(dc.name + (convex ? " convex" : " concave"));
            const Triangulated r = triangulate(dc.points, convex);
            EXPECT_EQ(r.returned, dc.points.size() - 2);
            expectWellFormed(r.tris, dc.points.size());
            // Clipping corner i off (a, i, c) never changes the vector area of triangle plus remainder, so even a
            // fallback triangulation of garbage sums to the polygon's Newell vector.
            const glm::dvec3 newell(newellNormal(dc.points));
            if (!std::isfinite(glm::length(newell)))
                continue;
            glm::dvec3 sum(0.0);
            double scale = 1e-6;
            for (const auto& t : r.tris) {
                const glm::dvec3 a(dc.points[t[0]]);
                const glm::dvec3 cr = glm::cross(glm::dvec3(dc.points[t[1]]) - a, glm::dvec3(dc.points[t[2]]) - a);
                sum += cr;
                scale += glm::length(cr);
            }
            EXPECT_LT(glm::length(sum - newell), 1e-5 * scale);
        }
    }
}

TEST(Triangulate, LargeConcavePolygonIsExact)
{
    // 2000 corners, half of them reflex: a star with many points exercises the cached ear flags.
    std::vector<glm::dvec2> s = star(1000, 10.0, 9.0);
    std::vector<glm::vec3> pts;
    for (const glm::dvec2& p : s)
        pts.emplace_back(p.x, p.y, 0.0);
    const Triangulated r = triangulate(pts, false);
    expectWellFormed(r.tris, pts.size());
    double absSum = 0.0;
    for (const auto& t : r.tris)
        absSum += 0.5 * glm::length(glm::cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]));
    EXPECT_NEAR(absSum, 0.5 * shoelace(s), 1e-3);
}

// ---------------------------------------------------------------------------------------------------------------
// Normals

struct IndexedMesh {
    std::vector<glm::vec3> positions;
    std::vector<Triangle> triangles;
    std::vector<std::uint32_t> faceOf;
};

// A unit cube with shared corners, two triangles per face, triangles of a face consecutive.
IndexedMesh cube()
{
    IndexedMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (std::uint32_t f = 0; f < 6; ++f) {
        const auto& q = quads[f];
        m.triangles.push_back({{q[0], q[1], q[2]}});
        m.triangles.push_back({{q[0], q[2], q[3]}});
        m.faceOf.push_back(f);
        m.faceOf.push_back(f);
    }
    return m;
}

// A latitude/longitude sphere with one vertex per position (no seam or pole duplicates), so smoothing is free
// to cross every edge.
IndexedMesh sharedSphere(int slices, int stacks)
{
    IndexedMesh m;
    m.positions.emplace_back(0, -1, 0);
    for (int i = 1; i < stacks; ++i) {
        const float phi = kPi * static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j < slices; ++j) {
            const float th = 2 * kPi * static_cast<float>(j) / static_cast<float>(slices);
            m.positions.emplace_back(std::sin(phi) * std::cos(th), -std::cos(phi), -std::sin(phi) * std::sin(th));
        }
    }
    m.positions.emplace_back(0, 1, 0);
    auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
    const auto top = static_cast<std::uint32_t>(m.positions.size() - 1);
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({{0, ring(1, j + 1), ring(1, j)}});
        for (int i = 1; i + 1 < stacks; ++i) {
            m.triangles.push_back({{ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)}});
            m.triangles.push_back({{ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)}});
        }
        m.triangles.push_back({{ring(stacks - 1, j), ring(stacks - 1, j + 1), top}});
    }
    return m;
}

std::set<std::tuple<float, float, float>> distinctNormalsAt(const IndexedMesh& m, const std::vector<glm::vec3>& n,
                                                            std::uint32_t vertex)
{
    std::set<std::tuple<float, float, float>> s;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            if (m.triangles[t].v[k] != vertex)
                continue;
            const glm::vec3 v = n[3 * t + k];
            // Rounded so that equal directions computed along different paths compare equal.
            s.emplace(std::round(v.x * 1e4f), std::round(v.y * 1e4f), std::round(v.z * 1e4f));
        }
    }
    return s;
}

TEST(Normals, CubeStaysFlatBelowNinetyDegrees)
{
    const IndexedMesh m = cube();
    for (float crease : {0.0f, 0.5f, 1.5f}) {
        for (bool grouped : {true, false}) {
            SCOPED_TRACE("crease " + std::to_string(crease) + (grouped ? " grouped" : " ungrouped"));
            const std::vector<glm::vec3> n = computeCornerNormals(
                m.positions, m.triangles, crease,
                grouped ? std::span<const std::uint32_t>(m.faceOf) : std::span<const std::uint32_t>());
            ASSERT_EQ(n.size(), 3 * m.triangles.size());
            for (std::uint32_t v = 0; v < 8; ++v)
                EXPECT_EQ(distinctNormalsAt(m, n, v).size(), 3u);
            for (std::size_t t = 0; t < m.triangles.size(); ++t) {
                const Triangle& tri = m.triangles[t];
                const glm::vec3 face = glm::normalize(glm::cross(m.positions[tri.v[1]] - m.positions[tri.v[0]],
                                                                 m.positions[tri.v[2]] - m.positions[tri.v[0]]));
                for (int k = 0; k < 3; ++k)
                    EXPECT_GT(glm::dot(n[3 * t + k], face), 0.99999f);
            }
        }
    }
}

TEST(Normals, CubeFullySmoothWithGroupedFacesPointsAlongDiagonals)
{
    const IndexedMesh m = cube();
    const std::vector<glm::vec3> n = computeCornerNormals(m.positions, m.triangles, kPi, m.faceOf);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = m.positions[m.triangles[t].v[k]];
            // With faceOf, each face counts once whatever its diagonal, so the average is exactly the diagonal.
            EXPECT_GT(glm::dot(n[3 * t + k], glm::normalize(p)), 0.99999f);
        }
    }
}

TEST(Normals, FineSphereSmoothNormalsAreRadial)
{
    const IndexedMesh m = sharedSphere(64, 32);
    for (float crease : {kPi, 4.0f, 0.5f}) {
        SCOPED_TRACE(crease);
        const std::vector<glm::vec3> n = computeCornerNormals(m.positions, m.triangles, crease);
        float worst = 1.0f;
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 p = m.positions[m.triangles[t].v[k]];
                worst = std::min(worst, glm::dot(n[3 * t + k], glm::normalize(p)));
                EXPECT_NEAR(glm::length(n[3 * t + k]), 1.0f, 1e-5f);
            }
        }
        EXPECT_GT(worst, 0.999f);
    }
}

struct RoofCase {
    float crease;
    bool smooth;
};

TEST(Normals, RoofAtHundredDegreesHonoursCreaseAngle)
{
    // Two faces meeting at a ridge along X with 100 degrees between them, i.e. normals 80 degrees (1.396) apart.
    const float tilt = 40.0f * kPi / 180.0f;
    const glm::vec3 d1(0, -std::sin(tilt), std::cos(tilt)), d2(0, -std::sin(tilt), -std::cos(tilt));
    const glm::vec3 r0(0, 0, 0), r1(1, 0, 0);
    IndexedMesh m;
    m.positions = {r0, r1, r0 + d1, r1 + d1, r0 + d2, r1 + d2};
    m.triangles = {{{0, 2, 3}}, {{0, 3, 1}}, {{0, 1, 5}}, {{0, 5, 4}}};
    m.faceOf = {0, 0, 1, 1};
    const glm::vec3 n1(0, std::cos(tilt), std::sin(tilt)), n2(0, std::cos(tilt), -std::sin(tilt));
    for (const RoofCase rc : {RoofCase{2.0f, true}, RoofCase{1.0f, false}, RoofCase{1.5f, true}, RoofCase{1.3f, false},
                              RoofCase{0.0f, false}}) {
        SCOPED_TRACE(rc.crease);
        const std::vector<glm::vec3> n = computeCornerNormals(m.positions, m.triangles, rc.crease, m.faceOf);
        for (std::size_t t = 0; t < 4; ++t) {
            const glm::vec3 own = t < 2 ? n1 : n2;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = m.triangles[t].v[k];
                const bool ridge = v < 2;
                const glm::vec3 expected = ridge && rc.smooth ? glm::vec3(0, 1, 0) : own;
                EXPECT_GT(glm::dot(n[3 * t + k], expected), 0.99999f) << "triangle " << t << " corner " << k;
            }
        }
    }
}

TEST(Normals, SmoothNormalsAreAreaWeighted)
{
    // Two faces at right angles sharing the edge x = 0, the upward one three times the area of the other: the
    // shared corners lean 3:1 towards +z, where a plain average of unit normals would give the 45 degree bisector.
    IndexedMesh m;
    m.positions = {{0, 0, 0}, {0, 1, 0}, {3, 0, 0}, {3, 1, 0}, {0, 0, -1}, {0, 1, -1}};
    m.triangles = {{{0, 2, 3}}, {{0, 3, 1}}, {{0, 1, 5}}, {{0, 5, 4}}};
    m.faceOf = {0, 0, 1, 1};
    const glm::vec3 expected = glm::normalize(glm::vec3(-1, 0, 3));
    for (bool grouped : {true, false}) {
        const std::vector<glm::vec3> n =
            computeCornerNormals(m.positions, m.triangles, kPi,
                                 grouped ? std::span<const std::uint32_t>(m.faceOf) : std::span<const std::uint32_t>());
        // Corner 0 of triangle 0 and corner 2 of triangle 1 sit on the shared edge.
        EXPECT_GT(glm::dot(n[0], expected), 0.99999f) << grouped;
        EXPECT_GT(glm::dot(n[5], expected), 0.99999f) << grouped;
    }
}

TEST(Normals, DegenerateAndEmptyInputFallBack)
{
    EXPECT_TRUE(computeCornerNormals({}, {}, 0.5f).empty());
    // A real triangle facing +y, a zero-area one beside it and one with an out-of-range index: the real one keeps
    // its normal (the sliver adds nothing to its corners), the other two fall back to +z.
    const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {2, 0, 0}};
    const std::vector<Triangle> tris{{{0, 1, 2}}, {{0, 1, 3}}, {{0, 1, 99}}};
    for (float crease : {0.0f, 0.5f, kPi}) {
        SCOPED_TRACE(crease);
        const std::vector<glm::vec3> n = computeCornerNormals(pos, tris, crease);
        ASSERT_EQ(n.size(), 9u);
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(n[k], glm::vec3(0, 1, 0)) << k;
        for (int k = 3; k < 9; ++k)
            EXPECT_EQ(n[k], glm::vec3(0, 0, 1)) << k;
    }
    // A mismatched faceOf is ignored, sparse face ids are accepted.
    const std::vector<std::uint32_t> wrongSize{0};
    EXPECT_EQ(computeCornerNormals(pos, tris, 0.5f, wrongSize).size(), 9u);
    const std::vector<std::uint32_t> sparse{4000000000u, 4000000000u, 7u};
    EXPECT_EQ(computeCornerNormals(pos, tris, 0.5f, sparse).size(), 9u);
}

TEST(Normals, MillionVertexGridRuns)
{
    // 1000 x 1000 vertices, ~2M triangles: the size the loader meets; a gentle wave keeps smoothing busy.
    const int n = 1000;
    IndexedMesh m;
    m.positions.reserve(static_cast<std::size_t>(n) * n);
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            m.positions.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                     0.2f * std::sin(0.05f * static_cast<float>(x)));
        }
    }
    for (std::uint32_t y = 0; y + 1 < n; ++y) {
        for (std::uint32_t x = 0; x + 1 < n; ++x) {
            const std::uint32_t a = y * n + x;
            m.triangles.push_back({{a, a + 1, a + n + 1}});
            m.triangles.push_back({{a, a + n + 1, a + n}});
        }
    }
    const std::vector<glm::vec3> normals = computeCornerNormals(m.positions, m.triangles, 0.5f);
    ASSERT_EQ(normals.size(), 3 * m.triangles.size());
    for (std::size_t i = 0; i < normals.size(); i += 9973)
        EXPECT_GT(normals[i].z, 0.98f);
}

// ---------------------------------------------------------------------------------------------------------------
// Primitives

struct Box3 {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{-std::numeric_limits<float>::max()};
};

Box3 boundsOf(const PrimitiveMesh& m)
{
    Box3 b;
    for (const glm::vec3& p : m.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol)
{
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// Structural checks every primitive must pass: sizes agree, unit normals, texcoords in [0,1], triangles not
// degenerate, each wound so that its geometric normal agrees with its vertex normals and points away from the
// (convex, origin-centred) solid.
void expectSane(const PrimitiveMesh& m)
{
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.texCoords.size(), m.positions.size());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (std::uint32_t i : m.indices)
        ASSERT_LT(i, m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
        EXPECT_GE(m.texCoords[i].x, 0.0f);
        EXPECT_LE(m.texCoords[i].x, 1.0f);
        EXPECT_GE(m.texCoords[i].y, 0.0f);
        EXPECT_LE(m.texCoords[i].y, 1.0f);
    }
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        const glm::vec3 cr = glm::cross(b - a, c - a);
        ASSERT_GT(glm::length(cr), 0.0f) << "degenerate triangle " << t / 3;
        const glm::vec3 face = glm::normalize(cr);
        EXPECT_GT(glm::dot(face, (a + b + c) / 3.0f), 0.0f) << "inward triangle " << t / 3;
        for (int k = 0; k < 3; ++k)
            EXPECT_GT(glm::dot(face, m.normals[m.indices[t + k]]), 0.0f);
    }
}

// Welds vertices by exact position and requires every undirected edge to bound exactly two triangles, in
// opposite directions (a closed, consistently oriented surface).
void expectClosed(const PrimitiveMesh& m)
{
    std::map<std::tuple<float, float, float>, std::uint32_t> ids;
    std::vector<std::uint32_t> weld(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3& p = m.positions[i];
        weld[i] = ids.emplace(std::make_tuple(p.x, p.y, p.z), static_cast<std::uint32_t>(ids.size())).first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = weld[m.indices[t + k]], b = weld[m.indices[t + (k + 1) % 3]];
            ASSERT_NE(a, b) << "triangle collapses after welding";
            ++directed[{a, b}];
        }
    }
    for (const auto& [edge, count] : directed) {
        EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice in one direction";
        const auto back = directed.find({edge.second, edge.first});
        EXPECT_TRUE(back != directed.end() && back->second == 1) << "open edge " << edge.first << "-" << edge.second;
    }
}

TEST(Primitives, BoxSizeClosedAndFlat)
{
    for (const glm::vec3 size : {glm::vec3(2, 2, 2), glm::vec3(1, 3, 0.5f)}) {
        const PrimitiveMesh m = makeBox(size);
        expectSane(m);
        expectClosed(m);
        EXPECT_EQ(m.positions.size(), 24u);
        EXPECT_EQ(m.indices.size(), 36u);
        const Box3 b = boundsOf(m);
        expectNear(b.min, -0.5f * size, 0.0f);
        expectNear(b.max, 0.5f * size, 0.0f);
        // Flat faces: a vertex normal is one of the six axes and the vertex lies on that face's plane.
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3 n = m.normals[i];
            EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
            EXPECT_FLOAT_EQ(glm::dot(m.positions[i], n), glm::dot(0.5f * size, glm::abs(n)));
        }
    }
}

struct BoxTexCase {
    std::string face;
    glm::vec3 normal;
    glm::vec3 corner;  // a corner of the unit box on that face
    glm::vec2 st;      // the texture coordinate VRML97 gives it
};

TEST(Primitives, BoxTextureOrientationPerFace)
{
    // Sides upright seen from outside with +Y up; top seen from above with -Z up; bottom from below with +Z up.
    const std::vector<BoxTexCase> cases{
        {"front", {0, 0, 1}, {1, 1, 1}, {1, 1}},    {"front", {0, 0, 1}, {-1, -1, 1}, {0, 0}},
        {"back", {0, 0, -1}, {-1, 1, -1}, {1, 1}},  {"back", {0, 0, -1}, {1, -1, -1}, {0, 0}},
        {"right", {1, 0, 0}, {1, 1, -1}, {1, 1}},   {"right", {1, 0, 0}, {1, -1, 1}, {0, 0}},
        {"left", {-1, 0, 0}, {-1, 1, 1}, {1, 1}},   {"left", {-1, 0, 0}, {-1, -1, -1}, {0, 0}},
        {"top", {0, 1, 0}, {1, 1, -1}, {1, 1}},     {"top", {0, 1, 0}, {-1, 1, 1}, {0, 0}},
        {"bottom", {0, -1, 0}, {1, -1, 1}, {1, 1}}, {"bottom", {0, -1, 0}, {-1, -1, -1}, {0, 0}},
    };
    const PrimitiveMesh m = makeBox(glm::vec3(2.0f));
    for (const BoxTexCase& c : cases) {
        SCOPED_TRACE(c.face);
        int found = 0;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            if (m.normals[i] == c.normal && m.positions[i] == c.corner) {
                ++found;
                EXPECT_EQ(m.texCoords[i], c.st);
            }
        }
        EXPECT_EQ(found, 1);
    }
}

TEST(Primitives, SphereRadialClosedAndSeamAtBack)
{
    for (const auto& [slices, stacks] : {std::pair{32, 16}, std::pair{3, 2}, std::pair{7, 5}}) {
        SCOPED_TRACE(std::to_string(slices) + "x" + std::to_string(stacks));
        const float r = 2.5f;
        const PrimitiveMesh m = makeSphere(r, slices, stacks);
        expectSane(m);
        expectClosed(m);
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            EXPECT_NEAR(glm::length(m.positions[i]), r, 1e-5f * r);
            EXPECT_GT(glm::dot(m.normals[i], m.positions[i]), 0.0f);
            expectNear(m.normals[i], m.positions[i] / r, 1e-5f);
            // t runs from the bottom pole (0) to the top pole (1).
            EXPECT_NEAR(m.texCoords[i].y, std::acos(-m.positions[i].y / r) / kPi, 1e-4f);
        }
    }
    const PrimitiveMesh m = makeSphere(1.0f, 32, 16);
    const Box3 b = boundsOf(m);
    expectNear(b.min, glm::vec3(-1.0f), 1e-6f);
    expectNear(b.max, glm::vec3(1.0f), 1e-6f);
    // Counter-clockwise from the back seen from above: -Z at s = 0 and 1, -X at 1/4, +Z at 1/2, +X at 3/4.
    const std::vector<std::pair<glm::vec3, std::vector<float>>> equator{
        {{0, 0, -1}, {0.0f, 1.0f}}, {{-1, 0, 0}, {0.25f}}, {{0, 0, 1}, {0.5f}}, {{1, 0, 0}, {0.75f}}};
    for (const auto& [dir, svalues] : equator) {
        std::vector<float> seen;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            if (glm::length(m.positions[i] - dir) < 1e-5f)
                seen.push_back(m.texCoords[i].x);
        }
        std::sort(seen.begin(), seen.end());
        ASSERT_EQ(seen.size(), svalues.size());
        for (std::size_t k = 0; k < seen.size(); ++k)
            EXPECT_NEAR(seen[k], svalues[k], 1e-6f);
    }
}

struct CylinderFlags {
    bool side, top, bottom;
};

TEST(Primitives, CylinderPartsAndTextures)
{
    const float r = 1.5f, h = 4.0f;
    const int slices = 24;
    for (const CylinderFlags f :
         {CylinderFlags{true, true, true}, CylinderFlags{true, false, false}, CylinderFlags{false, true, false},
          CylinderFlags{false, false, true}, CylinderFlags{true, true, false}, CylinderFlags{false, false, false}}) {
        SCOPED_TRACE(std::to_string(f.side) + std::to_string(f.top) + std::to_string(f.bottom));
        const PrimitiveMesh m = makeCylinder(r, h, f.side, f.top, f.bottom, slices);
        expectSane(m);
        const std::size_t expectedTris = (f.side ? 2 * slices : 0) + (f.top ? slices : 0) + (f.bottom ? slices : 0);
        EXPECT_EQ(m.indices.size(), 3 * expectedTris);
        if (f.side && f.top && f.bottom)
            expectClosed(m);
        bool sawTop = false, sawBottom = false;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3 p = m.positions[i], n = m.normals[i];
            EXPECT_LE(std::hypot(p.x, p.z), r * (1 + 1e-6f));
            EXPECT_TRUE(std::abs(p.y) == 0.5f * h) << "y " << p.y;
            if (n.y == 0.0f) {
                EXPECT_TRUE(f.side);
                expectNear(n, glm::vec3(p.x, 0, p.z) / r, 1e-5f);
            } else if (n.y > 0) {
                sawTop = true;
                EXPECT_EQ(p.y, 0.5f * h);
                // Top cap: s along +X, t along -Z.
                EXPECT_NEAR(m.texCoords[i].x, 0.5f + p.x / (2 * r), 1e-5f);
                EXPECT_NEAR(m.texCoords[i].y, 0.5f - p.z / (2 * r), 1e-5f);
            } else {
                sawBottom = true;
                EXPECT_EQ(p.y, -0.5f * h);
                // Bottom cap: s along +X, t along +Z.
                EXPECT_NEAR(m.texCoords[i].x, 0.5f + p.x / (2 * r), 1e-5f);
                EXPECT_NEAR(m.texCoords[i].y, 0.5f + p.z / (2 * r), 1e-5f);
            }
        }
        EXPECT_EQ(sawTop, f.top);
        EXPECT_EQ(sawBottom, f.bottom);
        if (f.side) {
            const Box3 b = boundsOf(m);
            expectNear(b.min, glm::vec3(-r, -0.5f * h, -r), 1e-5f);
            expectNear(b.max, glm::vec3(r, 0.5f * h, r), 1e-5f);
            // Side seam at the back, wrapping counter-clockwise from above: -X at s = 1/4.
            for (std::size_t i = 0; i < m.positions.size(); ++i) {
                if (m.normals[i].y == 0.0f && glm::length(m.normals[i] - glm::vec3(-1, 0, 0)) < 1e-5f) {
                    EXPECT_NEAR(m.texCoords[i].x, 0.25f, 1e-6f);
                }
            }
        }
    }
}

TEST(Primitives, ConePartsNormalsAndBounds)
{
    const float r = 1.0f, h = 3.0f;
    const int slices = 16;
    for (const auto& [side, bottom] : {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}}) {
        SCOPED_TRACE(std::to_string(side) + std::to_string(bottom));
        const PrimitiveMesh m = makeCone(r, h, side, bottom, slices);
        expectSane(m);
        EXPECT_EQ(m.indices.size(), 3u * ((side ? slices : 0) + (bottom ? slices : 0)));
        if (side && bottom)
            expectClosed(m);
        const Box3 b = boundsOf(m);
        expectNear(b.min, glm::vec3(-r, -0.5f * h, -r), 1e-5f);
        expectNear(b.max, glm::vec3(r, side ? 0.5f * h : -0.5f * h, r), 1e-5f);
        const glm::vec3 apex(0, 0.5f * h, 0);
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3 p = m.positions[i], n = m.normals[i];
            if (n == glm::vec3(0, -1, 0)) {
                EXPECT_TRUE(bottom);
                EXPECT_NEAR(m.texCoords[i].y, 0.5f + p.z / (2 * r), 1e-5f);
                continue;
            }
            ASSERT_TRUE(side);
            // Side normals lean outwards and up by the cone's slope, perpendicular to the slant line.
            EXPECT_NEAR(n.y, r / std::hypot(r, h), 1e-5f);
            if (p != apex) {
                EXPECT_NEAR(glm::dot(n, glm::normalize(apex - p)), 0.0f, 1e-5f);
            }
        }
    }
}

TEST(Primitives, HostileDivisionsAreClamped)
{
    const PrimitiveMesh tiny = makeSphere(1.0f, -5, 0);
    expectSane(tiny);
    expectClosed(tiny);
    const PrimitiveMesh huge = makeCylinder(1.0f, 1.0f, true, true, true, 1 << 30);
    EXPECT_LT(huge.positions.size(), 1u << 16);
    expectClosed(huge);
}

}  // namespace
}  // namespace fdp::vrml
