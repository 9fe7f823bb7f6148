// motion/animated_vrml.h's output read by Coin3D, an independent VRML97 implementation: the morph-target and
// sequence CoordinateInterpolators with the right key and keyValue counts, the TimeSensor, and the ROUTEs from the
// TimeSensor to each sequence interpolator and from it to its surface's Coordinate; the face sets as fdpedit
// reads them. Hand-made motion, so the test needs neither cloning nor the guide's motion file.
#include "../motion/export_fixture.h"
#include "coin_reader.h"
#include "motion/animated_vrml.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

using namespace fdp;

class AnimatedVrmlCoin : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() / ("fdp-coin-anim-" + std::to_string(getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::string path(const char* name) const { return (m_dir / name).string(); }

    std::filesystem::path m_dir;
};

std::map<std::string, coin::CoinInterpolator> byName(const coin::CoinAnimation& a)
{
    std::map<std::string, coin::CoinInterpolator> out;
    for (const coin::CoinInterpolator& i : a.interpolators)
        out[i.name] = i;
    return out;
}

TEST_F(AnimatedVrmlCoin, CoinSeesTheInterpolatorsTheTimeSensorAndTheRoutes)
{
    const vrml::Scene scene = motion::test::exportScene();
    const std::vector<motion::Keyframe> keys = motion::test::exportKeyframes();
    motion::AnimatedVrmlOptions options;
    options.sequence = {keys, 3.0f};
    const std::string file = path("face.wrl");
    ASSERT_TRUE(motion::writeAnimatedVrml(scene, motion::test::exportMotion(), file, options).ok);

    const coin::CoinAnimation a = coin::readAnimationWithCoin(file);
    ASSERT_TRUE(a.ok) << a.messages;
    EXPECT_EQ(a.faceSets, 3u);
    ASSERT_EQ(a.timeSensors.size(), 1u);
    EXPECT_EQ(a.timeSensors[0].name, "PlayClock");
    EXPECT_TRUE(a.timeSensors[0].loop);
    EXPECT_DOUBLE_EQ(a.timeSensors[0].cycleInterval, 3.0);
    const auto interpolators = byName(a);
    ASSERT_EQ(interpolators.size(), 4u) << a.messages;
    const coin::CoinInterpolator& jaw = interpolators.at("FAP3_open_jaw_Skin");
    EXPECT_EQ(jaw.keys, 2u);
    EXPECT_EQ(jaw.keyValues, 2u * 4u);  // neutral and posed, 4 points each
    EXPECT_EQ(jaw.fractionFrom, "");    // morph targets are not routed
    EXPECT_EQ(jaw.valueTo, "");
    const coin::CoinInterpolator& lid = interpolators.at("FAP19_close_t_l_eyelid_LeftLid");
    EXPECT_EQ(lid.keyValues, 2u * 3u);
    const coin::CoinInterpolator& playSkin = interpolators.at("Play_Skin");
    EXPECT_EQ(playSkin.keys, 3u);
    EXPECT_EQ(playSkin.keyValues, 3u * 4u);
    EXPECT_EQ(playSkin.fractionFrom, "PlayClock");
    EXPECT_EQ(playSkin.valueTo, "Skin_Coord");
    const coin::CoinInterpolator& playLid = interpolators.at("Play_LeftLid");
    EXPECT_EQ(playLid.keyValues, 3u * 3u);
    EXPECT_EQ(playLid.fractionFrom, "PlayClock");
    EXPECT_EQ(playLid.valueTo, "LeftLid_Coord");

    // The neutral face as Coin draws it is the scene's.
    const coin::CoinScene faces = coin::readWithCoin(file);
    ASSERT_EQ(faces.faceSets.size(), 3u);
    for (std::size_t s = 0; s < 3; ++s) {
        ASSERT_EQ(faces.faceSets[s].pointCount, scene.surfaces[s].positions.size());
        for (std::size_t v = 0; v < scene.surfaces[s].positions.size(); ++v)
            EXPECT_EQ(glm::vec3(faces.faceSets[s].points[v]), scene.surfaces[s].positions[v]) << s << "." << v;
    }
}

// The standard guide face with a jaw target on every skin and lower-teeth vertex: Coin reads the big file with
// one keyValue per vertex and key.
TEST_F(AnimatedVrmlCoin, TheGuideFaceWithAJawTargetReadsInCoin)
{
    const vrml::LoadResult guide = vrml::loadFile(FDP_TEST_DATA_DIR "/../../guide_faces/standard.wrl.gz");
    ASSERT_TRUE(guide.ok()) << guide.errorMessage();
    const vrml::Scene& scene = *guide.scene;
    motion::MotionSet motion;
    motion::MorphTarget jaw;
    jaw.fap = 3;
    jaw.value = 1024.0f;
    for (int s : {0, 4}) {
        motion::SurfaceDisplacement d;
        d.surface = s;
        for (std::uint32_t v = 0; v < scene.surfaces[std::size_t(s)].positions.size(); ++v) {
            d.vertices.push_back(v);
            d.offsets.emplace_back(0.0f, -0.001f * float(v % 7 + 1), 0.0f);
        }
        jaw.surfaces.push_back(std::move(d));
    }
    motion.targets = {jaw};
    std::vector<motion::Keyframe> keys(2);
    keys[1].time = 1.0f;
    keys[1].pose[3] = 800.0f;
    motion::AnimatedVrmlOptions options;
    options.sequence = {keys, 1.0f};
    const std::string file = path("guide.wrl");
    ASSERT_TRUE(motion::writeAnimatedVrml(scene, motion, file, options).ok);

    const coin::CoinAnimation a = coin::readAnimationWithCoin(file);
    ASSERT_TRUE(a.ok) << a.messages;
    EXPECT_EQ(a.faceSets, scene.surfaces.size());
    const auto interpolators = byName(a);
    ASSERT_EQ(interpolators.size(), 4u);
    const std::string skin = scene.surfaces[0].name, teeth = scene.surfaces[4].name;
    EXPECT_EQ(interpolators.at("FAP3_open_jaw_" + skin).keyValues, 2 * scene.surfaces[0].positions.size());
    EXPECT_EQ(interpolators.at("Play_" + teeth).keyValues, 2 * scene.surfaces[4].positions.size());
    EXPECT_EQ(interpolators.at("Play_" + teeth).valueTo, teeth + "_Coord");
    EXPECT_EQ(interpolators.at("Play_" + skin).fractionFrom, "PlayClock");
}

}  // namespace
