// fdptool convert (docs/model-formats.md): other formats to VRML97 with the numbering kept, so a .fdp made on
// the input refers to the output; and every command reads the other formats (info, validate).
#include "tool_run.h"
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace fdp::cli_test;

ToolRun run(const std::string& arguments) { return runFdptool(arguments); }

const std::string kData = FDP_TEST_DATA_DIR "/formats/";

class FdptoolConvert : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fdptool-convert-" + std::to_string(getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string path(const std::string& name) const { return (m_dir / name).string(); }

    std::filesystem::path m_dir;
};

TEST_F(FdptoolConvert, ObjBecomesVrmlWithTheSameVertices)
{
    const ToolRun r = run("convert '" + kData + "two_groups.obj' -o '" + path("face.wrl") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("wrote 2 surfaces, 12 vertices, 9 triangles"), std::string::npos) << r.out;
    // `info --vertices` prints "s.v x y z", what a .fdp line must agree with: the same for input and output.
    const ToolRun before = run("info --vertices '" + kData + "two_groups.obj'");
    const ToolRun after = run("info --vertices '" + path("face.wrl") + "'");
    ASSERT_EQ(before.exitCode, 0) << before.out;
    ASSERT_EQ(after.exitCode, 0) << after.out;
    const auto vertexLines = [](const std::string& text) {
        std::istringstream in(text);
        std::string line, kept;
        while (std::getline(in, line))
            if (line.size() > 2 && std::isdigit(static_cast<unsigned char>(line[0])) && line.find('.') < 4)
                kept += line + '\n';
        return kept;
    };
    EXPECT_FALSE(vertexLines(before.out).empty()) << before.out;
    EXPECT_EQ(vertexLines(before.out), vertexLines(after.out));
}

TEST_F(FdptoolConvert, GzipWritesACompressedFileThatReadsBack)
{
    const ToolRun r = run("convert '" + kData + "textured.gltf' -o '" + path("head.wrl.gz") + "' --gzip");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    std::ifstream in(path("head.wrl.gz"), std::ios::binary);
    EXPECT_EQ(in.get(), 0x1f);
    const ToolRun info = run("info '" + path("head.wrl.gz") + "'");
    EXPECT_EQ(info.exitCode, 0) << info.out;
    EXPECT_NE(info.out.find("surfaces: 2"), std::string::npos) << info.out;
}

TEST_F(FdptoolConvert, AnUnreadableModelIsAClearErrorAndWritesNothing)
{
    const ToolRun r = run("convert '" + kData + "broken.fbx' -o '" + path("out.wrl") + "'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("broken.fbx: error: cannot read the model"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("nothing written"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("out.wrl")));

    const ToolRun missing = run("convert '" + kData + "missing.obj' -o '" + path("out.wrl") + "'");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.out.find("missing.obj: error: cannot open the file"), std::string::npos) << missing.out;
}

TEST_F(FdptoolConvert, AnUnwritableOutputFailsWithExitOne)
{
    const ToolRun r = run("convert '" + kData + "two_facets.stl' -o '" + path("no-folder/out.wrl") + "'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.out.find("cannot write"), std::string::npos) << r.out;
}

TEST_F(FdptoolConvert, WrongArgumentsExitTwo)
{
    EXPECT_EQ(run("convert").exitCode, 2);
    EXPECT_EQ(run("convert '" + kData + "two_facets.stl'").exitCode, 2) << "no -o";
    EXPECT_EQ(run("convert a.obj b.obj -o c.wrl").exitCode, 2);
    const ToolRun unknown = run("convert a.obj -o c.wrl --zip");
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.out.find("unknown option '--zip'"), std::string::npos) << unknown.out;
    EXPECT_EQ(run("convert --help").exitCode, 0);
}

TEST_F(FdptoolConvert, OtherCommandsReadOtherFormats)
{
    const ToolRun info = run("info '" + kData + "two_nodes.dae'");
    ASSERT_EQ(info.exitCode, 0) << info.out;
    EXPECT_NE(info.out.find("left"), std::string::npos) << info.out;
    const ToolRun render = run("render '" + kData + "colored.ply' -o '" + path("ply.png") + "' --size 64x64");
    EXPECT_EQ(render.exitCode, 0) << render.out;
    EXPECT_TRUE(std::filesystem::exists(path("ply.png")));
}

}  // namespace
