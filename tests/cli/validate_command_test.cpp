// fdptool validate on the face reduced to its feature points (tests/data/cli/face-points.*).
#include "tool_run.h"
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments, bool withStderr = false)
{
    return runFdptool(arguments, withStderr ? Stderr::Folded : Stderr::Dropped);
}

const std::string kData = FDP_TEST_DATA_DIR "/cli/";
const std::string kModel = "'" + kData + "face-points.wrl' ";
const std::string kProfile = " --profile '" + kData + "face-points.profile'";

TEST(FdptoolValidate, ACorrectSetPasses)
{
    const ToolRun r = run("validate " + kModel + "'" + kData + "face-points.fdp'" + kProfile);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out, "validation passed: 0 errors, 0 warnings (profile 'Face fixture')\n");
}

TEST(FdptoolValidate, SwappedLipCornersFail)
{
    const ToolRun r = run("validate " + kModel + "'" + kData + "face-points-swapped.fdp'" + kProfile);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("error [side] 8.3: 8.3 (Left corner of outer lip contour) is on the face's right side"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("error [side] 8.4: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("validation failed: 2 errors, 0 warnings"), std::string::npos) << r.out;
}

TEST(FdptoolValidate, TheDefaultProfileRequiresAll84)
{
    const ToolRun r = run("validate " + kModel + "'" + kData + "face-points.fdp'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("error [missing] 2.4: 2.4 (Left corner of inner lip contour) is not defined; the profile "
                         "'All 84 MPEG-4 points' requires it"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("validation failed: 57 errors, 0 warnings"), std::string::npos) << r.out;
}

TEST(FdptoolValidate, JsonReport)
{
    const ToolRun r =
        run("validate --json " + kModel + "'" + kData + "face-points-swapped.fdp'" + kProfile +
                " | python3 -c '"
                "import json, sys\n"
                "d = json.load(sys.stdin)\n"
                "assert d[\"passed\"] is False and d[\"errors\"] == 2 and d[\"warnings\"] == 0, d\n"
                "assert d[\"profile\"] == \"Face fixture\" and d[\"fdp\"].endswith(\"face-points-swapped.fdp\")\n"
                "i = d[\"issues\"]\n"
                "assert [(x[\"severity\"], x[\"rule\"], x[\"point\"]) for x in i] == "
                "[(\"error\", \"side\", \"8.3\"), (\"error\", \"side\", \"8.4\")], i\n"
                "assert \"right side\" in i[0][\"message\"]\n"
                "print(\"schema ok\")'",
            true);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("schema ok"), std::string::npos) << r.out;
}

TEST(FdptoolValidate, BadInputExitsTwoWithPositions)
{
    ToolRun r = run("validate " + kModel + "'" + kData + "face-points.fdp' --profile '" + kData + "bad.profile'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("bad.profile:2:5: error: unknown feature point 13.1"), std::string::npos) << r.out;
    r = run("validate " + kModel + "'" + kData + "damaged.fdp'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("damaged.fdp:2:13: error:"), std::string::npos) << r.out;
    r = run("validate '" + kData + "broken.wrl' '" + kData + "face-points.fdp'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("broken.wrl:4:1: error:"), std::string::npos) << r.out;
}

TEST(FdptoolValidate, WrongArgumentsExitTwo)
{
    EXPECT_EQ(run("validate").exitCode, 2);
    EXPECT_EQ(run("validate " + kModel).exitCode, 2);
    EXPECT_EQ(run("validate a.wrl b.fdp --profile").exitCode, 2);
    EXPECT_EQ(run("validate a.wrl b.fdp --frobnicate").exitCode, 2);
    EXPECT_EQ(run("validate --help").exitCode, 0);
}

}  // namespace
