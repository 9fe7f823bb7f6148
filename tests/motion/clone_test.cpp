#include "clone_fixtures.h"

#include "motion/clone.h"
#include "motion/motion_check.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <string>

namespace fdp::motion {
namespace {

using testing::Face;

struct Source {
    std::unique_ptr<Face> face = testing::generatedFace(0, 9000);
    MotionSet motion = testing::SyntheticMotion(*face).build();
};

const Source& source()
{
    static const Source s;
    return s;
}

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
void expectPlausible(const Face& target, const MotionSet& motion)
{
    const MotionCheckResult check = checkMotion(target.geometry, target.points, motion);
    EXPECT_TRUE(check.ok()) << (check.messages.empty() ? "" : check.messages[0]);
    const glm::vec3 up = target.up();
    const auto pointOffset = [&](const MorphTarget& t, const char* id) {
        const FeaturePoint* p = target.points.find(*parseFeaturePointId(id));
        return testing::dense(t, target.geometry)[std::size_t(p->surface)][std::size_t(p->vertex)];
    };
    const MorphTarget* lid = motion.find(19);
    ASSERT_NE(lid, nullptr);
    const glm::vec3 closed = target.point("3.1") + pointOffset(*lid, "3.1");
    const float irisd = glm::length(target.point("3.1") - target.point("3.3"));
    EXPECT_LT(std::abs(glm::dot(closed - target.point("3.3"), up)), 0.25f * irisd);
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
}

TEST(CloneMotion, OntoOtherGeneratedVariantsMovesPlausibly)
{
    for (int variant : {2, 5}) {
        SCOPED_TRACE("variant " + std::to_string(variant));
        const auto target = testing::generatedFace(variant, 7000);
        const CloneResult r = cloneOnto(*target);
        ASSERT_FALSE(r.motion.empty());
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
    EXPECT_EQ(r.report.fapsSkipped, (std::vector<int>{23}));
    EXPECT_EQ(r.motion.find(23), nullptr);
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
