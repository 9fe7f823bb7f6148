// Point profiles: the text format (good and bad texts), the built-in sets and the shipped files.

#include "fdp/profile.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fdp {
namespace {

std::vector<FeaturePointId> ids(std::initializer_list<const char*> texts)
{
    std::vector<FeaturePointId> out;
    for (const char* t : texts)
        out.push_back(*parseFeaturePointId(t));
    return out;
}

struct GoodCase {
    const char* text;
    const char* name;
    const char* description;
    std::vector<FeaturePointId> required;
};

TEST(PointProfileRead, GoodTexts)
{
    const std::vector<GoodCase> cases = {
        {"name: Mouth\n8.1 8.2\n", "Mouth", "", ids({"8.1", "8.2"})},
        {"name: Commas\n8.2,8.1 ,2.1\n", "Commas", "", ids({"2.1", "8.1", "8.2"})},
        {"# leading comment\nname:  Spaced name  \ndescription: one line\n3.5\n", "Spaced name", "one line",
         ids({"3.5"})},
        {"name: Range\n2.12-2.14\n", "Range", "", ids({"2.12", "2.13", "2.14"})},
        {"name: Group\ngroup 10 # the ears\n", "Group", "",
         ids({"10.1", "10.2", "10.3", "10.4", "10.5", "10.6", "10.7", "10.8", "10.9", "10.10"})},
        {"name: Mixed\r\ngroup 7, 6.1-6.2\r\n", "Mixed", "", ids({"6.1", "6.2", "7.1"})},
        {"\xEF\xBB\xBFname: Bom\n9.3\n", "Bom", "", ids({"9.3"})},
        {"9.3\nname: Name after ids\n", "Name after ids", "", ids({"9.3"})},
        {"name: Visage\n12.1-12.2\n", "Visage", "", ids({"12.1", "12.2"})},
    };
    for (const GoodCase& c : cases) {
        const ProfileReadResult r = readProfile(c.text, "p.profile");
        ASSERT_TRUE(r.ok) << c.text << (r.diagnostics.empty() ? "" : r.diagnostics.front().format());
        EXPECT_EQ(r.profile.name, c.name) << c.text;
        EXPECT_EQ(r.profile.description, c.description) << c.text;
        EXPECT_EQ(r.profile.required, c.required) << c.text;
    }
}

struct BadCase {
    const char* text;
    const char* diagnostic;  // the first diagnostic, formatted
};

TEST(PointProfileRead, BadTextsNameLineAndColumn)
{
    const std::vector<BadCase> cases = {
        {"name: X\n8.1 13.1\n", "p.profile:2:5: error: unknown feature point 13.1 (groups 2 to 11, and visage's 12)"},
        {"name: X\n2.15\n", "p.profile:2:1: error: unknown feature point 2.15 (groups 2 to 11, and visage's 12)"},
        {"name: X\n8.1, lips\n",
         "p.profile:2:6: error: expected a feature point id such as 8.3, a range such as 2.1-2.14 or 'group N', "
         "found 'lips'"},
        {"name: X\n2.1-3.2\n",
         "p.profile:2:5: error: a range stays inside one group: '2.1-3.2' goes from group 2 "
         "to group 3"},
        {"name: X\n2.5-2.1\n", "p.profile:2:5: error: the range '2.5-2.1' ends before it starts"},
        {"name: X\n2.1-2.15\n", "p.profile:2:5: error: unknown feature point 2.15 (groups 2 to 11, and visage's 12)"},
        {"name: X\ngroup 13\n", "p.profile:2:7: error: expected a group number from 2 to 12 after 'group', found '13'"},
        {"name: X\n 8.1 group\n", "p.profile:2:11: error: expected a group number after 'group'"},
        {"name: X\ncolour: red\n8.1\n",
         "p.profile:2:1: error: unknown key 'colour'; expected 'name:' or 'description:'"},
        {"name: X\nname: Y\n8.1\n", "p.profile:2:1: error: a second 'name:' line; a profile has one name"},
        {"name:\n8.1\n", "p.profile:1:6: error: expected the profile's name after 'name:'"},
        {"8.1\n", "p.profile: error: no 'name: ...' line; a profile needs a name"},
        {"name: Empty\n# nothing\n", "p.profile: error: the profile lists no feature points"},
    };
    for (const BadCase& c : cases) {
        const ProfileReadResult r = readProfile(c.text, "p.profile");
        EXPECT_FALSE(r.ok) << c.text;
        ASSERT_FALSE(r.diagnostics.empty()) << c.text;
        EXPECT_EQ(r.diagnostics.front().format(), c.diagnostic) << c.text;
    }
}

TEST(PointProfileRead, ListingAPointTwiceIsAWarningOnly)
{
    const ProfileReadResult r = readProfile("name: X\n8.1-8.3 8.2\n", "p.profile");
    EXPECT_TRUE(r.ok);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].format(), "p.profile:2:9: warning: 8.2 is listed twice");
    EXPECT_EQ(r.profile.required, ids({"8.1", "8.2", "8.3"}));
}

TEST(PointProfileRead, MissingFileIsNotOk)
{
    const ProfileReadResult r = readProfileFile("/nonexistent/x.profile");
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_NE(r.diagnostics[0].message.find("cannot read the profile"), std::string::npos);
}

TEST(PointProfile, AllStandardHoldsThe84PointsSorted)
{
    const PointProfile p = PointProfile::allStandard();
    ASSERT_EQ(p.required.size(), 84u);
    EXPECT_TRUE(std::is_sorted(p.required.begin(), p.required.end()));
    EXPECT_TRUE(p.isRequired({11, 6}));
    EXPECT_TRUE(p.isRequired({7, 1}));
    EXPECT_FALSE(p.isRequired({12, 1}));
    EXPECT_FALSE(p.isRequired({2, 15}));
}

TEST(PointProfile, FmcSetIsTheFactsFileSection43)
{
    const auto& fmc = fmcCorrespondencePoints();
    EXPECT_EQ(fmc.size(), 55u);
    EXPECT_TRUE(std::is_sorted(fmc.begin(), fmc.end()));
    EXPECT_TRUE(std::adjacent_find(fmc.begin(), fmc.end()) == fmc.end());
    for (const char* in : {"2.1", "2.14", "3.5", "3.6", "3.11", "8.3", "8.4", "9.15", "10.7", "11.3"})
        EXPECT_TRUE(fmcUses(*parseFeaturePointId(in))) << in;
    for (const char* out : {"3.9", "3.13", "6.1", "7.1", "8.9", "9.4", "9.8", "10.1", "11.4", "12.1"})
        EXPECT_FALSE(fmcUses(*parseFeaturePointId(out))) << out;
}

TEST(PointProfile, ShippedFilesEqualTheBuiltInSets)
{
    const ProfileReadResult all = readProfileFile(FDP_PROFILES_DIR "/all-standard.profile");
    ASSERT_TRUE(all.ok);
    EXPECT_TRUE(all.diagnostics.empty());
    EXPECT_EQ(all.profile.name, PointProfile::allStandard().name);
    EXPECT_EQ(all.profile.required, PointProfile::allStandard().required);

    const ProfileReadResult fmc = readProfileFile(FDP_PROFILES_DIR "/fmc-correspondence.profile");
    ASSERT_TRUE(fmc.ok);
    EXPECT_TRUE(fmc.diagnostics.empty()) << fmc.diagnostics.front().format();
    EXPECT_EQ(fmc.profile.required, fmcCorrespondencePoints());
}

}  // namespace
}  // namespace fdp
