// motion/pose_text.h: --pose and --faps as the user types them, and the position of a mistake.
#include "motion/pose_text.h"

#include <gtest/gtest.h>

namespace fdp::motion {
namespace {

TEST(PoseText, ReadsNumbersAndNames)
{
    const PoseText p = parsePose("3=600, open_jaw_x=1");
    EXPECT_FALSE(p.ok);
    const PoseText q = parsePose("3=600,Stretch_L_Cornerlip=-100 , 19 = 1e2");
    ASSERT_TRUE(q.ok) << q.error;
    EXPECT_EQ(q.pose[3], 600.0f);
    EXPECT_EQ(q.pose[6], -100.0f);
    EXPECT_EQ(q.pose[19], 100.0f);
    EXPECT_EQ(q.pose[4], 0.0f);
}

struct BadPose {
    const char* text;
    const char* error;
};

TEST(PoseText, NamesTheMistakeAndWhereItIs)
{
    const BadPose cases[] = {
        {"", "no FAP values given"},
        {"3=600,opne_jaw=600", "at character 7 ('opne_jaw=600'): unknown FAP 'opne_jaw'"},
        {"3=600,,4=1", "at character 7 (''): expected FAP=VALUE"},
        {"3", "at character 1 ('3'): expected FAP=VALUE"},
        {"2=100", "at character 1 ('2=100'): no low-level FAP 2"},
        {"3=abc", "at character 1 ('3=abc'): the value 'abc' is not a number"},
        {"3=6OO", "the value '6OO' is not a number"},
        {"3=inf", "the value 'inf' is not a number"},
        {"3=1, open_jaw=2", "at character 6 ('open_jaw=2'): FAP 3 is given twice"},
        {"=5", "no FAP given"},
    };
    for (const BadPose& c : cases) {
        const PoseText p = parsePose(c.text);
        EXPECT_FALSE(p.ok) << c.text;
        EXPECT_NE(p.error.find(c.error), std::string::npos) << c.text << ": " << p.error;
    }
}

TEST(FapListText, ReadsNumbersNamesRangesAndGroups)
{
    const FapListText list = parseFapList("19, open_jaw,3-5,jaw");
    ASSERT_TRUE(list.ok) << list.error;
    EXPECT_EQ(list.faps, (std::vector<int>{3, 4, 5, 14, 15, 18, 19}));
    EXPECT_FALSE(parseFapList("5-3").ok);
    EXPECT_NE(parseFapList("3,99").error.find("at character 3 ('99')"), std::string::npos);
    EXPECT_FALSE(parseFapList("").ok);
}

}  // namespace
}  // namespace fdp::motion
