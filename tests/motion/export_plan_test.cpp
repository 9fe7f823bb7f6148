// motion/export_plan.h: what the exports share: which FAPs and surfaces move, the offsets at the full value,
// the sequence cleaned of keyframes out of order, and the posed scene fdptool render --pose draws.
#include "export_fixture.h"
#include "motion/export_plan.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace fdp::motion {
namespace {

TEST(ExportPlan, NamesTheFapsAndTheSurfacesTheyReallyMove)
{
    const vrml::Scene scene = test::exportScene();
    const MotionSet motion = test::exportMotion();
    const ExportPlan all = planExport(scene, motion);
    ASSERT_EQ(all.faps.size(), 2u);
    EXPECT_EQ(all.faps[0].fap, 3);
    EXPECT_EQ(all.faps[0].value, 1024.0f);
    EXPECT_EQ(all.faps[0].scale(), 2.0f);
    EXPECT_TRUE(all.moves(0));
    EXPECT_TRUE(all.moves(1));
    EXPECT_FALSE(all.moves(2));  // FAP 3 names it with a zero offset only
    EXPECT_TRUE(all.warnings.empty());
    const int asked[] = {19, 2, 40};
    const ExportPlan some = planExport(scene, motion, asked);
    ASSERT_EQ(some.faps.size(), 1u);
    EXPECT_EQ(some.indexOf(19), 0);
    EXPECT_EQ(some.indexOf(3), -1);
    EXPECT_FALSE(some.moves(0));
    ASSERT_EQ(some.warnings.size(), 2u);
    EXPECT_NE(some.warnings[0].find("FAP 2: no such low-level FAP"), std::string::npos) << some.warnings[0];
    EXPECT_NE(some.warnings[1].find("FAP 40"), std::string::npos) << some.warnings[1];
    const std::vector<glm::vec3> offsets = denseOffsets(all.faps[0], 0, 4);
    EXPECT_EQ(offsets[1], glm::vec3(0, -0.5f, 0));
    EXPECT_EQ(offsets[2], glm::vec3(0.0f));
}

TEST(ExportPlan, CleanSequenceDropsKeyframesOutOfOrder)
{
    std::vector<Keyframe> keys = test::exportKeyframes();
    keys.insert(keys.begin() + 2, keys[1]);  // a second keyframe at 1 s
    const CleanSequence clean = cleanSequence({keys, 0.0f});
    ASSERT_EQ(clean.keyframes.size(), 3u);
    EXPECT_EQ(clean.duration, 2.0f);
    EXPECT_EQ(clean.warnings.size(), 1u);
    EXPECT_EQ(cleanSequence({std::span(keys).first(1), 5.0f}).keyframes.size(), 0u);
    EXPECT_EQ(cleanSequence({keys, 5.0f}).duration, 5.0f);
}

TEST(ExportPlan, PosedSceneMovesThePointsAndRecomputesOnlyTheMovedNormals)
{
    vrml::Scene scene = test::exportScene();
    scene.surfaces[2].render.normals.assign(3, glm::vec3(1, 0, 0));  // deliberately not the geometric normal
    Pose pose;
    pose[19] = 1024.0f;
    const vrml::Scene posed = posedScene(scene, test::exportMotion(), pose);
    EXPECT_EQ(posed.surfaces[1].positions[2], glm::vec3(2.5f, 0.5f, 0));
    EXPECT_EQ(posed.surfaces[0].positions, scene.surfaces[0].positions);
    EXPECT_EQ(posed.surfaces[2].render.normals, scene.surfaces[2].render.normals);
    for (const glm::vec3& n : posed.surfaces[1].render.normals)
        EXPECT_NEAR(glm::dot(n, glm::vec3(0, 0, 1)), 1.0f, 1e-6f);
    // A fold: the skin's vertex 2 pushed out of the plane tilts the normals of the triangles around it.
    MotionSet fold = test::exportMotion();
    fold.targets[0].surfaces[0] = {0, {2}, {{0, 0, 0.5f}}};
    Pose open;
    open[3] = 512.0f;
    const vrml::Scene folded = posedScene(scene, fold, open);
    ASSERT_EQ(folded.surfaces[0].render.normals.size(), 5u);
    EXPECT_LT(folded.surfaces[0].render.normals[1].z, 0.99f);
    EXPECT_NEAR(glm::length(folded.surfaces[0].render.normals[1]), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace fdp::motion
