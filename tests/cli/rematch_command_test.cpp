// fdptool rematch, run as a script would: the fixtures are a face reduced to its feature points
// (tests/data/cli/face-points.*), the same face with three vertices added before the skin's points
// (face-added.wrl), and with 8.5's vertex moved as well (face-remodelled.wrl).
#include "tool_run.h"
#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments, bool withStderr = false)
{
    return runFdptool(arguments, withStderr ? Stderr::Folded : Stderr::Dropped);
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

const std::string kData = FDP_TEST_DATA_DIR "/cli/";

std::string outputPath(const std::string& name)
{
    const std::string path = FDP_BINARY_DIR "/tests/" + name;
    std::filesystem::remove(path);
    return path;
}

TEST(FdptoolRematch, AddedVerticesReindexEveryPointAndExitZero)
{
    const std::string out = outputPath("rematch-added.fdp");
    const ToolRun r = run("rematch '" + kData + "face-added.wrl' '" + kData + "face-points.fdp' -o '" + out + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("8.3 re-indexed: 0.8 -> 0.11\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("UL 0 re-indexed: 0.6 -> 0.9\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("3.5 "), std::string::npos) << r.out;  // kept items are not listed
    EXPECT_NE(r.out.find("5 points kept, 22 re-indexed; lip vertices: 0 kept, 2 re-indexed\n"), std::string::npos)
        << r.out;
    const fdp::ReadResult written = fdp::readFdpFile(out);
    ASSERT_TRUE(written.loaded);
    EXPECT_FALSE(written.hasErrors());
    ASSERT_NE(written.file.find({8, 3}), nullptr);
    EXPECT_EQ(written.file.find({8, 3})->vertex, 11);
    EXPECT_EQ(written.file.find({3, 5})->vertex, 2);
    EXPECT_EQ(written.file.surfaces.size(), 6u);          // the current model's layout is recorded
    EXPECT_EQ(written.file.surfaces[0].vertexCount, 27);  // 2 + 22 points + 3 added
    EXPECT_EQ(written.file.headerRest, "face-points 0 0 0 0 0 0");

    // The result matches its model: a second run keeps everything.
    const ToolRun again = run("rematch '" + kData + "face-added.wrl' '" + out + "' -o '" + out + "'");
    EXPECT_EQ(again.exitCode, 0);
    EXPECT_EQ(again.out, "27 points kept; lip vertices: 2 kept\nwrote " + out + "\n");
}

TEST(FdptoolRematch, AMovedVertexAmongAddedOnesIsFlaggedAndWrittenPositionOnly)
{
    const std::string out = outputPath("rematch-remodelled.fdp");
    const ToolRun r = run("rematch '" + kData + "face-remodelled.wrl' '" + kData + "face-points.fdp' -o '" + out + "'");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("8.5 flagged: 0.10 at (1.2 -2.1 2.2) is not in the model any more; place it again\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("1 needs re-positioning (8.5)"), std::string::npos) << r.out;
    const std::string text = readText(out);
    EXPECT_NE(text.find("\n    8.5 1.2 -2.1 2.2\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n    8.6 -1.2 -2.1 2.2 0.14\n"), std::string::npos) << text;
}

TEST(FdptoolRematch, BadInputExitsTwoWithPositionsAndWritesNothing)
{
    const std::string out = outputPath("rematch-bad.fdp");
    ToolRun r = run("rematch '" + kData + "face-points.wrl' '" + kData + "damaged.fdp' -o '" + out + "'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("damaged.fdp:2:13: error: expected a number for the y coordinate, found 'oops'"),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));

    r = run("rematch '" + kData + "broken.wrl' '" + kData + "face-points.fdp' -o '" + out + "'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("broken.wrl:4:1: error:"), std::string::npos) << r.out;
    r = run("rematch '" + kData + "face-points.wrl' /nonexistent.fdp -o '" + out + "'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("/nonexistent.fdp: error: cannot read the file"), std::string::npos) << r.out;
    r = run("rematch '" + kData + "face-points.wrl' '" + kData + "face-points.fdp' -o /nonexistent/dir/x.fdp", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("cannot save '/nonexistent/dir/x.fdp'"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(FdptoolRematch, WrongArgumentsExitTwo)
{
    EXPECT_EQ(run("rematch").exitCode, 2);
    EXPECT_EQ(run("rematch '" + kData + "face-points.wrl' '" + kData + "face-points.fdp'").exitCode, 2);  // no -o
    EXPECT_EQ(run("rematch a.wrl b.fdp c.fdp -o x.fdp").exitCode, 2);
    EXPECT_EQ(run("rematch a.wrl b.fdp -o").exitCode, 2);
    EXPECT_EQ(run("rematch --frobnicate a.wrl b.fdp -o x.fdp").exitCode, 2);
    EXPECT_EQ(run("rematch --help").exitCode, 0);
}

}  // namespace
