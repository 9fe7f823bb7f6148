#include "clone_fixtures.h"

#include "motion/clone.h"
#include "motion/motion_check.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <iostream>
#include <map>
#include <atomic>
#include <string>
#include <tuple>

namespace fdp::motion {
namespace {

using testing::Face;

using testing::source;

CloneResult cloneOnto(const Face& target, const CloneOptions& options = {}, const std::atomic<bool>* cancel = nullptr)
{
    CloneInput in;
    in.sourceModel = &source().face->geometry;
    in.sourcePoints = &source().face->points;
    in.sourceMotion = &source().motion;
    in.targetModel = &target.geometry;
    in.targetPoints = &target.points;
    return cloneMotion(in, options, cancel);
}

// The largest difference between the cloned offsets and `expected(source offset)` over every vertex of every
// morph target (a vertex absent on one side counts as not moving).
float worstDifference(const MotionSet& cloned, const Face& target,
                      const std::function<glm::vec3(const glm::vec3&)>& expected)
{
    float worst = 0.0f;
    for (const MorphTarget& t : source().motion.targets) {
        const MorphTarget* c = cloned.find(t.fap);
        EXPECT_NE(c, nullptr) << "FAP " << t.fap;
        if (!c)
            continue;
        EXPECT_EQ(c->value, t.value);
        const auto want = testing::dense(t, source().face->geometry);
        const auto got = testing::dense(*c, target.geometry);
        for (std::size_t s = 0; s < want.size(); ++s)
            for (std::size_t v = 0; v < want[s].size(); ++v)
                worst = std::max(worst, glm::length(got[s][v] - expected(want[s][v])));
    }
    return worst;
}

TEST(CloneMotion, OntoItselfReproducesEveryMorphTarget)
{
    const Face& face = *source().face;
    const CloneResult r = cloneOnto(face);
    ASSERT_FALSE(r.motion.empty()) << (r.report.warnings.empty() ? "" : r.report.warnings[0]);
    EXPECT_EQ(r.motion.targets.size(), source().motion.targets.size());
    EXPECT_TRUE(r.report.missingPoints.empty());
    EXPECT_TRUE(r.report.fapsSkipped.empty());
    EXPECT_GE(r.report.correspondences, 80);
    EXPECT_LE(worstDifference(r.motion, face, [](const glm::vec3& d) { return d; }), 1e-4f * face.mouthWidth());
}

TEST(CloneMotion, OntoAnAffinelyPosedCopyTransformsTheMotionByTheSameMap)
{
    const glm::mat3 turn =
        glm::mat3(glm::vec3(0.94f, 0.17f, -0.29f), glm::vec3(-0.12f, 0.97f, 0.2f), glm::vec3(0.31f, -0.16f, 0.94f));
    const glm::mat3 stretch(glm::vec3(1.3f, 0, 0), glm::vec3(0, 0.85f, 0), glm::vec3(0, 0, 1.1f));
    const glm::mat3 linear = turn * stretch;
    const auto target = testing::generatedFace(0, 9000, linear);
    const CloneResult r = cloneOnto(*target);
    ASSERT_FALSE(r.motion.empty());
    EXPECT_LE(worstDifference(r.motion, *target, [&](const glm::vec3& d) { return linear * d; }),
              0.02f * target->mouthWidth());
}

// The tests of the cloned motion on a face unlike the source: no tear outside the openings, the closed lid meets the
// lower one, the lips do not cross, the teeth and tongue go down with the jaw.
// `leniency`: FAPs allowed a larger stretch, with that limit.
void expectPlausible(const Face& target, const MotionSet& motion, const std::map<int, float>& leniency = {})
{
    const MotionCheckResult check = checkMotion(target.geometry, target.points, motion);
    for (const StretchedTriangle& t : check.stretched) {
        auto lenient = leniency.find(t.fap);
        EXPECT_TRUE(lenient != leniency.end() && t.stretch <= lenient->second)
            << "FAP " << t.fap << " stretches triangle " << t.triangle << " " << t.stretch << "x";
    }
    for (const std::string& m : check.messages)
        std::cout << m << "\n";
    const glm::vec3 up = target.up();
    const auto pointOffset = [&](const MorphTarget& t, const char* id) {
        const FeaturePoint* p = target.points.find(*parseFeaturePointId(id));
        return testing::dense(t, target.geometry)[std::size_t(p->surface)][std::size_t(p->vertex)];
    };
    for (const auto& [fap, top, bottom] : {std::tuple{19, "3.1", "3.3"}, std::tuple{20, "3.2", "3.4"}}) {
        const MorphTarget* lid = motion.find(fap);
        ASSERT_NE(lid, nullptr);
        const glm::vec3 closed = target.point(top) + pointOffset(*lid, top);
        const float irisd = glm::length(target.point(top) - target.point(bottom));
        EXPECT_LT(std::abs(glm::dot(closed - target.point(bottom), up)), 0.05f * irisd) << "FAP " << fap;
    }
    for (const MorphTarget& t : motion.targets)
        for (const auto& [u, l] : {std::pair{"2.2", "2.3"}, std::pair{"2.6", "2.8"}, std::pair{"2.7", "2.9"}}) {
            const float gap = glm::dot(target.point(u) + pointOffset(t, u) - target.point(l) - pointOffset(t, l), up);
            EXPECT_GT(gap, -0.02f * target.mouthWidth()) << "FAP " << t.fap << " crosses " << u << " and " << l;
        }
    const MorphTarget* jaw = motion.find(3);
    ASSERT_NE(jaw, nullptr);
    const float chinDown = -glm::dot(pointOffset(*jaw, "2.1"), up);
    ASSERT_GT(chinDown, 0.0f);
    const auto meanDown = [&](int surface) {
        const auto offsets = testing::dense(*jaw, target.geometry)[std::size_t(surface)];
        float sum = 0.0f;
        for (const glm::vec3& o : offsets)
            sum -= glm::dot(o, up);
        return sum / float(offsets.size());
    };
    for (const char* id : {"9.9", "6.1"}) {
        const int s = target.points.find(*parseFeaturePointId(id))->surface;
        EXPECT_GT(meanDown(s), 0.5f * chinDown) << target.geometry[std::size_t(s)].name;
    }
    const int upperTeeth = target.points.find({9, 8})->surface;
    EXPECT_LT(std::abs(meanDown(upperTeeth)), 0.1f * chinDown);
    // Each eye takes the motion of the eye on its own side.
    const MorphTarget* leftEyeTurn = motion.find(23);
    ASSERT_NE(leftEyeTurn, nullptr);
    const auto turned = testing::dense(*leftEyeTurn, target.geometry);
    const auto meanMove = [&](const char* pupil) {
        const auto& offsets = turned[std::size_t(target.points.find(*parseFeaturePointId(pupil))->surface)];
        float sum = 0.0f;
        for (const glm::vec3& o : offsets)
            sum += glm::length(o);
        return sum / float(offsets.size());
    };
    EXPECT_GT(meanMove("3.5"), 0.0f);
    EXPECT_EQ(meanMove("3.6"), 0.0f);
}

TEST(CloneMotion, OntoOtherGeneratedVariantsMovesPlausibly)
{
    for (int variant : {2, 5}) {
        SCOPED_TRACE("variant " + std::to_string(variant));
        const auto target = testing::generatedFace(variant, 7000);
        const CloneResult r = cloneOnto(*target);
        ASSERT_FALSE(r.motion.empty());
        EXPECT_TRUE(r.report.missingPoints.empty());
        // The refinement added pairs on the skin to the 84 feature points.
        EXPECT_GT(r.report.correspondences, 84 + 50);
        expectPlausible(*target, r.motion);
    }
}

TEST(CloneMotion, OntoTheRealisticHeadMovesPlausibly)
{
    const auto head = testing::realisticHead();
    if (!head)
        GTEST_SKIP() << testing::headPath() << " is absent";
    const CloneResult r = cloneOnto(*head);
    ASSERT_FALSE(r.motion.empty());
    EXPECT_EQ(r.report.missingPoints, (std::vector<FeaturePointId>{{11, 5}}));
    // The head's inner brows (4.1, 4.2) sit 9 mm above its inner eye corners (the guide's 22 mm): raised by 300 ENS
    // (1.5 cm) the skin between tore at 4.5x. The brows' full value is 200 ENS (about 1 cm), a strong natural raise,
    // and every FAP keeps within 3x.
    expectPlausible(*head, r.motion);
}

TEST(CloneMotion, TooFewPointsGiveAnEmptyMotionAndSayWhatToPlace)
{
    auto target = testing::generatedFace(3, 3000);
    std::vector<FeaturePoint> kept;
    for (const FeaturePoint& p : target->points.points)
        if (p.id() == FeaturePointId{8, 3} || p.id() == FeaturePointId{8, 4} || p.id() == FeaturePointId{9, 15})
            kept.push_back(p);
    target->points.points = kept;
    const CloneResult r = cloneOnto(*target);
    EXPECT_TRUE(r.motion.empty());
    ASSERT_EQ(r.report.warnings.size(), 1u);
    EXPECT_NE(r.report.warnings[0].find("place 2.1"), std::string::npos) << r.report.warnings[0];
    EXPECT_NE(r.report.warnings[0].find("3.5"), std::string::npos) << r.report.warnings[0];
    EXPECT_EQ(r.report.missingPoints.size(), source().face->points.points.size() - 3);
}

TEST(CloneMotion, AMissingMovingPointIsReportedAndItsMotionStillCloned)
{
    auto target = testing::generatedFace(4, 5000);
    std::erase_if(target->points.points, [](const FeaturePoint& p) { return p.id() == FeaturePointId{4, 1}; });
    const CloneResult r = cloneOnto(*target);
    EXPECT_EQ(r.report.missingPoints, (std::vector<FeaturePointId>{{4, 1}}));
    ASSERT_NE(r.motion.find(31), nullptr);
    EXPECT_TRUE(r.report.fapsSkipped.empty());
    ASSERT_FALSE(r.report.warnings.empty());
    EXPECT_NE(r.report.warnings.back().find("31 raise_l_i_eyebrow"), std::string::npos) << r.report.warnings.back();
}

TEST(CloneMotion, FapsOfAPartTheFaceLacksAreSkipped)
{
    auto target = testing::generatedFace(1, 5000);
    // Without eyes or skin to fall back on, nothing can take an eyeball's turn.
    for (std::size_t s = 0; s < target->names.size(); ++s)
        if (target->names[s] != "Skin")
            target->positions[s].clear();
    target->rebuildGeometry();
    const CloneResult r = cloneOnto(*target);
    ASSERT_FALSE(r.motion.empty());
    // Skipped: exactly the source FAPs that move nothing of the source's skin (the eyeballs' turns, the tongue).
    std::vector<int> expected;
    for (const MorphTarget& t : source().motion.targets)
        if (std::none_of(t.surfaces.begin(), t.surfaces.end(), [](const auto& d) { return d.surface == 0; }))
            expected.push_back(t.fap);
    EXPECT_NE(std::find(expected.begin(), expected.end(), 23), expected.end());
    EXPECT_NE(std::find(expected.begin(), expected.end(), 43), expected.end());
    EXPECT_EQ(r.report.fapsSkipped, expected);
    for (int fap : expected)
        EXPECT_EQ(r.motion.find(fap), nullptr) << fap;
    EXPECT_NE(r.motion.find(3), nullptr);
}

TEST(CloneMotion, ACancelledCloneStopsWithNoMotion)
{
    const auto target = testing::generatedFace(2, 4000);
    std::atomic<bool> cancel{true};
    const CloneResult r = cloneOnto(*target, {}, &cancel);
    EXPECT_TRUE(r.report.cancelled);
    EXPECT_TRUE(r.motion.empty());
}

TEST(CloneMotion, WithoutInputsSaysWhatIsMissing)
{
    const CloneResult r = cloneMotion(CloneInput{});
    EXPECT_TRUE(r.motion.empty());
    ASSERT_EQ(r.report.warnings.size(), 1u);
}

}  // namespace
}  // namespace fdp::motion
