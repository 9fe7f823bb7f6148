#include "motion/fap_table.h"
#include "fdp/feature_points.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <set>
#include <string>

namespace fdp::motion {
namespace {

TEST(FapTable, HasTheSixtySixLowLevelFapsInNumberOrderEachOnAStandardPoint)
{
    const auto faps = lowLevelFaps();
    ASSERT_EQ(faps.size(), 66u);
    std::set<std::string_view> names;
    for (std::size_t i = 0; i < faps.size(); ++i) {
        const FapInfo& f = faps[i];
        EXPECT_EQ(f.number, int(i) + 3);
        EXPECT_TRUE(names.insert(f.name).second) << f.name;
        auto id = parseFeaturePointId(f.point);
        ASSERT_TRUE(id) << f.name;
        EXPECT_NE(findFeaturePoint(*id), nullptr) << f.name;
        EXPECT_NE(f.fullValue, 0.0f) << f.name;
        EXPECT_LE(f.minValue, std::min(0.0f, f.fullValue)) << f.name;
        EXPECT_GE(f.maxValue, std::max(0.0f, f.fullValue)) << f.name;
        if (!f.bidirectional) {
            EXPECT_EQ(f.minValue, 0.0f) << f.name;
        }
        if (f.number != 29 && f.number != 30) {  // pupil dilation is radial
            EXPECT_NEAR(glm::length(f.direction), 1.0f, 1e-6f) << f.name;
        }
        EXPECT_EQ(findFap(f.name), &f);
        EXPECT_EQ(findFap(f.number), &f);
    }
    EXPECT_EQ(findFap(2), nullptr);
    EXPECT_EQ(findFap(69), nullptr);
}

// The units of shared/mpeg4-feature-points.md, section 1 "FAP -> FAPU units" [SRC].
TEST(FapTable, UnitsAreTheStandardOnes)
{
    const std::set<int> mns{3, 4, 5, 8, 9, 10, 11, 12, 13, 14, 16, 17, 18, 44, 46, 51, 52, 55, 56, 57, 58, 59, 60};
    const std::set<int> mw{6, 7, 15, 43, 45, 53, 54};
    const std::set<int> irisd{19, 20, 21, 22, 29, 30};
    const std::set<int> es{27, 28, 37, 38, 39, 40};
    const std::set<int> au{23, 24, 25, 26, 47, 48, 49, 50};
    for (const FapInfo& f : lowLevelFaps()) {
        FapUnit expected = FapUnit::ENS;
        if (mns.count(f.number))
            expected = FapUnit::MNS;
        else if (mw.count(f.number))
            expected = FapUnit::MW;
        else if (irisd.count(f.number))
            expected = FapUnit::IRISD;
        else if (es.count(f.number))
            expected = FapUnit::ES;
        else if (au.count(f.number))
            expected = FapUnit::AU;
        EXPECT_EQ(f.unit, expected) << f.number << " " << f.name;
        EXPECT_EQ(f.rotation, f.unit == FapUnit::AU) << f.name;
    }
}

// The face's left is +x: the _l_ stretches move along +x, the _r_ ones along -x (facts file, section 0).
TEST(FapTable, LeftIsPlusX)
{
    EXPECT_GT(findFap("stretch_l_cornerlip_o")->direction.x, 0.0f);
    EXPECT_LT(findFap("stretch_r_cornerlip_o")->direction.x, 0.0f);
    EXPECT_EQ(findFap("stretch_l_cornerlip_o")->point, "8.3");
    EXPECT_EQ(findFap("raise_r_cornerlip_o")->point, "8.4");
    EXPECT_LT(findFap("open_jaw")->direction.y, 0.0f);
}

}  // namespace
}  // namespace fdp::motion
