// fdptool suggest, run as the real binary on a generated face: the written points, the default guide face, the
// exit codes and the messages for bad input.
#include "tool_run.h"
#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fdp {
namespace {

using namespace fdp::cli_test;

ToolRun runTool(const std::string& arguments) { return runFdptool(arguments); }

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

class FdptoolSuggest : public ::testing::Test {
protected:
    // One generated face for the suite (another variant, density and pose than the guide), its answer, and a
    // partial file with the six points issue 6 measures with.
    static void SetUpTestSuite()
    {
        dir = std::filesystem::temp_directory_path() / ("fdptool-suggest-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
        const ToolRun made =
            runTool("make-face -o " + quoted(dir / "face.wrl") + " --vertices 6000 --variant 4 --rotate 8,-22,3");
        ASSERT_EQ(made.exitCode, 0) << made.out;
        truth = readFdpFile((dir / "face.fdp").string()).file;
        FdpFile six;
        for (const FeaturePointId id : {FeaturePointId{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}})
            six.points.push_back(*truth.find(id));
        ASSERT_TRUE(writeFdpFile(six, (dir / "six.fdp").string(), nullptr));
        ASSERT_TRUE(writeFdpFile(truth, (dir / "all.fdp").string(), nullptr));
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(dir); }

    static inline std::filesystem::path dir;
    static inline FdpFile truth;
};

TEST_F(FdptoolSuggest, WritesTheAcceptedPointsAndSuggestionsForTheRest)
{
    const ToolRun r = runTool("suggest " + quoted(dir / "face.wrl") + " --fdp " + quoted(dir / "six.fdp") + " -o " +
                              quoted(dir / "out.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("suggested 78 points ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("from 6 accepted, aligned to the accepted points"), std::string::npos) << r.out;
    const ReadResult out = readFdpFile((dir / "out.fdp").string());
    ASSERT_FALSE(out.hasErrors());
    EXPECT_EQ(out.file.points.size(), 84u);
    EXPECT_EQ(*out.file.find({8, 3}), *truth.find({8, 3}));  // accepted points are kept as they were
    EXPECT_EQ(out.file.surfaces.size(), 7u);                 // with the model's surface records
    // Most suggestions are the true vertex.
    int exact = 0;
    for (const FeaturePoint& p : out.file.points)
        exact += p.surface == truth.find(p.id())->surface && p.vertex == truth.find(p.id())->vertex;
    EXPECT_GT(exact, 60) << r.out;
}

TEST_F(FdptoolSuggest, WithoutPartialPointsAlignsByShapeWithTheStandardGuide)
{
    const ToolRun r = runTool("suggest " + quoted(dir / "face.wrl") + " -o " + quoted(dir / "none.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("suggested 84 points"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("aligned by shape"), std::string::npos) << r.out;
    // Not installed: the guide face of the source tree this build came from.
    EXPECT_NE(r.out.find("guide face " FDP_SOURCE_DIR "/guide_faces/standard.wrl.gz"), std::string::npos) << r.out;
    const ReadResult out = readFdpFile((dir / "none.fdp").string());
    EXPECT_EQ(out.file.points.size(), 84u);
    EXPECT_NE(out.file.headerRest.find("face.wrl"), std::string::npos);
}

TEST_F(FdptoolSuggest, AnotherGuideFace)
{
    // The target's own answer as the guide: every suggestion is the true vertex.
    const ToolRun r = runTool("suggest " + quoted(dir / "face.wrl") + " --guide " + quoted(dir / "face.wrl") +
                              " --fdp " + quoted(dir / "six.fdp") + " -o " + quoted(dir / "self.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("(0 of low confidence)"), std::string::npos) << r.out;
    EXPECT_EQ(readFdpFile((dir / "self.fdp").string()).file.points, truth.points);
}

TEST_F(FdptoolSuggest, NothingToSuggestExitsOne)
{
    const ToolRun r = runTool("suggest " + quoted(dir / "face.wrl") + " --fdp " + quoted(dir / "all.fdp") + " -o " +
                              quoted(dir / "unused.fdp"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("nothing could be suggested"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "unused.fdp"));
}

TEST_F(FdptoolSuggest, BadInputExitsTwoWithFileLineAndColumn)
{
    {
        std::ofstream bad(dir / "bad.fdp");
        bad << "1.0 face.wrl 0 0 0 0 0 0\n    8.3 0.1 zero 0.3 0.10\n";
    }
    const ToolRun badFdp = runTool("suggest " + quoted(dir / "face.wrl") + " --fdp " + quoted(dir / "bad.fdp") +
                                   " -o " + quoted(dir / "x.fdp"));
    EXPECT_EQ(badFdp.exitCode, 2) << badFdp.out;
    EXPECT_NE(badFdp.out.find((dir / "bad.fdp").string() + ":2:"), std::string::npos) << badFdp.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.fdp"));

    {
        std::ofstream bad(dir / "bad.wrl");
        bad << "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 } } }\n";
    }
    const ToolRun badModel = runTool("suggest " + quoted(dir / "bad.wrl") + " -o " + quoted(dir / "x.fdp"));
    EXPECT_EQ(badModel.exitCode, 2) << badModel.out;
    EXPECT_NE(badModel.out.find((dir / "bad.wrl").string() + ":2:"), std::string::npos) << badModel.out;

    const ToolRun noGuideFdp = runTool("suggest " + quoted(dir / "face.wrl") + " --guide " + quoted(dir / "bad.wrl") +
                                       " -o " + quoted(dir / "x.fdp"));
    EXPECT_EQ(noGuideFdp.exitCode, 2) << noGuideFdp.out;

    EXPECT_EQ(runTool("suggest " + quoted(dir / "face.wrl")).exitCode, 2);  // no -o
    EXPECT_EQ(runTool("suggest -o x.fdp").exitCode, 2);                     // no model
    EXPECT_EQ(runTool("suggest " + quoted(dir / "face.wrl") + " --frobnicate -o x.fdp").exitCode, 2);
    const ToolRun help = runTool("suggest --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: fdptool suggest MODEL"), std::string::npos);
}

}  // namespace
}  // namespace fdp
