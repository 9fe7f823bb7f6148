#include "motion/expressions.h"
#include "motion/fap_table.h"

#include <gtest/gtest.h>

namespace fdp::motion {
namespace {

TEST(Presets, SixExpressionsAndFourteenVisemesEachWithinTheSliderRanges)
{
    ASSERT_EQ(expressions().size(), 6u);
    ASSERT_EQ(visemes().size(), 14u);
    EXPECT_EQ(expressions()[0].name, "joy");
    EXPECT_EQ(expressions()[5].name, "surprise");
    auto check = [](const Preset& p) {
        EXPECT_FALSE(p.pose.neutral()) << p.name;
        for (int f = 0; f < 3; ++f)
            EXPECT_EQ(p.pose[f], 0.0f) << p.name;
        for (const FapInfo& info : lowLevelFaps()) {
            EXPECT_GE(p.pose[info.number], info.minValue) << p.name << " " << info.name;
            EXPECT_LE(p.pose[info.number], info.maxValue) << p.name << " " << info.name;
        }
    };
    for (const Preset& p : expressions())
        check(p);
    for (const Preset& p : visemes())
        check(p);
}

TEST(Presets, JoyRaisesBothMouthCornersAndSurpriseOpensTheJaw)
{
    const Pose& joy = expressions()[0].pose;
    EXPECT_GT(joy[59], 0.0f);
    EXPECT_EQ(joy[59], joy[60]);
    EXPECT_GT(expressions()[5].pose[3], 0.0f);
    EXPECT_GT(visemes()[9].pose[3], visemes()[0].pose[3]);  // "A:" is open, "p b m" closed
}

TEST(TestSequence, StartsAndEndsNeutralOpensTheJawBlinksAndEasesBetweenKeys)
{
    const auto keys = testSequence();
    ASSERT_GE(keys.size(), 8u);
    EXPECT_TRUE(keys.front().pose.neutral());
    EXPECT_TRUE(keys.back().pose.neutral());
    EXPECT_FLOAT_EQ(testSequenceDuration(), keys.back().time);
    for (std::size_t i = 1; i < keys.size(); ++i)
        EXPECT_GT(keys[i].time, keys[i - 1].time);
    float jaw = 0, blink = 0, smile = 0;
    for (float t = 0; t <= testSequenceDuration(); t += 0.05f) {
        const Pose p = poseAt(keys, t);
        jaw = std::max(jaw, p[3]);
        blink = std::max(blink, p[19]);
        smile = std::max(smile, p[59]);
    }
    EXPECT_GE(jaw, 800.0f);
    EXPECT_GE(blink, 1000.0f);
    EXPECT_GT(smile, 200.0f);
    // Halfway between two keys the smoothstep gives exactly the mean.
    const Pose mid = poseAt(keys, (keys[0].time + keys[1].time) / 2);
    EXPECT_NEAR(mid[3], (keys[0].pose[3] + keys[1].pose[3]) / 2, 1e-3);
    EXPECT_TRUE(poseAt(keys, -1.0f).neutral());
    EXPECT_TRUE(poseAt(keys, 1e6f).neutral());
}

}  // namespace
}  // namespace fdp::motion
