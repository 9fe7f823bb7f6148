#include "assist/mesh_index.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace fdp::assist {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

// A 3 x 3 grid of vertices (0..8, row by row), two triangles per cell: 4, the centre, is the only inner vertex.
const std::vector<glm::vec3> kGrid = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                      {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}};

Triangles gridTriangles()
{
    Triangles t;
    for (std::uint32_t r = 0; r < 2; ++r)
        for (std::uint32_t c = 0; c < 2; ++c) {
            const std::uint32_t a = r * 3 + c;
            t.push_back({a, a + 1, a + 4});
            t.push_back({a, a + 4, a + 3});
        }
    return t;
}

TEST(MeshIndex, OnlyTheCentreOfAGridIsOffItsBorder)
{
    const Triangles triangles = gridTriangles();
    const ModelGeometry model = {{"grid", kGrid, TriangleView::of(triangles)}};
    const MeshIndex index(model);
    for (int v = 0; v < 9; ++v)
        EXPECT_EQ(index.onBorder({0, v}), v != 4) << v;
}

TEST(MeshIndex, AClosedSurfaceHasNoBorder)
{
    const std::vector<glm::vec3> tetrahedron = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const Triangles triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    const ModelGeometry model = {{"closed", tetrahedron, TriangleView::of(triangles)}};
    const MeshIndex index(model);
    for (int v = 0; v < 4; ++v)
        EXPECT_FALSE(index.onBorder({0, v})) << v;
}

// A triangle soup (every triangle with vertices of its own, as an STL file has them) is the same grid: vertices at
// one position are one vertex, so a split seam is not a border either.
TEST(MeshIndex, ASoupsSharedPositionsAreNotABorder)
{
    std::vector<glm::vec3> positions;
    Triangles triangles;
    for (const auto& t : gridTriangles()) {
        const std::uint32_t first = std::uint32_t(positions.size());
        for (std::uint32_t v : t)
            positions.push_back(kGrid[v]);
        triangles.push_back({first, first + 1, first + 2});
    }
    const ModelGeometry model = {{"soup", positions, TriangleView::of(triangles)}};
    const MeshIndex index(model);
    for (std::size_t v = 0; v < positions.size(); ++v)
        EXPECT_EQ(index.onBorder({0, int(v)}), positions[v] != kGrid[4]) << v;
}

TEST(MeshIndex, PointsWithoutTrianglesAreNotOnABorder)
{
    const ModelGeometry model = {{"points", kGrid, {}}};
    const MeshIndex index(model);
    for (int v = 0; v < 9; ++v)
        EXPECT_FALSE(index.onBorder({0, v}));
}

}  // namespace
}  // namespace fdp::assist
