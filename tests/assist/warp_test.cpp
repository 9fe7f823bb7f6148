#include "assist/warp.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <vector>

namespace fdp::assist {
namespace {

const std::vector<glm::dvec3> kFrom = {{0, 0, 0}, {1, 0, 0},       {0, 1, 0},       {0, 0, 1},
                                       {1, 1, 1}, {0.5, 0.2, 0.9}, {-0.4, 0.6, 0.1}};

std::vector<glm::dvec3> bent()
{
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : kFrom)
        to.push_back(p + glm::dvec3(0.1 * p.y * p.y, -0.05 * p.x, 0.2 * p.x * p.z));
    return to;
}

TEST(Warp, InterpolatesItsPairs)
{
    for (const bool affine : {true, false}) {
        const std::vector<glm::dvec3> to = bent();
        const Warp warp(kFrom, to, {.smoothing = 0.0, .affine = affine});
        for (std::size_t i = 0; i < kFrom.size(); ++i)
            EXPECT_LT(glm::length(warp.apply(kFrom[i]) - to[i]), 1e-9) << i << " affine " << affine;
    }
}

TEST(Warp, ReproducesAnAffineMapEverywhere)
{
    const glm::dmat3 a(1.1, 0.1, 0.0, -0.2, 0.9, 0.05, 0.0, 0.3, 1.2);
    const glm::dvec3 b(0.5, -0.25, 2.0);
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : kFrom)
        to.push_back(a * p + b);
    const Warp warp(kFrom, to);
    const glm::dvec3 far(5.0, -3.0, 4.0);
    EXPECT_LT(glm::length(warp.apply(far) - (a * far + b)), 1e-8);
}

TEST(Warp, SmoothingPassesNearRatherThanThrough)
{
    const std::vector<glm::dvec3> to = bent();
    const Warp exact(kFrom, to), smooth(kFrom, to, {.smoothing = 1.0, .affine = true});
    double exactError = 0.0, smoothError = 0.0;
    for (std::size_t i = 0; i < kFrom.size(); ++i) {
        exactError += glm::length(exact.apply(kFrom[i]) - to[i]);
        smoothError += glm::length(smooth.apply(kFrom[i]) - to[i]);
    }
    EXPECT_LT(exactError, 1e-8);
    EXPECT_GT(smoothError, 1e-4);
}

// A local correction passes through its pairs too, but its shift fades with distance: a few widths away the
// warp is the identity, where a thin-plate spline keeps shifting.
TEST(Warp, ALocalCorrectionFadesAwayFromItsPairs)
{
    const std::vector<glm::dvec3> to = bent();
    const Warp local(kFrom, to, {.smoothing = 0.0, .affine = false, .localWidth = 0.3});
    for (std::size_t i = 0; i < kFrom.size(); ++i)
        EXPECT_LT(glm::length(local.apply(kFrom[i]) - to[i]), 1e-9);
    const glm::dvec3 far(6.0, -5.0, 4.0);
    EXPECT_LT(glm::length(local.apply(far) - far), 1e-9);
    const Warp spline(kFrom, to, {.smoothing = 0.0, .affine = false});
    EXPECT_GT(glm::length(spline.apply(far) - far), 1e-3);
}

TEST(Warp, FewOrNoPairs)
{
    EXPECT_TRUE(Warp().identity());
    EXPECT_TRUE(Warp(std::vector<glm::dvec3>{}, std::vector<glm::dvec3>{}).identity());
    const std::vector<glm::dvec3> one = {{1, 2, 3}}, moved = {{1.5, 2, 3}};
    EXPECT_LT(glm::length(Warp(one, moved).apply({7, 7, 7}) - glm::dvec3(7.5, 7, 7)), 1e-12);
    // Two pairs cannot carry an affine part: they are interpolated by a translation and the kernel.
    const std::vector<glm::dvec3> two = {{0, 0, 0}, {1, 0, 0}}, twoMoved = {{0, 0.1, 0}, {1, 0.3, 0}};
    const Warp warp(two, twoMoved);
    EXPECT_LT(glm::length(warp.apply(two[0]) - twoMoved[0]), 1e-12);
    EXPECT_LT(glm::length(warp.apply(two[1]) - twoMoved[1]), 1e-12);
    // Coincident centres make the system singular: the mean displacement is used.
    const std::vector<glm::dvec3> same = {{0, 0, 0}, {0, 0, 0}}, apart = {{1, 0, 0}, {3, 0, 0}};
    EXPECT_LT(glm::length(Warp(same, apart).apply({0, 0, 0}) - glm::dvec3(2, 0, 0)), 1e-12);
}

}  // namespace
}  // namespace fdp::assist
