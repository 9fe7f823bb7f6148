#include "assist/point_tree.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace fdp::assist {
namespace {

TEST(PointTree, NearestMatchesBruteForce)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<glm::vec3> points(3000);
    for (glm::vec3& p : points)
        p = {u(random), u(random), 0.2f * u(random)};
    points[10] = glm::vec3(NAN);
    const PointTree tree(points);
    EXPECT_EQ(tree.size(), points.size() - 1);
    for (int q = 0; q < 200; ++q) {
        const glm::vec3 p(1.5f * u(random), 1.5f * u(random), u(random));
        int best = -1;
        float bestDistance = INFINITY;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (i != 10 && glm::length(points[i] - p) < bestDistance) {
                bestDistance = glm::length(points[i] - p);
                best = int(i);
            }
        const PointTree::Hit hit = tree.nearest(p);
        ASSERT_EQ(hit.index, best);
        EXPECT_FLOAT_EQ(hit.distance, bestDistance);
        // Every even index refused: the nearest odd one.
        int odd = -1;
        float oddDistance = INFINITY;
        for (std::size_t i = 1; i < points.size(); i += 2)
            if (glm::length(points[i] - p) < oddDistance) {
                oddDistance = glm::length(points[i] - p);
                odd = int(i);
            }
        EXPECT_EQ(tree.nearest(p, [](int i) { return i % 2 == 1; }).index, odd);
    }
}

TEST(PointTree, EmptyAndNonFinite)
{
    const PointTree empty;
    EXPECT_FALSE(empty.nearest({0, 0, 0}).found());
    const std::vector<glm::vec3> one = {{1, 2, 3}};
    const PointTree tree(one);
    EXPECT_EQ(tree.nearest({0, 0, 0}).index, 0);
    EXPECT_FALSE(tree.nearest(glm::vec3(NAN, 0, 0)).found());
    EXPECT_FALSE(tree.nearest({0, 0, 0}, [](int) { return false; }).found());
    EXPECT_TRUE(PointTree(one, [](int) { return false; }).empty());
}

}  // namespace
}  // namespace fdp::assist
