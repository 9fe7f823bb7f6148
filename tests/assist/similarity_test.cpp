#include "assist/similarity.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace fdp::assist {
namespace {

Similarity known()
{
    Similarity s;
    s.scale = 1.7;
    s.rotation = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::normalize(glm::dvec3(1, 2, -0.5))));
    s.translation = {0.3, -2.0, 5.0};
    return s;
}

std::vector<glm::dvec3> somePoints()
{
    return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, -0.7, 0.2}, {-1, 0.5, 0.8}};
}

TEST(FitSimilarity, RecoversAKnownSimilarity)
{
    const Similarity truth = known();
    const std::vector<glm::dvec3> from = somePoints();
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : from)
        to.push_back(truth.apply(p));
    const std::optional<Similarity> fit = fitSimilarity(from, to);
    ASSERT_TRUE(fit);
    EXPECT_NEAR(fit->scale, 1.7, 1e-9);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(fit->rotation[c][r], truth.rotation[c][r], 1e-9);
    EXPECT_LT(glm::length(fit->translation - truth.translation), 1e-9);
    EXPECT_NEAR(glm::determinant(fit->rotation), 1.0, 1e-9);
}

TEST(FitSimilarity, RigidKeepsScaleOne)
{
    const Similarity truth = known();
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : somePoints())
        to.push_back(truth.apply(p));
    const std::optional<Similarity> fit = fitRigid(somePoints(), to);
    ASSERT_TRUE(fit);
    EXPECT_EQ(fit->scale, 1.0);
}

TEST(FitSimilarity, NeedsThreePointsNotOnALine)
{
    const std::vector<glm::dvec3> two = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_FALSE(fitSimilarity(two, two));
    const std::vector<glm::dvec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    EXPECT_FALSE(fitSimilarity(line, line));
    const std::vector<double> weights = {1, 1, 0, 0, 0, 1};
    EXPECT_TRUE(fitSimilarity(somePoints(), somePoints(), weights));
    const std::vector<double> tooFew = {1, 1, 0, 0, 0, 0};
    EXPECT_FALSE(fitSimilarity(somePoints(), somePoints(), tooFew));
}

TEST(FitSimilarity, InverseAndCompositionUndoEachOther)
{
    const Similarity s = known();
    const glm::dvec3 p(0.25, -1.5, 3.0);
    EXPECT_LT(glm::length(s.inverse().apply(s.apply(p)) - p), 1e-12);
    EXPECT_LT(glm::length(s.after(s.inverse()).apply(p) - p), 1e-12);
    EXPECT_LT(glm::length(s.after(s).apply(p) - s.apply(s.apply(p))), 1e-12);
}

}  // namespace
}  // namespace fdp::assist
