// The numbering rule for meshes from other formats (docs/surface-numbering.md, "Other formats"): distinct
// positions in first-appearance order, split vertices kept as render vertices.
#include "import/mesh_numbering.h"

#include <gtest/gtest.h>

#include <vector>

namespace fdp::import {
namespace {

using vrml::Triangle;

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<Triangle> triangles;

    vrml::Surface number(std::size_t* dropped = nullptr) const
    {
        vrml::Surface s;
        const std::size_t d = numberSurface({positions, normals, uvs, {}, triangles}, s);
        if (dropped)
            *dropped = d;
        return s;
    }
};

TEST(MeshNumbering, VerticesSplitAtAUvSeamAreOnePoint)
{
    // A square as OBJ-like importers deliver it: two triangles, corners 0/3 and 2/4 at one place, different uvs.
    const Mesh m{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                 {},
                 {{0, 0}, {1, 0}, {1, 1}, {0.5f, 0}, {1, 0.5f}, {0, 1}},
                 {{{0, 1, 2}}, {{3, 4, 5}}}};
    const vrml::Surface s = m.number();
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[3], glm::vec3(0, 1, 0)) << "first-appearance order";
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[1].v[0], 0u);
    EXPECT_EQ(s.triangles[1].v[1], 2u);
    EXPECT_EQ(s.triangles[1].v[2], 3u);
    ASSERT_EQ(s.render.positionOf.size(), 6u) << "each uv keeps its own render vertex";
    EXPECT_EQ(s.render.positionOf[3], 0u);
    EXPECT_EQ(s.render.texCoords[3], glm::vec2(0.5f, 0));
}

TEST(MeshNumbering, IdenticalVerticesShareOneRenderVertex)
{
    const Mesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
                 {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                 {},
                 {{{0, 1, 2}}, {{3, 4, 5}}}};
    const vrml::Surface s = m.number();
    EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.render.positionOf.size(), 4u);
    EXPECT_EQ(s.renderTriangles()[1].v[0], s.renderTriangles()[0].v[0]);
}

TEST(MeshNumbering, DifferentNormalsSplitRenderVerticesOnly)
{
    const Mesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                 {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}},
                 {},
                 {{{0, 1, 2}}, {{3, 4, 5}}}};
    const vrml::Surface s = m.number();
    EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.render.positionOf.size(), 6u);
}

TEST(MeshNumbering, NegativeZeroIsTheSamePointAndNearbyIsNot)
{
    const Mesh m{{{0, 0, 0}, {-0.0f, 0, 0}, {1e-7f, 0, 0}}, {}, {}, {{{0, 1, 2}}}};
    const vrml::Surface s = m.number();
    EXPECT_EQ(s.positions.size(), 2u) << "exact comparison: 1e-7 away is another point";
}

TEST(MeshNumbering, UnusedVerticesAreStillNumbered)
{
    const Mesh m{{{5, 5, 5}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, {}, {{{1, 2, 3}}}};
    const vrml::Surface s = m.number();
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[0], glm::vec3(5, 5, 5));
    EXPECT_EQ(s.triangles[0].v[0], 1u);
}

TEST(MeshNumbering, TrianglesPastTheVertexListAreDropped)
{
    const Mesh m{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, {}, {{{0, 1, 2}}, {{0, 1, 7}}}};
    std::size_t dropped = 0;
    const vrml::Surface s = m.number(&dropped);
    EXPECT_EQ(dropped, 1u);
    EXPECT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.renderTriangles().size(), 1u);
}

}  // namespace
}  // namespace fdp::import
