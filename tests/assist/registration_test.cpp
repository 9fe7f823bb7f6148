// Issue 17: the guide registered to heads of other proportions (non-uniform scale), poses and anchor counts, and
// to faces cut short (no ears, no back of the head, no tongue).
#include "generated_faces.h"

#include "assist/suggest.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fdp::assist {
namespace {

using testing::faceOptions;
using testing::GeneratedFace;
using testing::stretchThenTurn;

const std::vector<FeaturePointId> kSix = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

struct Errors {
    std::vector<double> all;
    double median = 0.0, p90 = 0.0, worst = 0.0;
    std::string worstId;
};

// Distances from each suggestion to its true point, in percent of the target's |3.5 - 2.1|.
Errors errorsOf(const Suggestions& s, const GeneratedFace& target)
{
    Errors e;
    const double unit = glm::length(target.truePosition({3, 5}) - target.truePosition({2, 1}));
    for (const Suggestion& p : s.points) {
        const double d = 100.0 * glm::length(p.position - target.truePosition(p.id)) / unit;
        e.all.push_back(d);
        if (d > e.worst) {
            e.worst = d;
            e.worstId = formatFeaturePointId(p.id);
        }
        if (std::getenv("FDP_ASSIST_DEBUG") && d > 3.0)
            std::printf("  %s %.1f%%\n", formatFeaturePointId(p.id).c_str(), d);
    }
    std::vector<double> sorted = e.all;
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty()) {
        e.median = sorted[sorted.size() / 2];
        e.p90 = sorted[std::min(sorted.size() - 1, std::size_t(0.9 * double(sorted.size())))];
    }
    return e;
}

GuideFace smallGuide()
{
    static const GeneratedFace guide(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)));
    return {guide.geometry, guide.truth};
}

TEST(Registration, SixAnchorsFitAHeadOfOtherProportionsEarsIncluded)
{
    const GeneratedFace target(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)),
                               stretchThenTurn({41.0f, 36.0f, 44.0f}, {0.0f, glm::degrees(0.45f), 0.0f}));
    const Suggestions s = suggest(smallGuide(), target.geometry, target.only(kSix));
    const Errors e = errorsOf(s, target);
    std::printf("[stretched, 6 anchors] median %.2f%%, p90 %.2f%%, worst %.1f%% (%s)\n", e.median, e.p90, e.worst,
                e.worstId.c_str());
    EXPECT_EQ(s.points.size(), 78u);
    EXPECT_LT(e.p90, 5.0);
}

}  // namespace
}  // namespace fdp::assist
