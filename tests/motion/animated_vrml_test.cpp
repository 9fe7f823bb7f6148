// motion/animated_vrml.h: the animated VRML97 export reads back as the same surfaces, carries one
// CoordinateInterpolator per FAP and moving surface, and the test sequence wired to the moving Coordinates.
#include "export_fixture.h"
#include "motion/animated_vrml.h"
#include "motion/export_plan.h"
#include "../sys/temp_folder.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace fdp::motion {
namespace {

using test::exportKeyframes;
using test::exportMotion;
using test::exportScene;

std::size_t count(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// The text of the node DEF'd `name`, up to the next top-level node.
std::string nodeText(const std::string& text, const std::string& name)
{
    const std::size_t at = text.find("DEF " + name + " ");
    if (at == std::string::npos)
        return {};
    return text.substr(at, text.find("\n}\n", at) - at);
}

// The number of points in a keyValue list: "x y z," per line.
std::size_t keyValuePoints(const std::string& node)
{
    const std::size_t at = node.find("keyValue [");
    return at == std::string::npos ? 0 : count(node.substr(at), ",\n");
}

TEST(AnimatedVrml, ReadsBackAsTheSameNeutralSurfaces)
{
    const vrml::Scene scene = exportScene();
    const std::vector<Keyframe> keys = exportKeyframes();
    AnimatedVrmlOptions options;
    options.sequence = {keys, 2.0f};
    const std::string text = animatedVrml(scene, exportMotion(), options, "/x/face.wrl");
    const vrml::LoadResult back = vrml::loadText(text, "face.wrl");
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    ASSERT_EQ(back.scene->surfaces.size(), 3u);
    for (std::size_t s = 0; s < 3; ++s) {
        EXPECT_EQ(back.scene->surfaces[s].name, scene.surfaces[s].name);
        EXPECT_EQ(back.scene->surfaces[s].positions, scene.surfaces[s].positions) << s;
    }
}

TEST(AnimatedVrml, WritesOneInterpolatorPerFapAndMovingSurfaceNeutralThenFull)
{
    const vrml::Scene scene = exportScene();
    ExportResult result;
    const std::string text = animatedVrml(scene, exportMotion(), {}, "/x/face.wrl", &result);
    EXPECT_EQ(result.morphTargets, 2u);
    EXPECT_EQ(result.movingSurfaces, 2u);
    EXPECT_EQ(result.keyframes, 0u);
    EXPECT_EQ(count(text, "CoordinateInterpolator {"), 2u) << text;
    const std::string jaw = nodeText(text, "FAP3_open_jaw_Skin");
    ASSERT_FALSE(jaw.empty()) << text;
    EXPECT_EQ(keyValuePoints(jaw), 8u) << jaw;
    // The target is stored at 512 and written at the full value 1024: twice its offsets.
    EXPECT_NE(jaw.find("\n    1 -0.5 0,\n"), std::string::npos) << jaw;
    EXPECT_FALSE(nodeText(text, "FAP19_close_t_l_eyelid_LeftLid").empty()) << text;
    // Nothing moves the hair, not even the zero offset FAP 3 names on it.
    EXPECT_EQ(text.find("Hair_Coord"), std::string::npos);
    EXPECT_EQ(text.find("FAP3_open_jaw_Hair"), std::string::npos);
    EXPECT_EQ(text.find("TimeSensor {"), std::string::npos);
    // Moving surfaces lose their normals, the still one keeps them.
    EXPECT_EQ(count(text, "normal Normal"), 1u);
    EXPECT_EQ(count(text, "creaseAngle"), 2u);
}

TEST(AnimatedVrml, WiresTheSequenceThroughATimeSensorAndRoutes)
{
    const vrml::Scene scene = exportScene();
    const std::vector<Keyframe> keys = exportKeyframes();
    AnimatedVrmlOptions options;
    options.sequence = {keys, 4.0f};
    options.morphTargets = false;
    ExportResult result;
    const std::string text = animatedVrml(scene, exportMotion(), options, "/x/face.wrl", &result);
    EXPECT_EQ(result.keyframes, 3u);
    const std::string clock = nodeText(text, "PlayClock");
    EXPECT_NE(clock.find("loop TRUE"), std::string::npos) << clock;
    EXPECT_NE(clock.find("cycleInterval 4"), std::string::npos) << clock;
    const std::string play = nodeText(text, "Play_Skin");
    EXPECT_EQ(keyValuePoints(play), 12u) << play;
    EXPECT_NE(play.find("0 0.25 0.5"), std::string::npos) << play;  // keys: time / duration
    EXPECT_EQ(keyValuePoints(nodeText(text, "Play_LeftLid")), 9u);
    EXPECT_NE(text.find("DEF Skin_Coord Coordinate"), std::string::npos);
    EXPECT_NE(text.find("ROUTE PlayClock.fraction_changed TO Play_Skin.set_fraction"), std::string::npos);
    EXPECT_NE(text.find("ROUTE Play_Skin.value_changed TO Skin_Coord.set_point"), std::string::npos);
    EXPECT_NE(text.find("ROUTE Play_LeftLid.value_changed TO LeftLid_Coord.set_point"), std::string::npos);
    EXPECT_EQ(count(text, "ROUTE "), 4u);
    EXPECT_EQ(text.find("FAP3_"), std::string::npos);
}

TEST(AnimatedVrml, FapsLimitTheTargetsAndTheSequence)
{
    const vrml::Scene scene = exportScene();
    const std::vector<Keyframe> keys = exportKeyframes();
    AnimatedVrmlOptions options;
    options.sequence = {keys, 2.0f};
    options.faps = {19, 30};
    ExportResult result;
    const std::string text = animatedVrml(scene, exportMotion(), options, "/x/face.wrl", &result);
    EXPECT_EQ(result.morphTargets, 1u);
    EXPECT_EQ(text.find("FAP3_"), std::string::npos);
    EXPECT_EQ(text.find("Play_Skin"), std::string::npos);  // only the jaw moves the skin in the sequence
    EXPECT_FALSE(nodeText(text, "Play_LeftLid").empty());
    ASSERT_FALSE(result.warnings.empty());
    EXPECT_NE(result.warnings.front().find("FAP 30"), std::string::npos) << result.warnings.front();
}

TEST(AnimatedVrml, SurfaceIdentifiersAreUniqueAndValid)
{
    vrml::Scene scene = exportScene();
    scene.surfaces[1].name = "Skin";
    scene.surfaces[2].name = "Skin_Coord";
    const std::vector<std::string> ids = surfaceIdentifiers(scene);
    ASSERT_EQ(ids.size(), 3u);
    EXPECT_NE(ids[0], ids[1]);
    EXPECT_NE(ids[0] + "_Coord", "Skin_Coord");  // would collide with surface 2's Shape
    const std::vector<Keyframe> keys = exportKeyframes();
    AnimatedVrmlOptions options;
    options.sequence = {keys, 2.0f};
    const std::string text = animatedVrml(scene, exportMotion(), options, "/x/face.wrl");
    EXPECT_TRUE(vrml::loadText(text, "face.wrl").ok());
}

TEST(AnimatedVrml, PosedStillHasThePosedPointsAndNoAnimation)
{
    const vrml::Scene scene = exportScene();
    Pose pose;
    pose[3] = 1024.0f;
    pose[19] = 512.0f;
    pose[50] = 100.0f;  // no target
    ExportResult result;
    const std::string text = posedVrml(scene, exportMotion(), pose, "/x/face.wrl", &result);
    EXPECT_EQ(text.find("Interpolator"), std::string::npos);
    EXPECT_EQ(text.find("ROUTE"), std::string::npos);
    EXPECT_EQ(result.movingSurfaces, 2u);
    ASSERT_EQ(result.warnings.size(), 1u);
    EXPECT_NE(result.warnings[0].find("FAP 50"), std::string::npos);
    const vrml::LoadResult back = vrml::loadText(text, "face.wrl");
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    EXPECT_EQ(back.scene->surfaces[0].positions[1], glm::vec3(1, -0.5f, 0));
    EXPECT_EQ(back.scene->surfaces[0].positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(back.scene->surfaces[1].positions[2], glm::vec3(2.5f, 0.75f, 0));
    EXPECT_EQ(back.scene->surfaces[2].positions, scene.surfaces[2].positions);
}

TEST(AnimatedVrml, WritesAtomicallyAndGzipsByName)
{
    testing_support::TempFolder folder;
    const vrml::Scene scene = exportScene();
    const std::vector<Keyframe> keys = exportKeyframes();
    AnimatedVrmlOptions options;
    options.sequence = {keys, 2.0f};
    const std::string gz = (folder.path() / "face.wrl.gz").string();
    const ExportResult written = writeAnimatedVrml(scene, exportMotion(), gz, options);
    ASSERT_TRUE(written.ok) << written.error;
    std::ifstream in(gz, std::ios::binary);
    EXPECT_EQ(in.get(), 0x1f);
    EXPECT_EQ(in.get(), 0x8b);
    const vrml::LoadResult back = vrml::loadFile(gz);
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    EXPECT_EQ(back.scene->surfaces.size(), 3u);

    const std::string plain = (folder.path() / "face.wrl").string();
    ASSERT_TRUE(writePosedVrml(scene, exportMotion(), {}, plain).ok);
    std::ifstream text(plain);
    EXPECT_EQ(text.get(), '#');
    const ExportResult failed =
        writeAnimatedVrml(scene, exportMotion(), (folder.path() / "no" / "face.wrl").string(), options);
    EXPECT_FALSE(failed.ok);
    EXPECT_NE(failed.error.find("cannot write"), std::string::npos) << failed.error;
    EXPECT_EQ(folder.names().size(), 2u);
}

}  // namespace
}  // namespace fdp::motion
