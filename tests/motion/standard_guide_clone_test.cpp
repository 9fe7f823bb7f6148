// The shipped guide (guide_faces/standard.wrl.gz with its .fdp and motion file), what the editor and fdptool
// clone from, onto the faces an artist brings.
#include "clone_fixtures.h"

#include "motion/animated_guide.h"
#include "motion/clone.h"
#include "motion/motion_check.h"

#include <gtest/gtest.h>

namespace fdp::motion {
namespace {

const AnimatedGuide& standardGuide()
{
    static const AnimatedGuideResult loaded =
        loadAnimatedGuide(std::string(FDP_TEST_DATA_DIR) + "/../../guide_faces/standard.wrl.gz");
    if (!loaded.guide)
        ADD_FAILURE() << loaded.error;
    return *loaded.guide;
}

CloneResult cloneFromStandard(const testing::Face& target)
{
    const AnimatedGuide& guide = standardGuide();
    static const ModelGeometry source = geometryOf(guide.scene);
    return cloneMotion({&source, &guide.points, &guide.motion, &target.geometry, &target.points});
}

TEST(StandardGuideClone, TheShippedGuideHasMotionForSixtyFourFaps)
{
    EXPECT_EQ(standardGuide().motion.targets.size(), 64u);
    EXPECT_EQ(standardGuide().points.points.size(), 84u);
}

TEST(StandardGuideClone, OntoTheRealisticHeadNothingTears)
{
    const auto head = testing::realisticHead();
    if (!head)
        GTEST_SKIP() << testing::headPath() << " is absent";
    const CloneResult r = cloneFromStandard(*head);
    ASSERT_EQ(r.motion.targets.size(), 64u);
    const MotionCheckResult check = checkMotion(head->geometry, head->points, r.motion);
    for (const std::string& m : check.messages)
        ADD_FAILURE() << m;
}

TEST(StandardGuideClone, OntoGeneratedVariantsNothingTears)
{
    for (int variant : {1, 4, 7}) {
        const auto face = testing::generatedFace(variant, 6000);
        const CloneResult r = cloneFromStandard(*face);
        ASSERT_EQ(r.motion.targets.size(), 64u) << "variant " << variant;
        const MotionCheckResult check = checkMotion(face->geometry, face->points, r.motion);
        for (const std::string& m : check.messages)
            ADD_FAILURE() << "variant " << variant << ": " << m;
    }
}

}  // namespace
}  // namespace fdp::motion
