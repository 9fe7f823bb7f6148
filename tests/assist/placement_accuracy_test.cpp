// Issue 6, "Measure it": on generated faces of other variants, poses, scales and densities than the guide, the
// suggestions' distance from the true points in percent of |3.5 - 2.1|, with 6 points accepted and with none.
#include "generated_faces.h"

#include "assist/suggest.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace fdp::assist {
namespace {

using testing::faceOptions;
using testing::GeneratedFace;

struct Case {
    int variant;
    std::size_t vertices;
    float scale;
    glm::vec3 rotation;
};

// None is the guide's variant 0 at 14000 vertices, scale 1, upright.
const Case kCases[] = {
    {3, 6000, 0.8f, {0.0f, 20.0f, 0.0f}},
    {5, 9000, 1.3f, {-10.0f, -25.0f, 5.0f}},
    {8, 12000, 2.0f, {15.0f, 10.0f, -8.0f}},
    {11, 15000, 0.5f, {5.0f, -35.0f, 0.0f}},
};

const std::vector<FeaturePointId> kAccepted = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

struct Stats {
    double median = 0.0, p90 = 0.0, worst = 0.0;
    std::size_t count = 0;
};

Stats statsOf(std::vector<double> errors)
{
    Stats s;
    s.count = errors.size();
    if (errors.empty())
        return s;
    std::sort(errors.begin(), errors.end());
    const auto at = [&](double q) {
        return errors[std::min(errors.size() - 1, std::size_t(q * double(errors.size())))];
    };
    s.median = at(0.5);
    s.p90 = at(0.9);
    s.worst = errors.back();
    return s;
}

class PlacementAccuracy : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        guide = std::make_unique<GeneratedFace>(testing::guideOptions());
        guideFace = std::make_unique<GuideFace>(GuideFace{guide->geometry, guide->truth});
    }
    static void TearDownTestSuite()
    {
        guideFace.reset();
        guide.reset();
    }

    // Errors in percent of the target's |3.5 - 2.1|, over every face and every point not accepted.
    static std::vector<double> errors(const std::vector<FeaturePointId>& accepted, const char* label)
    {
        std::vector<double> all;
        for (const Case& c : kCases) {
            const GeneratedFace target(faceOptions(c.variant, c.vertices, c.scale, c.rotation));
            const double unit = glm::length(target.truePosition({3, 5}) - target.truePosition({2, 1}));
            // FDP_ASSIST_NO_REGISTER=1 measures the engine without the registration (the "before" figures).
            SuggestOptions options;
            options.registerSurfaces = !std::getenv("FDP_ASSIST_NO_REGISTER");
            const Suggestions s = suggest(*guideFace, target.geometry, target.only(accepted), options);
            std::vector<double> face;
            std::string worst;
            double worstError = -1.0;
            for (const Suggestion& p : s.points) {
                const double e = 100.0 * glm::length(p.position - target.truePosition(p.id)) / unit;
                face.push_back(e);
                // FDP_ASSIST_DEBUG=1 lists the points off by more than 3%.
                if (std::getenv("FDP_ASSIST_DEBUG") && e > 3.0)
                    std::printf(
                        "  %s %.1f%% conf %.2f warp %.3f snap %.3f surf %d/%.2f anchor %.2f residual %.3f "
                        "doubt %d\n",
                        formatFeaturePointId(p.id).c_str(), e, p.confidence, p.warpShift, p.snapDistance,
                        p.vertex.surface, p.surfaceMatch, p.anchorDistance, p.surfaceResidual, int(p.doubt));
                if (e > worstError) {
                    worstError = e;
                    worst = formatFeaturePointId(p.id);
                }
            }
            EXPECT_EQ(s.points.size(), 84u - accepted.size());
            const Stats st = statsOf(face);
            std::printf(
                "[%s] variant %d, %zu vertices, scale %.1f, turned (%g %g %g): median %.2f%%, p90 %.2f%%, "
                "worst %.1f%% (%s), %zu low confidence\n",
                label, c.variant, c.vertices, double(c.scale), double(c.rotation.x), double(c.rotation.y),
                double(c.rotation.z), st.median, st.p90, st.worst, worst.c_str(), s.lowConfidenceCount());
            all.insert(all.end(), face.begin(), face.end());
        }
        return all;
    }

    static inline std::unique_ptr<GeneratedFace> guide;
    static inline std::unique_ptr<GuideFace> guideFace;
};

TEST_F(PlacementAccuracy, SixAcceptedPointsPlaceTheOthersWithinTheGoal)
{
    const Stats st = statsOf(errors(kAccepted, "6 accepted"));
    std::printf("[6 accepted] all faces: %zu points, median %.2f%%, p90 %.2f%%\n", st.count, st.median, st.p90);
    EXPECT_LT(st.median, 2.0);
    EXPECT_LT(st.p90, 5.0);
}

TEST_F(PlacementAccuracy, NoAcceptedPointPlacesTheMedianWithinTheGoal)
{
    const Stats st = statsOf(errors({}, "none accepted"));
    std::printf("[none accepted] all faces: %zu points, median %.2f%%, p90 %.2f%%\n", st.count, st.median, st.p90);
    EXPECT_LT(st.median, 5.0);
}

}  // namespace
}  // namespace fdp::assist
