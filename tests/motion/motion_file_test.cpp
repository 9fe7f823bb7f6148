#include "motion/motion_file.h"
#include "sys/gzip.h"

#include "../sys/temp_folder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace fdp::motion {
namespace {

MotionSet sample()
{
    MotionSet m;
    m.surfaces = {{"Skin", 100}, {"LowerTeeth", 20}};
    MorphTarget jaw{3, 1024.0f, {}};
    jaw.surfaces.push_back({0, {2, 3, 50, 99}, {{0, -0.01f, 0}, {0, -0.02f, 0.001f}, {1e-7f, -0.5f, 0}, {0, 0, 0}}});
    jaw.surfaces.push_back({1, {0, 19}, {{0, -0.02f, 0}, {0, -0.02f, 0}}});
    MorphTarget smile{59, 300.0f, {}};
    smile.surfaces.push_back({0, {7}, {{0.001f, 0.002f, -0.0005f}}});
    m.targets = {jaw, smile};
    return m;
}

void expectClose(const MotionSet& a, const MotionSet& b)
{
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
    for (std::size_t s = 0; s < a.surfaces.size(); ++s) {
        EXPECT_EQ(a.surfaces[s].name, b.surfaces[s].name);
        EXPECT_EQ(a.surfaces[s].vertexCount, b.surfaces[s].vertexCount);
    }
    ASSERT_EQ(a.targets.size(), b.targets.size());
    for (std::size_t t = 0; t < a.targets.size(); ++t) {
        EXPECT_EQ(a.targets[t].fap, b.targets[t].fap);
        EXPECT_EQ(a.targets[t].value, b.targets[t].value);
        ASSERT_EQ(a.targets[t].surfaces.size(), b.targets[t].surfaces.size());
        for (std::size_t s = 0; s < a.targets[t].surfaces.size(); ++s) {
            const auto& da = a.targets[t].surfaces[s];
            const auto& db = b.targets[t].surfaces[s];
            EXPECT_EQ(da.surface, db.surface);
            EXPECT_EQ(da.vertices, db.vertices);
            ASSERT_EQ(da.offsets.size(), db.offsets.size());
            for (std::size_t i = 0; i < da.offsets.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(da.offsets[i][k], db.offsets[i][k], 1e-6 * 0.5 + 1e-12);
        }
    }
}

TEST(MotionFile, RoundTripsToSixDigitsOfEachTargetsLargestOffset)
{
    const MotionSet m = sample();
    const MotionReadResult r = readMotion(writeMotion(m), "m.morphs.json");
    ASSERT_TRUE(r.ok) << r.error;
    expectClose(m, r.motion);
}

TEST(MotionFile, WritesGzipWhenTheNameSaysSoAndFindsTheFileBesideTheModel)
{
    testing_support::TempFolder folder;
    const std::string model = (folder.path() / "face.wrl.gz").string();
    EXPECT_EQ(motionFileBeside(model), "");
    const std::string path = (folder.path() / "face.morphs.json.gz").string();
    std::string error;
    ASSERT_TRUE(writeMotionFile(sample(), path, &error)) << error;
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GE(bytes.size(), 2u);
    EXPECT_EQ(static_cast<unsigned char>(bytes[0]), 0x1f);
    EXPECT_EQ(static_cast<unsigned char>(bytes[1]), 0x8b);
    EXPECT_EQ(motionFileBeside(model), path);
    const MotionReadResult r = readMotionFile(path);
    ASSERT_TRUE(r.ok) << r.error;
    expectClose(sample(), r.motion);
}

TEST(MotionFile, BadJsonNamesTheLineAndColumn)
{
    const MotionReadResult r = readMotion("{\"format\": \"fdpedit-morph-targets\",\n \"version\": 1,,\n}", "x.json");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.rfind("x.json:2:15: error: not JSON", 0), 0u) << r.error;
}

TEST(MotionFile, WrongContentSaysWhereAndWhatWasExpected)
{
    std::string text = writeMotion(sample());
    const auto at = text.find("\"fap\":59");
    ASSERT_NE(at, std::string::npos);
    std::string wrongFap = text;
    wrongFap.replace(at, 8, "\"fap\":70");
    MotionReadResult r = readMotion(wrongFap, "m.json");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("targets[1].fap: expected a whole number from 3 to 68"), std::string::npos) << r.error;

    std::string wrongVertex = text;
    wrongVertex.replace(wrongVertex.find("\"vertexCount\":20"), 16, "\"vertexCount\":19");
    r = readMotion(wrongVertex, "m.json");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("targets[0].surfaces[1].vertexSteps[1]: expected a vertex below the surface's 19"),
              std::string::npos)
        << r.error;

    r = readMotion("{\"format\":\"something\"}", "m.json");
    EXPECT_NE(r.error.find("format: expected \"fdpedit-morph-targets\""), std::string::npos) << r.error;
}

TEST(MotionFile, DamagedGzipIsAnErrorNotACrash)
{
    testing_support::TempFolder folder;
    const std::string path = (folder.path() / "x.morphs.json.gz").string();
    std::string gz;
    ASSERT_TRUE(sys::gzipText(writeMotion(sample()), gz));
    gz.resize(gz.size() / 2);
    std::ofstream(path, std::ios::binary) << gz;
    const MotionReadResult r = readMotionFile(path);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("damaged or truncated gzip"), std::string::npos) << r.error;
}

TEST(MotionSetPose, AddsEachTargetScaledByItsValue)
{
    const MotionSet m = sample();
    std::vector<glm::vec3> skin(100, glm::vec3(1.0f)), teeth(20, glm::vec3(0.0f));
    std::vector<std::span<const glm::vec3>> neutral{skin, teeth};
    Pose pose;
    pose[3] = 512.0f;    // half open
    pose[59] = -300.0f;  // the other way, fully
    std::vector<std::vector<glm::vec3>> posed;
    applyPose(m, pose, neutral, posed);
    EXPECT_FLOAT_EQ(posed[0][3].y, 1.0f - 0.01f);
    EXPECT_FLOAT_EQ(posed[0][7].x, 1.0f - 0.001f);
    EXPECT_FLOAT_EQ(posed[1][19].y, -0.01f);
    EXPECT_EQ(posed[0][0], glm::vec3(1.0f));
    EXPECT_FALSE(pose.neutral());
    EXPECT_TRUE(Pose{}.neutral());
}

}  // namespace
}  // namespace fdp::motion
