// fdptool lips, run as the real binary on a generated face and on the fixtures of the other commands.
#include "tool_run.h"
#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments, bool withStderr = false)
{
    return runFdptool(arguments, withStderr ? Stderr::Folded : Stderr::Dropped);
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        result.push_back(line);
    return result;
}

const std::string kData = FDP_TEST_DATA_DIR "/cli/";

// The counts line and the doubtful lines of one run.
struct LipsReport {
    int region = 0, upper = 0, lower = 0, doubtful = 0, wrong = 0, ambiguous = 0;
    std::vector<std::smatch> doubtfulLines;
    std::vector<std::string> text;
};

LipsReport parse(const std::string& out)
{
    LipsReport r;
    r.text = lines(out);
    static const std::regex region(
        R"(lip region: (\d+) vertices; lips (cut apart at the mouth|joined across the mouth opening))");
    static const std::regex counts(
        R"(upper (\d+), lower (\d+), doubtful (\d+) \((\d+) FMC's rule gets wrong, (\d+) ambiguous\))");
    static const std::regex doubtful(R"((\d+)\.(\d+) fmc=(upper|lower) now=(upper|lower)( ambiguous)?)");
    for (const std::string& line : r.text) {
        std::smatch m;
        if (std::regex_match(line, m, region)) {
            r.region = std::stoi(m[1]);
        } else if (std::regex_match(line, m, counts)) {
            r.upper = std::stoi(m[1]);
            r.lower = std::stoi(m[2]);
            r.doubtful = std::stoi(m[3]);
            r.wrong = std::stoi(m[4]);
            r.ambiguous = std::stoi(m[5]);
        } else if (std::regex_match(line, m, doubtful)) {
            r.doubtfulLines.push_back(m);
        }
    }
    return r;
}

class FdptoolLips : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fdptool-lips-" + std::to_string(getpid()));
        std::filesystem::create_directories(m_dir);
        const ToolRun made = run("make-face -o '" + path("face.wrl") + "' --vertices 3000", true);
        ASSERT_EQ(made.exitCode, 0) << made.out;
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string path(const char* name) const { return (m_dir / name).string(); }
    std::string quoted(const char* name) const { return "'" + path(name) + "'"; }

    std::filesystem::path m_dir;
};

TEST_F(FdptoolLips, PrintsCountsAndOneLinePerDoubtfulVertex)
{
    const ToolRun r = run("lips " + quoted("face.wrl") + " " + quoted("face.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const LipsReport report = parse(r.out);
    EXPECT_GT(report.region, 100) << r.out;
    EXPECT_EQ(report.upper + report.lower, report.region);
    EXPECT_GT(report.upper, 50);
    EXPECT_GT(report.lower, 50);
    EXPECT_EQ(report.doubtful, report.wrong + report.ambiguous);
    ASSERT_EQ(int(report.doubtfulLines.size()), report.doubtful) << r.out;
    EXPECT_EQ(report.text.size(), 2 + report.doubtfulLines.size()) << r.out;  // nothing else on a plain file
    int ambiguous = 0;
    for (const std::smatch& m : report.doubtfulLines) {
        EXPECT_EQ(m[1], "0") << m[0];  // the lips are on the skin
        if (m[5].matched)
            ++ambiguous;
        else
            EXPECT_NE(m[3], m[4]) << m[0];  // not ambiguous: doubtful because the estimate disagrees with FMC
    }
    EXPECT_EQ(ambiguous, report.ambiguous);
}

TEST_F(FdptoolLips, WritesTheListsAndReadsThemBack)
{
    ToolRun r = run("lips " + quoted("face.wrl") + " " + quoted("face.fdp") + " -o " + quoted("lips.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const LipsReport first = parse(r.out);
    EXPECT_NE(r.out.find("wrote " + path("lips.fdp") + " (" + std::to_string(first.upper) + " upper, " +
                         std::to_string(first.lower) + " lower lip vertices)"),
              std::string::npos)
        << r.out;
    fdp::ReadResult read = fdp::readFdpFile(path("lips.fdp"));
    ASSERT_TRUE(read.loaded && !read.hasErrors());
    EXPECT_EQ(int(read.file.upperLip.size()), first.upper);
    EXPECT_EQ(int(read.file.lowerLip.size()), first.lower);
    EXPECT_EQ(read.file.points.size(), 84u);

    // The artist moves the first doubtful vertex to the other lip; reopening shows it there.
    ASSERT_FALSE(first.doubtfulLines.empty());
    const std::smatch& moved = first.doubtfulLines.front();
    const int surface = std::stoi(moved[1]), vertex = std::stoi(moved[2]);
    const bool wasUpper = moved[4] == "upper";
    auto& from = wasUpper ? read.file.upperLip : read.file.lowerLip;
    auto& to = wasUpper ? read.file.lowerLip : read.file.upperLip;
    const auto it = std::find_if(from.begin(), from.end(),
                                 [&](const fdp::LipVertex& v) { return v.surface == surface && v.vertex == vertex; });
    ASSERT_NE(it, from.end());
    to.push_back(*it);
    from.erase(it);
    ASSERT_TRUE(fdp::writeFdpFile(read.file, path("edited.fdp"), nullptr));

    r = run("lips " + quoted("face.wrl") + " " + quoted("edited.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const LipsReport second = parse(r.out);
    EXPECT_EQ(second.upper, first.upper + (wasUpper ? -1 : 1));
    EXPECT_NE(r.out.find("from the file's lists: " + std::to_string(first.region) + " vertices"), std::string::npos)
        << r.out;
    const std::string expected = std::string(moved[1]) + "." + std::string(moved[2]) + " fmc=" + std::string(moved[3]) +
                                 " now=" + (wasUpper ? "lower" : "upper");
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
}

TEST(FdptoolLipsInput, MissingPointsAreNamedWithExitOne)
{
    const ToolRun r = run("lips '" + kData + "face-points.wrl' '" + kData + "face-points.fdp'", true);
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("Lip mode needs 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 8.7 and 8.8, which are not defined yet."),
              std::string::npos)
        << r.out;
}

TEST(FdptoolLipsInput, BadInputExitsTwoWithPositions)
{
    ToolRun r = run("lips '" + kData + "broken.wrl' '" + kData + "face-points.fdp'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("broken.wrl:4:1: error:"), std::string::npos) << r.out;
    r = run("lips '" + kData + "face-points.wrl' '" + kData + "damaged.fdp'", true);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("damaged.fdp:2:13: error:"), std::string::npos) << r.out;
    r = run("lips '" + kData + "face-points.wrl' '" + kData + "no-such.fdp'", true);
    EXPECT_EQ(r.exitCode, 2);
}

TEST(FdptoolLipsInput, WrongArgumentsExitTwo)
{
    EXPECT_EQ(run("lips").exitCode, 2);
    EXPECT_EQ(run("lips a.wrl").exitCode, 2);
    EXPECT_EQ(run("lips a.wrl b.fdp c.fdp").exitCode, 2);
    EXPECT_EQ(run("lips a.wrl b.fdp -o").exitCode, 2);
    EXPECT_EQ(run("lips a.wrl b.fdp --frobnicate").exitCode, 2);
    EXPECT_EQ(run("lips --help").exitCode, 0);
}

}  // namespace
