// stretchedTriangles: the triangles a pose stretches beyond a factor of their neutral longest edge, for lip mode's
// Open the mouth.
#include "motion/pose_stretch.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace fdp::motion {
namespace {

// Two unit triangles sharing the edge 1-2: (0, 1, 2) and (1, 3, 2).
struct Strip {
    std::vector<glm::vec3> positions{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<std::array<std::uint32_t, 3>> triangles{{0, 1, 2}, {1, 3, 2}};
    ModelGeometry model() const { return {SurfaceGeometry("skin", positions, TriangleView::of(triangles))}; }
};

TEST(PoseStretch, TheNeutralPoseStretchesNothing)
{
    const Strip strip;
    const std::vector<std::vector<glm::vec3>> posed{strip.positions};
    EXPECT_TRUE(stretchedTriangles(strip.model(), posed, 3.0f).empty());
}

TEST(PoseStretch, AVertexPulledFarStretchesOnlyItsTriangles)
{
    const Strip strip;
    std::vector<std::vector<glm::vec3>> posed{strip.positions};
    posed[0][3] = {1.0f, 6.0f, 0.0f};  // vertex 3 is only in triangle 1
    const std::vector<PoseStretch> found = stretchedTriangles(strip.model(), posed, 3.0f, nullptr, 3);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].triangle.triangle, 1u);
    EXPECT_EQ(found[0].triangle.surface, 0);
    EXPECT_EQ(found[0].triangle.fap, 3);
    // The longest posed edge is 1-3, 6 long; the neutral longest is 1-2, sqrt(2).
    EXPECT_NEAR(found[0].triangle.stretch, 6.0f / std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(found[0].centroid.y, (0.0f + 6.0f + 1.0f) / 3.0f, 1e-5f);
}

TEST(PoseStretch, AStretchBelowTheFactorIsNotATear)
{
    const Strip strip;
    std::vector<std::vector<glm::vec3>> posed{strip.positions};
    posed[0][3] = {1.0f, 3.0f, 0.0f};  // edge 1-3 becomes 3: 2.12x the neutral sqrt(2)
    EXPECT_TRUE(stretchedTriangles(strip.model(), posed, 3.0f).empty());
    EXPECT_EQ(stretchedTriangles(strip.model(), posed, 2.0f).size(), 1u);
}

TEST(PoseStretch, ASurfaceWhosePoseHasAnotherCountIsSkipped)
{
    const Strip strip;
    std::vector<std::vector<glm::vec3>> posed{strip.positions};
    posed[0][3] = {1.0f, 6.0f, 0.0f};
    posed[0].pop_back();
    EXPECT_TRUE(stretchedTriangles(strip.model(), posed, 3.0f).empty());
}

}  // namespace
}  // namespace fdp::motion
