// fdptool export and import (docs/point-formats.md) on the face reduced to its feature points
// (tests/data/cli/face-points.*).
#include "tool_run.h"
#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments, bool withStderr = false)
{
    return runFdptool(arguments, withStderr ? Stderr::Folded : Stderr::Dropped);
}

std::string readAll(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::string kData = FDP_TEST_DATA_DIR "/cli/";
const std::string kModel = "'" + kData + "face-points.wrl' ";
const std::string kFdp = "'" + kData + "face-points.fdp' ";

class FdptoolExport : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fdptool-export-" + std::to_string(getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string path(const std::string& name) const { return (m_dir / name).string(); }

    std::filesystem::path m_dir;
};

TEST_F(FdptoolExport, JsonCarriesSurfaceNames)
{
    const ToolRun r = run("export " + kModel + kFdp + "--format json -o '" + path("p.json") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("wrote 27 points to "), std::string::npos) << r.out;
    const std::string json = readAll(path("p.json"));
    EXPECT_NE(json.find("\"model\": \"face-points.wrl\""), std::string::npos) << json;
    EXPECT_NE(json.find("{\"index\": 1, \"name\": \"LeftEye\", \"vertexCount\": 3}"), std::string::npos) << json;
    EXPECT_NE(json.find("{\"id\": \"3.5\", \"position\": [3, 3, 1.1], \"surface\": 1, \"surfaceName\": \"LeftEye\", "
                        "\"vertex\": 2}"),
              std::string::npos)
        << json;
}

TEST_F(FdptoolExport, EveryFormatWrites)
{
    const std::pair<const char*, const char*> kMarks[] = {{"json", "{\"id\": \"8.3\", \"position\": [2.5, -2.6, 1.5]"},
                                                          {"csv", "\n8.3,2.5,-2.6,1.5,0,Skin,8\n"},
                                                          {"pp", "name=\"8.3\""},
                                                          {"ljson", "[2.5, -2.6, 1.5]"},
                                                          {"xface", "<fdp name=\"8.3\" index=\"8\" affects=\"Skin\">"}};
    for (const auto& [format, mark] : kMarks) {
        SCOPED_TRACE(format);
        const ToolRun r = run("export " + kModel + kFdp + "--format " + format + " -o -");
        EXPECT_EQ(r.exitCode, 0);
        EXPECT_NE(r.out.find(mark), std::string::npos) << r.out;
    }
    const ToolRun x = run("export " + kModel + kFdp + "--format xface -o -");
    EXPECT_NE(x.out.find("<fdp name=\"3.6\" index=\"2\" affects=\"RightEye\">"), std::string::npos) << x.out;
}

// The .fdp the import writes equals the original point for point: ids, positions, surfaces and vertices.
void expectSamePoints(const std::string& written)
{
    const fdp::ReadResult original = fdp::readFdpFile(kData + "face-points.fdp");
    const fdp::ReadResult back = fdp::readFdpFile(written);
    ASSERT_TRUE(back.loaded && !back.hasErrors());
    ASSERT_EQ(back.file.points.size(), original.file.points.size());
    for (const fdp::FeaturePoint& p : original.file.points) {
        const fdp::FeaturePoint* q = back.file.find(p.id());
        ASSERT_NE(q, nullptr) << fdp::formatFeaturePointId(p.id());
        EXPECT_EQ(*q, p) << fdp::formatFeaturePointId(p.id());
    }
}

TEST_F(FdptoolExport, CsvAndJsonImportBackToTheSameFdp)
{
    for (const char* format : {"json", "csv"}) {
        SCOPED_TRACE(format);
        const std::string exported = path(std::string("p.") + format);
        ASSERT_EQ(run("export " + kModel + kFdp + "--format " + format + " -o '" + exported + "'").exitCode, 0);
        const ToolRun r =
            run("import " + kModel + "'" + exported + "' --format " + format + " -o '" + path("back.fdp") + "'");
        ASSERT_EQ(r.exitCode, 0) << r.out;
        EXPECT_NE(r.out.find("3.5: on its vertex 1.2 as given\n"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("wrote 27 points to "), std::string::npos) << r.out;
        expectSamePoints(path("back.fdp"));
    }
}

TEST_F(FdptoolExport, PpImportSnapsToTheNearestVertexAndSaysSo)
{
    ASSERT_EQ(run("export " + kModel + kFdp + "--format pp -o '" + path("p.pp") + "'").exitCode, 0);
    const ToolRun r = run("import " + kModel + "'" + path("p.pp") + "' --format pp -o '" + path("back.fdp") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("8.3: snapped to the nearest vertex 0.8 (Skin, distance 0)\n"), std::string::npos) << r.out;
    expectSamePoints(path("back.fdp"));
}

TEST_F(FdptoolExport, MalformedImportNamesLineAndColumnAndWritesNothing)
{
    {
        std::ofstream bad(path("bad.csv"));
        bad << "id,x,y,z\n8.3,1,2,3\n2.1,0,oops,0\n";
    }
    const ToolRun r =
        run("import " + kModel + "'" + path("bad.csv") + "' --format csv -o '" + path("out.fdp") + "'", true);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("bad.csv:3:7: error: expected a number for y, found 'oops'"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("out.fdp")));
}

TEST_F(FdptoolExport, WrongArgumentsExitTwo)
{
    EXPECT_EQ(run("export").exitCode, 2);
    EXPECT_EQ(run("export " + kModel + kFdp + "-o -").exitCode, 2);
    EXPECT_EQ(run("export " + kModel + kFdp + "--format obj -o -").exitCode, 2);
    EXPECT_EQ(run("export " + kModel + kFdp + "--format json").exitCode, 2);
    EXPECT_EQ(run("import " + kModel + kFdp + "--format xface -o x.fdp").exitCode, 2);
    EXPECT_EQ(run("export --help").exitCode, 0);
    EXPECT_EQ(run("import --help").exitCode, 0);
}

}  // namespace
