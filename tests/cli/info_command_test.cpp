// Runs the real fdptool binary, as scripts and FMC tools do.
#include "tool_run.h"
#include "image/png_io.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments, bool withStderr = false)
{
    return runFdptool(arguments, withStderr ? Stderr::Folded : Stderr::Dropped);
}

const std::string kData = FDP_TEST_DATA_DIR "/cli/";

TEST(FdptoolInfo, PrintsSurfacesBoundsAndWarnings)
{
    const ToolRun r = run("info '" + kData + "two-shapes.wrl'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("surfaces: 2 (7 vertices, 3 triangles)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Skin"), std::string::npos);
    EXPECT_NE(r.out.find("diffuse 0.8 0.6 0.5, transparency 0.25"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("eye.png"), std::string::npos) << r.out;  // C:\maps\eye.png found beside the model
    EXPECT_EQ(r.out.find("(not found)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("bounds: min -1 0 0  max 1 2 0.25"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("warnings: 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("two-shapes.wrl:10:9: warning: face 1 uses vertex 7"), std::string::npos) << r.out;
}

TEST(FdptoolInfo, JsonFollowsTheDocumentedSchema)
{
    const ToolRun r =
        run("info --json '" + kData +
                "two-shapes.wrl' | python3 -c '"
                "import json, sys\n"
                "d = json.load(sys.stdin)\n"
                "s = d[\"surfaces\"]\n"
                "assert [x[\"index\"] for x in s] == [0, 1]\n"
                "assert s[0][\"name\"] == \"Skin\" and s[1][\"name\"] == \"Head\"\n"
                "assert s[0][\"vertices\"] == 4 and s[0][\"triangles\"] == 2\n"
                "assert s[0][\"material\"][\"transparency\"] == 0.25 and s[0][\"texture\"] is None\n"
                "assert s[1][\"material\"] is None and s[1][\"texture\"][\"path\"].endswith(\"eye.png\")\n"
                "assert d[\"bounds\"] == {\"min\": [-1, 0, 0], \"max\": [1, 2, 0.25]}\n"
                "w = d[\"warnings\"]\n"
                "assert len(w) == 1 and w[0][\"line\"] == 10 and w[0][\"column\"] == 9, w\n"
                "print(\"schema ok\")'",
            true);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("schema ok"), std::string::npos) << r.out;
}

TEST(FdptoolInfo, VerticesAreListedInWorldSpaceSurfaceByDot)
{
    const ToolRun r = run("info --vertices '" + kData + "two-shapes.wrl'");
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out,
              "0.0 -1 0 0\n0.1 1 0 0\n0.2 1 2 0\n0.3 -1 2 0\n1.0 0.5 1 0.25\n1.1 0.6 1 0.25\n1.2 0.5 1.1 0.25\n");
}

TEST(FdptoolInfo, BrokenModelGivesPositionAndNonZeroExit)
{
    const ToolRun r = run("info '" + kData + "broken.wrl'", true);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("broken.wrl:4:1: error: expected SFVec3f (3 numbers) for 'translation' but found '}'"),
              std::string::npos)
        << r.out;
}

// Pixels of the defined-marker green (MarkerStyle::defined) in a PNG fdptool wrote.
int markerPixels(const std::string& png)
{
    fdp::image::TextureImage image;
    if (!fdp::image::readPngFile(png, image))
        return -1;
    int count = 0;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
        count += image.rgba[i] < 90 && image.rgba[i + 1] > 170 && image.rgba[i + 2] < 130;
    return count;
}

TEST(FdptoolRender, DrawsTheModelAndTheFeaturePointsOfAnFdpFile)
{
    const std::string plain = FDP_BINARY_DIR "/tests/render-plain.png";
    const std::string points = FDP_BINARY_DIR "/tests/render-points.png";
    const ToolRun a = run("render '" + kData + "two-shapes.wrl' -o '" + plain + "' --size 320x240 --mode solid", true);
    ASSERT_EQ(a.exitCode, 0) << a.out;
    const ToolRun b = run("render '" + kData + "two-shapes.wrl' -o '" + points +
                              "' --size 320x240 --mode solid --fdp '" + kData + "two-shapes.fdp' --labels",
                          true);
    ASSERT_EQ(b.exitCode, 0) << b.out;
    EXPECT_NE(b.out.find("point 9.3 names 5.9, which the model does not have"), std::string::npos) << b.out;
    EXPECT_EQ(markerPixels(plain), 0);
    EXPECT_GT(markerPixels(points), 20);  // two defined markers of about 9 px across
}

TEST(FdptoolRender, UnreadableFdpIsAnError)
{
    const ToolRun r = run("render '" + kData + "two-shapes.wrl' -o /tmp/x.png --fdp /nonexistent.fdp", true);
    EXPECT_EQ(r.exitCode, 1) << r.out;
}

TEST(FdptoolInfo, WrongArgumentsExitWithTwo)
{
    EXPECT_EQ(run("info").exitCode, 2);
    EXPECT_EQ(run("info --frobnicate x.wrl").exitCode, 2);
    EXPECT_EQ(run("no-such-command").exitCode, 2);
    EXPECT_EQ(run("info /nonexistent.wrl").exitCode, 1);
    EXPECT_EQ(run("--help").exitCode, 0);
}

}  // namespace
