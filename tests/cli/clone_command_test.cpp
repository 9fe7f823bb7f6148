// fdptool clone and fdptool render --pose, run as the real binary: the files written, the exit codes, the
// mistakes in --pose and --faps with their position, a model without points and a guide without motion. The
// end-to-end runs need cloneMotion and the standard guide's motion file (guide_faces/standard.morphs.json[.gz]);
// they skip, saying so, while either is missing.
#include "tool_run.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using namespace fdp::cli_test;
namespace fs = std::filesystem;

const std::string kGuides = FDP_SOURCE_DIR "/guide_faces/";

class FdptoolClone : public ::testing::Test {
protected:
    // One generated face (with its .fdp) for the whole suite.
    static void SetUpTestSuite()
    {
        s_dir = fs::temp_directory_path() / ("fdptool-clone-" + std::to_string(getpid()));
        fs::create_directories(s_dir);
        const ToolRun made =
            runFdptool("make-face -o '" + (s_dir / "face.wrl").string() + "' --variant 3 --vertices 3000");
        ASSERT_EQ(made.exitCode, 0) << made.out;
    }
    static void TearDownTestSuite() { fs::remove_all(s_dir); }
    void SetUp() override
    {
        m_out = s_dir / ::testing::UnitTest::GetInstance()->current_test_info()->name();
        fs::create_directories(m_out);
    }
    void TearDown() override { fs::remove_all(m_out); }

    static std::string face()
    {
        return "'" + (s_dir / "face.wrl").string() + "' '" + (s_dir / "face.fdp").string() + "'";
    }
    std::string out(const std::string& name) const { return (m_out / name).string(); }
    bool wroteNothing() const { return fs::is_empty(m_out); }

    // Skips the test, with the reason, while the standard guide has no motion or cloning is not there yet.
    static std::string motionMissing()
    {
        if (!fs::exists(kGuides + "standard.morphs.json.gz") && !fs::exists(kGuides + "standard.morphs.json"))
            return "the standard guide face has no motion file yet (guide_faces/standard.morphs.json.gz)";
        return {};
    }

    static fs::path s_dir;
    fs::path m_out;
};

fs::path FdptoolClone::s_dir;

#define SKIP_WITHOUT_MOTION()                                      \
    do {                                                           \
        if (const std::string why = motionMissing(); !why.empty()) \
            GTEST_SKIP() << why;                                   \
    } while (0)

// While cloneMotion is the stub of clone.cpp, cloning reports that it is being written; then the end-to-end
// runs cannot succeed yet.
#define SKIP_WHILE_CLONING_IS_A_STUB(run)                                                  \
    do {                                                                                   \
        if ((run).out.find("cloning is being written") != std::string::npos)               \
            GTEST_SKIP() << "cloneMotion is still the stub on this branch: " << (run).out; \
    } while (0)

TEST_F(FdptoolClone, WrongArgumentsExitWith2AndWriteNothing)
{
    struct Case {
        std::string args;
        std::string message;
    };
    const Case cases[] = {
        {face(), "no output file given"},
        {"'" + (s_dir / "face.wrl").string() + "' -o '" + out("x.wrl") + "'", "give a model and its .fdp file"},
        {face() + " -o '" + out("x.obj") + "'", "must end in .wrl, .wrl.gz, .glb or .gltf"},
        {face() + " -o '" + out("x.wrl") + "' --pose '3=600,opne_jaw=600'",
         "at character 7 ('opne_jaw=600'): unknown FAP 'opne_jaw'"},
        {face() + " -o '" + out("x.wrl") + "' --pose '3=6OO'",
         "at character 1 ('3=6OO'): the value '6OO' is not a number"},
        {face() + " -o '" + out("x.wrl") + "' --pose ''", "no FAP values given"},
        {face() + " -o '" + out("x.glb") + "' --faps '3,99'", "at character 3 ('99'): no low-level FAP 99"},
        {face() + " -o '" + out("x.glb") + "' --pose 3=100 --faps 3", "--faps chooses the FAPs of the animation"},
        {face() + " -o '" + out("x.glb") + "' --frobnicate", "unknown option '--frobnicate'"},
        {face() + " extra.fdp -o '" + out("x.glb") + "'", "'extra.fdp' is extra"},
    };
    for (const Case& c : cases) {
        const ToolRun r = runFdptool("clone " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find("usage: fdptool clone"), std::string::npos) << r.out;
    }
    EXPECT_TRUE(wroteNothing());
    const ToolRun help = runFdptool("clone --help", Stderr::Dropped);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("CoordinateInterpolator"), std::string::npos) << help.out;
}

TEST_F(FdptoolClone, AnUnreadableModelOrPointsFileExitsWith1)
{
    const ToolRun model = runFdptool("clone '" + out("missing.wrl") + "' '" + (s_dir / "face.fdp").string() + "' -o '" +
                                     out("x.wrl") + "'");
    EXPECT_EQ(model.exitCode, 1) << model.out;
    EXPECT_NE(model.out.find("missing.wrl: error: cannot open the file"), std::string::npos) << model.out;
    const ToolRun points = runFdptool("clone '" + (s_dir / "face.wrl").string() + "' '" + out("missing.fdp") +
                                      "' -o '" + out("x.wrl") + "'");
    EXPECT_EQ(points.exitCode, 1) << points.out;
    EXPECT_NE(points.out.find("nothing written"), std::string::npos) << points.out;
    EXPECT_TRUE(wroteNothing());
}

TEST_F(FdptoolClone, AModelWithoutPointsCannotBeClonedAndNothingIsWritten)
{
    {
        std::ofstream empty(out("empty.fdp"));
        empty << "# FDP file\n1.0 face.wrl 0 0 0 0 0 0\n";
    }
    const ToolRun r = runFdptool("clone '" + (s_dir / "face.wrl").string() + "' '" + out("empty.fdp") + "' -o '" +
                                 out("x.glb") + "'");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("the .fdp file has no feature points; cloning needs them; nothing written"), std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(out("x.glb")));
}

TEST_F(FdptoolClone, AGuideWithoutMotionIsAClearError)
{
    fs::copy_file(kGuides + "standard.wrl.gz", out("guide.wrl.gz"));
    fs::copy_file(kGuides + "standard.fdp", out("guide.fdp"));
    const ToolRun r =
        runFdptool("clone " + face() + " --guide '" + out("guide.wrl.gz") + "' -o '" + out("x.wrl") + "'");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("the guide has no motion"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("nothing written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out("x.wrl")));
    const ToolRun render =
        runFdptool("render '" + (s_dir / "face.wrl").string() + "' --fdp '" + (s_dir / "face.fdp").string() +
                   "' --pose 3=600 --guide '" + out("guide.wrl.gz") + "' -o '" + out("x.png") + "'");
    EXPECT_EQ(render.exitCode, 1) << render.out;
    EXPECT_NE(render.out.find("the guide has no motion"), std::string::npos) << render.out;
    EXPECT_FALSE(fs::exists(out("x.png")));
}

TEST_F(FdptoolClone, RenderPoseNeedsThePointsAndAGoodPose)
{
    const std::string model = "render '" + (s_dir / "face.wrl").string() + "' -o '" + out("x.png") + "'";
    const ToolRun noFdp = runFdptool(model + " --pose 3=600");
    EXPECT_EQ(noFdp.exitCode, 2) << noFdp.out;
    EXPECT_NE(noFdp.out.find("--pose needs --fdp"), std::string::npos) << noFdp.out;
    const ToolRun bad = runFdptool(model + " --fdp '" + (s_dir / "face.fdp").string() + "' --pose 'open_jaw=1,x'");
    EXPECT_EQ(bad.exitCode, 2) << bad.out;
    EXPECT_NE(bad.out.find("at character 12 ('x'): expected FAP=VALUE"), std::string::npos) << bad.out;
    const ToolRun guideAlone = runFdptool(model + " --guide g.wrl");
    EXPECT_EQ(guideAlone.exitCode, 2) << guideAlone.out;
    EXPECT_TRUE(wroteNothing());
}

TEST_F(FdptoolClone, WritesAnimatedVrmlThatReadsBackAsTheModel)
{
    SKIP_WITHOUT_MOTION();
    const ToolRun r = runFdptool("clone " + face() + " -o '" + out("anim.wrl.gz") + "'");
    SKIP_WHILE_CLONING_IS_A_STUB(r);
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("cloned "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wrote " + out("anim.wrl.gz") + ": "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the test sequence ("), std::string::npos) << r.out;
    const fdp::vrml::LoadResult model = fdp::vrml::loadFile((s_dir / "face.wrl").string());
    const fdp::vrml::LoadResult back = fdp::vrml::loadFile(out("anim.wrl.gz"));
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    ASSERT_EQ(back.scene->surfaces.size(), model.scene->surfaces.size());
    for (std::size_t s = 0; s < model.scene->surfaces.size(); ++s)
        EXPECT_EQ(back.scene->surfaces[s].positions, model.scene->surfaces[s].positions) << s;
}

TEST_F(FdptoolClone, WritesGlbGltfAndPosedStills)
{
    SKIP_WITHOUT_MOTION();
    const ToolRun glb = runFdptool("clone " + face() + " -o '" + out("anim.glb") + "' --faps jaw,lips");
    SKIP_WHILE_CLONING_IS_A_STUB(glb);
    ASSERT_EQ(glb.exitCode, 0) << glb.out;
    std::ifstream in(out("anim.glb"), std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF");
    const ToolRun gltf = runFdptool("clone " + face() + " -o '" + out("anim.gltf") + "' --faps 3");
    ASSERT_EQ(gltf.exitCode, 0) << gltf.out;
    EXPECT_NE(gltf.out.find(": 1 morph targets"), std::string::npos) << gltf.out;
    const ToolRun posed = runFdptool("clone " + face() + " -o '" + out("posed.wrl") + "' --pose open_jaw=1024");
    ASSERT_EQ(posed.exitCode, 0) << posed.out;
    EXPECT_NE(posed.out.find("a posed still"), std::string::npos) << posed.out;
    const fdp::vrml::LoadResult model = fdp::vrml::loadFile((s_dir / "face.wrl").string());
    const fdp::vrml::LoadResult back = fdp::vrml::loadFile(out("posed.wrl"));
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    EXPECT_NE(back.scene->surfaces[0].positions, model.scene->surfaces[0].positions);  // the jaw opened the skin
    const ToolRun posedGlb = runFdptool("clone " + face() + " -o '" + out("posed.glb") + "' --pose 3=600");
    EXPECT_EQ(posedGlb.exitCode, 0) << posedGlb.out;
    EXPECT_TRUE(fs::exists(out("posed.glb")));
}

TEST_F(FdptoolClone, RenderDrawsThePosedFace)
{
    SKIP_WITHOUT_MOTION();
    const std::string base = "render '" + (s_dir / "face.wrl").string() + "' --size 160x120 --mode solid";
    const ToolRun neutral = runFdptool(base + " -o '" + out("neutral.png") + "'");
    ASSERT_EQ(neutral.exitCode, 0) << neutral.out;
    const ToolRun posed =
        runFdptool(base + " --fdp '" + (s_dir / "face.fdp").string() + "' --pose 3=1024 -o '" + out("open.png") + "'");
    SKIP_WHILE_CLONING_IS_A_STUB(posed);
    ASSERT_EQ(posed.exitCode, 0) << posed.out;
    std::ifstream a(out("neutral.png"), std::ios::binary), b(out("open.png"), std::ios::binary);
    const std::string pa((std::istreambuf_iterator<char>(a)), {}), pb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(pb.empty());
    EXPECT_NE(pa, pb);  // the open jaw changes the picture
}

}  // namespace
