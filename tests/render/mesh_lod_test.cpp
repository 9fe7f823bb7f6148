// The coarse triangles drawn while the camera moves over a heavy scene (src/render/mesh_lod.h): about the asked
// number, on the surface's own vertices, the same shape and facing, with no hole, and never joining what must stay
// apart: sheets facing each other (closed lips) and the two sides of a texture seam.
#include "render/mesh_lod.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <set>

namespace fdp::render {
namespace {

using test::sphere;

const glm::vec3& cornerPosition(const vrml::Surface& s, std::uint32_t renderVertex)
{
    return s.positions[s.render.positionOf[renderVertex]];
}

double area(const vrml::Surface& s, const std::vector<std::uint32_t>& indices)
{
    double sum = 0.0;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::vec3 &a = cornerPosition(s, indices[i]), &b = cornerPosition(s, indices[i + 1]),
                        &c = cornerPosition(s, indices[i + 2]);
        sum += 0.5 * double(glm::length(glm::cross(b - a, c - a)));
    }
    return sum;
}

std::vector<std::uint32_t> flat(const std::vector<vrml::Triangle>& triangles)
{
    std::vector<std::uint32_t> out;
    for (const vrml::Triangle& t : triangles)
        out.insert(out.end(), {t.v[0], t.v[1], t.v[2]});
    return out;
}

TEST(MeshLod, ReducesADenseSurfaceToAboutTheAskedNumberOfTriangles)
{
    const vrml::Surface s = sphere(200, 400);  // 159,600 triangles
    for (const std::size_t target : {2'000u, 10'000u, 30'000u}) {
        const CoarseTriangles coarse = clusterSurface(s, target, false);
        const std::size_t triangles = coarse.indices.size() / 3;
        EXPECT_GE(triangles, target / 2) << target;
        EXPECT_LE(triangles, target * 2) << target;
        EXPECT_GT(coarse.cellSize, 0.0f);
    }
}

TEST(MeshLod, UsesTheSurfacesOwnVerticesAndMakesNoDegenerateTriangle)
{
    const vrml::Surface s = sphere(100, 200);
    const CoarseTriangles coarse = clusterSurface(s, 3'000, false);
    ASSERT_FALSE(coarse.indices.empty());
    ASSERT_EQ(coarse.indices.size() % 3, 0u);
    for (std::size_t i = 0; i < coarse.indices.size(); i += 3) {
        const std::uint32_t a = coarse.indices[i], b = coarse.indices[i + 1], c = coarse.indices[i + 2];
        ASSERT_LT(a, s.render.positionOf.size());
        ASSERT_LT(b, s.render.positionOf.size());
        ASSERT_LT(c, s.render.positionOf.size());
        EXPECT_TRUE(a != b && b != c && a != c) << "triangle " << i / 3;
    }
}

TEST(MeshLod, KeepsTheShapeAndItsFacingWithoutHoles)
{
    const vrml::Surface s = sphere(160, 320);
    const CoarseTriangles coarse = clusterSurface(s, 4'000, false);
    ASSERT_FALSE(coarse.indices.empty());
    // Every corner is a vertex of the sphere, so what can go wrong is the triangles: flipped, or missing.
    std::size_t outward = 0;
    for (std::size_t i = 0; i < coarse.indices.size(); i += 3) {
        const glm::vec3 &a = cornerPosition(s, coarse.indices[i]), &b = cornerPosition(s, coarse.indices[i + 1]),
                        &c = cornerPosition(s, coarse.indices[i + 2]);
        if (glm::dot(glm::cross(b - a, c - a), a + b + c) > 0.0f)
            ++outward;
        // A triangle spans at most a few cells: its middle stays near the sphere.
        const float off = std::abs(glm::length((a + b + c) / 3.0f) - 1.0f);
        EXPECT_LT(off, 2.0f * coarse.cellSize) << "triangle " << i / 3;
    }
    EXPECT_GE(double(outward), 0.99 * double(coarse.indices.size() / 3)) << "front faces stay front faces";
    const double full = area(s, flat(s.render.triangles));
    EXPECT_NEAR(area(s, coarse.indices) / full, 1.0, 0.05) << "no holes: the coarse surface covers the sphere";
}

TEST(MeshLod, SheetsFacingEachOtherCloserThanACellStayApart)
{
    // Closed lips: the upper lip's lower side faces down, the lower lip's upper side faces up, a hair apart.
    vrml::Surface s;
    test::appendSheet(s, 150, 0.0f, true);
    test::appendSheet(s, 150, 0.001f, false);
    const CoarseTriangles coarse = clusterSurface(s, 2'000, false);
    ASSERT_FALSE(coarse.indices.empty());
    ASSERT_GT(coarse.cellSize, 0.01f) << "the sheets lie within one cell";
    std::size_t upper = 0, lower = 0;
    for (std::size_t i = 0; i < coarse.indices.size(); i += 3) {
        int up = 0;
        for (int k = 0; k < 3; ++k)
            up += s.render.normals[coarse.indices[i + std::size_t(k)]].y > 0.0f;
        EXPECT_TRUE(up == 0 || up == 3) << "triangle " << i / 3 << " joins the two sheets";
        (up == 3 ? upper : lower) += 1;
    }
    EXPECT_GT(upper, coarse.indices.size() / 3 / 3);
    EXPECT_GT(lower, coarse.indices.size() / 3 / 3);
}

TEST(MeshLod, TheSidesOfATextureSeamStayApartOnTexturedSurfaces)
{
    // One sheet whose left half maps to the texture's left, its right half to the far right: the middle column
    // is split into two render vertices per position, one for each side.
    vrml::Surface s;
    const int cells = 120;
    test::appendSheet(s, cells, 0.0f, true);
    const std::size_t n = s.positions.size();
    s.render.texCoords.resize(n);
    std::vector<std::uint32_t> rightCopy(n, 0);
    for (std::uint32_t v = 0; v < n; ++v) {
        const glm::vec3& p = s.positions[v];
        const float t = (p.z + 1.0f) / 2.0f;
        s.render.texCoords[v] = glm::vec2(p.x <= 0.0f ? 0.2f + 0.2f * p.x : 0.8f + 0.2f * p.x, t);
        if (std::abs(p.x) < 1e-6f) {
            rightCopy[v] = std::uint32_t(s.render.positionOf.size());
            s.render.positionOf.push_back(v);
            s.render.normals.push_back(s.render.normals[v]);
            s.render.texCoords.emplace_back(0.8f, t);
        }
    }
    for (vrml::Triangle& t : s.render.triangles) {
        const bool right = s.positions[t.v[0]].x + s.positions[t.v[1]].x + s.positions[t.v[2]].x > 0.0f;
        for (std::uint32_t& v : t.v)
            if (right && std::abs(s.positions[v].x) < 1e-6f)
                v = rightCopy[v];
    }
    const auto side = [&](std::uint32_t r) { return s.render.texCoords[r].x < 0.5f ? 0 : 1; };

    const CoarseTriangles textured = clusterSurface(s, 1'500, true);
    ASSERT_FALSE(textured.indices.empty());
    for (std::size_t i = 0; i < textured.indices.size(); i += 3) {
        const int a = side(textured.indices[i]), b = side(textured.indices[i + 1]), c = side(textured.indices[i + 2]);
        EXPECT_TRUE(a == b && b == c) << "triangle " << i / 3 << " stretches across the texture";
    }

    // Untextured, the seam means nothing: the two copies of a position may be one cluster.
    const CoarseTriangles untextured = clusterSurface(s, 1'500, false);
    std::size_t across = 0;
    for (std::size_t i = 0; i < untextured.indices.size(); i += 3)
        across += side(untextured.indices[i]) != side(untextured.indices[i + 1]) ||
                  side(untextured.indices[i + 1]) != side(untextured.indices[i + 2]);
    EXPECT_GT(across, 0u) << "without the texture-space grouping, the seam's triangles would mix sides";
}

TEST(MeshLod, ASurfaceWhoseRenderVerticesAreItsPointsIsCoarsenedTheSame)
{
    // The loader keeps no render triangles of their own for such surfaces (Surface::renderTriangles).
    const vrml::Surface withOwn = sphere(100, 200);
    vrml::Surface perPoint = withOwn;
    perPoint.render.triangles.clear();
    const CoarseTriangles a = clusterSurface(withOwn, 3'000, false), b = clusterSurface(perPoint, 3'000, false);
    ASSERT_FALSE(b.indices.empty());
    EXPECT_EQ(a.indices, b.indices);
}

TEST(MeshLod, LeavesASurfaceAloneWhenCoarseningWouldGainLittle)
{
    const vrml::Surface s = sphere(40, 80);  // 6,320 triangles
    EXPECT_TRUE(clusterSurface(s, 4'000, false).indices.empty());
    EXPECT_TRUE(clusterSurface(s, 0, false).indices.empty());
    EXPECT_FALSE(clusterSurface(s, 1'000, false).indices.empty());
}

TEST(MeshLod, SurvivesDamagedRenderMeshes)
{
    vrml::Surface s = sphere(60, 120);
    s.render.positionOf[5] = 1u << 30;      // a render vertex with no position
    s.render.triangles[7].v[1] = 1u << 30;  // a corner past the render vertices
    s.render.triangles[9] = {{3, 3, 3}};    // degenerate
    const CoarseTriangles coarse = clusterSurface(s, 1'000, false);
    for (const std::uint32_t v : coarse.indices) {
        ASSERT_LT(v, s.render.positionOf.size());
        EXPECT_NE(v, 5u);
    }
    vrml::Surface flatSurface = sphere(60, 120, 0.0f);  // every vertex at one point: no area
    EXPECT_TRUE(clusterSurface(flatSurface, 1'000, false).indices.empty());
}

}  // namespace
}  // namespace fdp::render
