// fdptool make-face, run as the real binary: the model, the .fdp and the motion file beside it, and the options'
// errors.
#include "motion/motion_file.h"
#include "tool_run.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace fdp::cli_test;

ToolRun runTool(const std::string& arguments) { return runFdptool(arguments); }

class FdptoolMakeFace : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fdptool-make-face-" + std::to_string(getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string path(const char* name) const { return (m_dir / name).string(); }

    std::filesystem::path m_dir;
};

// The point lines of a .fdp ("    8.3 x y z s.v"), read just enough for the test.
struct PointLine {
    std::string id;
    float x = 0, y = 0, z = 0;
    int surface = -1, vertex = -1;
};

std::vector<PointLine> pointLines(const std::string& file, std::string* header)
{
    std::ifstream in(file);
    std::vector<PointLine> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        if (line.rfind("    ", 0) != 0) {
            if (header && header->empty())
                *header = line;
            continue;
        }
        std::istringstream fields(line);
        PointLine p;
        std::string xs, ys, zs, sv;
        fields >> p.id >> xs >> ys >> zs >> sv;
        std::from_chars(xs.data(), xs.data() + xs.size(), p.x);
        std::from_chars(ys.data(), ys.data() + ys.size(), p.y);
        std::from_chars(zs.data(), zs.data() + zs.size(), p.z);
        const std::size_t dot = sv.find('.');
        p.surface = std::stoi(sv.substr(0, dot));
        p.vertex = std::stoi(sv.substr(dot + 1));
        out.push_back(p);
    }
    return out;
}

TEST_F(FdptoolMakeFace, WritesTheModelAndItsPointsBesideIt)
{
    const ToolRun r = runTool("make-face -o '" + path("head.wrl") + "' --vertices 3000 --variant 2 --rotate 5,20,-3");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    ASSERT_TRUE(std::filesystem::exists(path("head.fdp")));
    std::string header;
    const std::vector<PointLine> points = pointLines(path("head.fdp"), &header);
    EXPECT_EQ(header, "1.0 head.wrl 0 0 0 0 0 0");
    ASSERT_EQ(points.size(), 84u);

    const fdp::vrml::LoadResult model = fdp::vrml::loadFile(path("head.wrl"));
    ASSERT_TRUE(model.ok()) << model.errorMessage();
    const auto& surfaces = model.scene->surfaces;
    ASSERT_EQ(surfaces.size(), 7u);
    EXPECT_EQ(surfaces[6].name, "Hair");
    for (const PointLine& p : points) {
        SCOPED_TRACE(p.id);
        ASSERT_LT(std::size_t(p.surface), surfaces.size());
        ASSERT_LT(std::size_t(p.vertex), surfaces[std::size_t(p.surface)].positions.size());
        const glm::vec3 v = surfaces[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        EXPECT_EQ(std::bit_cast<std::uint32_t>(v.x), std::bit_cast<std::uint32_t>(p.x));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(v.y), std::bit_cast<std::uint32_t>(p.y));
        EXPECT_EQ(std::bit_cast<std::uint32_t>(v.z), std::bit_cast<std::uint32_t>(p.z));
    }
    EXPECT_EQ(points.front().id, "2.1");
    EXPECT_EQ(points.back().id, "11.6");
}

TEST_F(FdptoolMakeFace, NoFdpWritesTheModelOnly)
{
    const ToolRun r = runTool("make-face -o '" + path("bare.wrl") + "' --vertices 1000 --no-fdp");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(std::filesystem::exists(path("bare.wrl")));
    EXPECT_FALSE(std::filesystem::exists(path("bare.fdp")));
}

TEST_F(FdptoolMakeFace, WritesTheFacesMotionBesideItUnlessToldNot)
{
    const ToolRun r = runTool("make-face -o '" + path("moving.wrl") + "' --vertices 2000 --variant 1");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(fdp::motion::motionFileBeside(path("moving.wrl")), path("moving.morphs.json.gz"));
    const fdp::motion::MotionReadResult read = fdp::motion::readMotionFile(path("moving.morphs.json.gz"));
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.motion.targets.size(), 64u) << "every low-level FAP but the pupils' 29 and 30";
    EXPECT_EQ(read.motion.find(29), nullptr);
    ASSERT_NE(read.motion.find(3), nullptr);
    ASSERT_EQ(read.motion.surfaces.size(), 7u);
    EXPECT_EQ(read.motion.surfaces[0].name, "Skin");

    const ToolRun still = runTool("make-face -o '" + path("still.wrl") + "' --vertices 1000 --no-motion");
    ASSERT_EQ(still.exitCode, 0) << still.out;
    EXPECT_TRUE(std::filesystem::exists(path("still.fdp")));
    EXPECT_FALSE(std::filesystem::exists(path("still.morphs.json.gz")));
}

TEST_F(FdptoolMakeFace, WrongArgumentsExitWithTwo)
{
    for (const char* bad : {"--rotate 1,2", "--rotate a,b,c", "--rotate 1,2,3,4", "--scale 0", "--vertices 5"}) {
        const ToolRun r = runTool("make-face -o '" + path("x.wrl") + "' " + bad);
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.out;
        EXPECT_NE(r.out.find("fdptool make-face:"), std::string::npos) << bad;
    }
    EXPECT_FALSE(std::filesystem::exists(path("x.wrl")));
    const ToolRun help = runTool("make-face --help");
    EXPECT_EQ(help.exitCode, 0);
    for (const char* option : {"--rotate X,Y,Z", "--no-fdp", "--no-motion", "--variant", "--vertices", ".fdp"})
        EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

TEST_F(FdptoolMakeFace, UnwritableFolderExitsWithOne)
{
    const ToolRun r = runTool("make-face -o /nonexistent-dir/face.wrl --vertices 1000");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("cannot write"), std::string::npos) << r.out;
}

}  // namespace

namespace {

TEST_F(FdptoolMakeFace, IrisWritesTheEyesTextureBesideTheModelAndTheEyesUseIt)
{
    const ToolRun r = runTool("make-face --vertices 1500 --iris -o '" + path("head.wrl") + "'");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    ASSERT_TRUE(std::filesystem::exists(path("head-iris.png")));
    const fdp::vrml::LoadResult loaded = fdp::vrml::loadFile(path("head.wrl"));
    ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
    for (const fdp::vrml::Surface& s : loaded.scene->surfaces) {
        const bool eye = s.name == "LeftEye" || s.name == "RightEye";
        EXPECT_EQ(s.hasTexture, eye) << s.name;
        if (eye) {
            EXPECT_EQ(s.texture.path, path("head-iris.png")) << "the url resolves beside the model";
        }
    }
}

TEST_F(FdptoolMakeFace, IrisWithoutTextureCoordinatesIsAnError)
{
    const ToolRun r = runTool("make-face --iris --no-texcoords -o '" + path("flat.wrl") + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.out.find("--iris needs texture coordinates"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(path("flat.wrl")));
}

}  // namespace
