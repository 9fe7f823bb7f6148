// The MPEG-4 feature point catalogue: sizes, order, mirror partners and the id syntax.

#include "fdp/feature_points.h"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>

namespace fdp {
namespace {

TEST(FeaturePoints, HasThe84StandardPointsAndVisagesGroup12)
{
    EXPECT_EQ(standardFeaturePoints().size(), 84u);
    EXPECT_EQ(allFeaturePoints().size(), 84u + 47u);
    for (const FeaturePointInfo& p : standardFeaturePoints())
        EXPECT_TRUE(p.standard) << formatFeaturePointId(p.id);
    for (const FeaturePointInfo& p : allFeaturePoints().subspan(84)) {
        EXPECT_FALSE(p.standard);
        EXPECT_EQ(p.id.group, 12);
        EXPECT_FALSE(p.partner.has_value());
        EXPECT_FALSE(p.description.empty());
    }
}

TEST(FeaturePoints, GroupSizesAreTheStandards)
{
    const std::map<int, int> expected = {{2, 14}, {3, 14}, {4, 6},   {5, 4},  {6, 4},  {7, 1},
                                         {8, 10}, {9, 15}, {10, 10}, {11, 6}, {12, 47}};
    std::map<int, int> counted;
    for (const FeaturePointInfo& p : allFeaturePoints())
        ++counted[p.id.group];
    EXPECT_EQ(counted, expected);
    for (const auto& [group, size] : expected)
        EXPECT_EQ(groupSize(group), size) << group;
    EXPECT_EQ(groupSize(1), 0);
    EXPECT_EQ(groupSize(13), 0);
}

TEST(FeaturePoints, AreInGroupIndexOrderAndFoundById)
{
    std::optional<FeaturePointId> previous;
    int position = 0;
    for (const FeaturePointInfo& p : allFeaturePoints()) {
        if (previous && previous->group == p.id.group) {
            EXPECT_EQ(p.id.index, previous->index + 1);
        } else {
            EXPECT_EQ(p.id.index, 1);
        }
        if (previous) {
            EXPECT_LT(*previous, p.id);
        }
        EXPECT_EQ(findFeaturePoint(p.id), &p);
        EXPECT_EQ(catalogueIndex(p.id), position++);
        EXPECT_EQ(p.groupName, groupName(p.id.group));
        EXPECT_FALSE(p.description.empty());
        previous = p.id;
    }
}

TEST(FeaturePoints, GroupNamesComeFromTheFactsFile)
{
    EXPECT_EQ(groupName(2), "chin, jaw, inner lips");
    EXPECT_EQ(groupName(3), "eyes");
    EXPECT_EQ(groupName(8), "outer lips");
    EXPECT_EQ(groupName(11), "head");
    EXPECT_EQ(groupName(13), "");
}

TEST(FeaturePoints, UnknownIdsAreNotFound)
{
    for (FeaturePointId id :
         {FeaturePointId{13, 1}, FeaturePointId{2, 15}, FeaturePointId{2, 0}, FeaturePointId{1, 1},
          FeaturePointId{0, 5}, FeaturePointId{12, 48}, FeaturePointId{7, 2}, FeaturePointId{-2, 1}}) {
        EXPECT_EQ(findFeaturePoint(id), nullptr) << formatFeaturePointId(id);
        EXPECT_EQ(catalogueIndex(id), -1);
        EXPECT_FALSE(mirrorPartner(id).has_value());
    }
}

TEST(FeaturePoints, EveryPartnerIsMutualAndOnTheOtherSide)
{
    int pairs = 0;
    for (const FeaturePointInfo& p : standardFeaturePoints()) {
        const std::string name = formatFeaturePointId(p.id);
        if (!p.partner) {
            EXPECT_EQ(p.side, FaceSide::Midline) << name;
            continue;
        }
        ++pairs;
        const FeaturePointInfo* q = findFeaturePoint(*p.partner);
        ASSERT_NE(q, nullptr) << name;
        EXPECT_NE(q->id, p.id) << name;
        EXPECT_EQ(q->id.group, p.id.group) << name;
        ASSERT_TRUE(q->partner.has_value()) << name;
        EXPECT_EQ(*q->partner, p.id) << name;
        EXPECT_TRUE(p.side == FaceSide::Left || p.side == FaceSide::Right) << name;
        EXPECT_NE(q->side, p.side) << name;
    }
    // 84 points of which 20 lie on the midline.
    EXPECT_EQ(pairs, 64);
}

struct PartnerRow {
    FeaturePointId id;
    std::optional<FeaturePointId> partner;
    FaceSide side;
};

TEST(FeaturePoints, KnownPartners)
{
    const PartnerRow rows[] = {
        {{8, 3}, FeaturePointId{8, 4}, FaceSide::Left},   {{8, 4}, FeaturePointId{8, 3}, FaceSide::Right},
        {{3, 5}, FeaturePointId{3, 6}, FaceSide::Left},   {{3, 6}, FeaturePointId{3, 5}, FaceSide::Right},
        {{2, 4}, FeaturePointId{2, 5}, FaceSide::Left},   {{3, 7}, FeaturePointId{3, 12}, FaceSide::Left},
        {{3, 8}, FeaturePointId{3, 11}, FaceSide::Right}, {{8, 9}, FeaturePointId{8, 10}, FaceSide::Right},
        {{2, 1}, std::nullopt, FaceSide::Midline},        {{7, 1}, std::nullopt, FaceSide::Midline},
        {{8, 1}, std::nullopt, FaceSide::Midline},        {{9, 15}, std::nullopt, FaceSide::Midline},
        {{12, 1}, std::nullopt, FaceSide::Unknown},
    };
    for (const PartnerRow& row : rows) {
        const std::string name = formatFeaturePointId(row.id);
        EXPECT_EQ(mirrorPartner(row.id), row.partner) << name;
        ASSERT_NE(findFeaturePoint(row.id), nullptr) << name;
        EXPECT_EQ(findFeaturePoint(row.id)->side, row.side) << name;
    }
    EXPECT_EQ(findFeaturePoint({8, 3})->description, "Left corner of outer lip contour");
}

struct IdRow {
    const char* text;
    std::optional<FeaturePointId> id;
};

TEST(FeaturePoints, IdsParse)
{
    const IdRow rows[] = {
        {"8.10", FeaturePointId{8, 10}},
        {"8.1", FeaturePointId{8, 1}},
        {"2.14", FeaturePointId{2, 14}},
        {"12.47", FeaturePointId{12, 47}},
        {"13.1", FeaturePointId{13, 1}},
        {"08.01", FeaturePointId{8, 1}},
        {"8.", std::nullopt},
        {".1", std::nullopt},
        {"8", std::nullopt},
        {"8.x", std::nullopt},
        {"-8.1", std::nullopt},
        {"8.-1", std::nullopt},
        {"8.1.2", std::nullopt},
        {" 8.1", std::nullopt},
        {"8.1 ", std::nullopt},
        {"8e1.1", std::nullopt},
        {"", std::nullopt},
        {"99999999999.1", std::nullopt},
    };
    for (const IdRow& row : rows)
        EXPECT_EQ(parseFeaturePointId(row.text), row.id) << '"' << row.text << '"';
}

TEST(FeaturePoints, IdsFormatAndRoundTrip)
{
    EXPECT_EQ(formatFeaturePointId({8, 10}), "8.10");
    EXPECT_EQ(formatFeaturePointId({8, 1}), "8.1");
    EXPECT_NE(parseFeaturePointId("8.10"), parseFeaturePointId("8.1"));
    for (const FeaturePointInfo& p : allFeaturePoints())
        EXPECT_EQ(parseFeaturePointId(formatFeaturePointId(p.id)), p.id);
}

}  // namespace
}  // namespace fdp
