// The generated face carries all 84 MPEG-4 points on vertices of their own, in anatomical order, at every
// density, variant, pose and scale, and its .fdp holds exactly what a VRML reader gets for those vertices.
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"
#include "fdp/vertex_ref.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>

namespace fdp::facegen {
namespace {

struct Case {
    std::size_t vertices;
    int variant;
    glm::vec3 rotation;
    float scale;
};

// From the minimum density up, with proportions, poses and scales mixed in.
const Case kCases[] = {
    {100, 0, {0, 0, 0}, 1.0f},   {600, 3, {0, 0, 0}, 1.0f},        {1500, 0, {10, -20, 5}, 1.0f},
    {4000, 7, {0, 35, 0}, 2.5f}, {12000, 0, {0, 0, 0}, 1.0f},      {14000, 0, {0, 0, 0}, 1.0f},
    {9000, 7, {0, 12, 0}, 1.0f}, {20000, -5, {-15, 0, 20}, 0.01f}, {3000, 123456, {0, 0, 90}, 40.0f},
};

FaceOptions optionsOf(const Case& c)
{
    FaceOptions o;
    o.targetVertices = c.vertices;
    o.variant = c.variant;
    o.rotationDegrees = c.rotation;
    o.scale = c.scale;
    return o;
}

std::string describe(const Case& c)
{
    char text[160];
    std::snprintf(text, sizeof text, "%zu vertices, variant %d, rotation %g,%g,%g, scale %g", c.vertices, c.variant,
                  c.rotation.x, c.rotation.y, c.rotation.z, c.scale);
    return text;
}

// The head's own axes after the pose (the same rotation as generateFace's: x, then y, then z, fixed axes).
glm::mat3 poseOf(const glm::vec3& degrees)
{
    const glm::vec3 r = degrees * (std::numbers::pi_v<float> / 180.0f);
    const glm::mat3 rx{{1, 0, 0}, {0, std::cos(r.x), std::sin(r.x)}, {0, -std::sin(r.x), std::cos(r.x)}};
    const glm::mat3 ry{{std::cos(r.y), 0, -std::sin(r.y)}, {0, 1, 0}, {std::sin(r.y), 0, std::cos(r.y)}};
    const glm::mat3 rz{{std::cos(r.z), std::sin(r.z), 0}, {-std::sin(r.z), std::cos(r.z), 0}, {0, 0, 1}};
    return rz * ry * rx;
}

glm::vec3 vertexOf(const FaceModel& m, const std::string& id)
{
    const Landmark* l = m.landmark(id);
    EXPECT_NE(l, nullptr) << id;
    return l ? m.surfaces[std::size_t(l->surface)].positions[std::size_t(l->vertex)] : glm::vec3(0.0f);
}

TEST(FacePoints, EveryPointHasItsOwnVertexOnTheRightSideAndInOrder)
{
    for (const Case& c : kCases) {
        SCOPED_TRACE(describe(c));
        const FaceModel m = generateFace(optionsOf(c));
        ASSERT_EQ(m.landmarks.size(), 84u);
        std::set<VertexRef> taken;
        for (const Landmark& l : m.landmarks)
            EXPECT_TRUE(taken.insert({l.surface, l.vertex}).second) << l.id << " shares its vertex";

        // Judge sides and heights in the head's own frame, whatever the pose.
        const glm::mat3 pose = poseOf(c.rotation);
        const glm::vec3 left = pose[0], up = pose[1];
        const glm::vec3 mid = vertexOf(m, "9.3");
        const float head = 0.25f * c.scale;
        const auto side = [&](const std::string& id) { return glm::dot(vertexOf(m, id) - mid, left) / head; };
        const auto height = [&](const std::string& id) { return glm::dot(vertexOf(m, id), up); };
        for (const char* id : {"2.4",  "2.6", "2.8", "2.11", "2.13", "3.1",  "3.3",  "3.5",  "3.7",  "3.9", "3.11",
                               "3.13", "4.1", "4.3", "4.5",  "5.1",  "5.3",  "6.3",  "8.3",  "8.5",  "8.7", "8.10",
                               "9.1",  "9.5", "9.7", "9.13", "10.1", "10.3", "10.5", "10.7", "10.9", "11.3"})
            EXPECT_GT(side(id), 0.001f) << id << " is not on the face's left (+x)";
        for (const char* id : {"2.5",  "2.7", "2.9", "2.12", "2.14", "3.2",  "3.4",  "3.6",  "3.8",   "3.10", "3.12",
                               "3.14", "4.2", "4.4", "4.6",  "5.2",  "5.4",  "6.4",  "8.4",  "8.6",   "8.8",  "8.9",
                               "9.2",  "9.4", "9.6", "9.14", "10.2", "10.4", "10.6", "10.8", "10.10", "11.2"})
            EXPECT_LT(side(id), -0.001f) << id << " is not on the face's right (-x)";
        const std::pair<const char*, const char*> above[] = {
            {"8.1", "8.2"},   {"8.5", "8.7"},   {"8.6", "8.8"},   {"2.2", "2.3"},  {"2.6", "2.8"},   {"2.7", "2.9"},
            {"8.1", "2.2"},   {"2.3", "8.2"},   {"3.1", "3.3"},   {"3.2", "3.4"},  {"3.13", "3.9"},  {"3.14", "3.10"},
            {"3.13", "3.1"},  {"3.3", "3.9"},   {"9.8", "9.10"},  {"9.11", "9.9"}, {"10.1", "10.3"}, {"10.3", "10.5"},
            {"10.9", "10.7"}, {"11.5", "11.4"}, {"11.4", "11.1"}, {"2.10", "2.1"}};
        for (const auto& [hi, lo] : above)
            EXPECT_GT(height(hi), height(lo)) << hi << " should be above " << lo;
    }
}

TEST(FacePoints, EarsAreWhereEarsBelong)
{
    const FaceModel m = generateFace(FaceOptions{});
    const float cm = 0.25f / 23.3f;
    const auto p = [&](const char* id) { return vertexOf(m, id); };
    // Top of the ear about at brow height, the lobe about at the nose's base, behind the jaw's corner.
    EXPECT_NEAR(p("10.1").y, p("4.3").y, 2.0f * cm);
    EXPECT_NEAR(p("10.5").y, p("9.15").y, 1.5f * cm);
    EXPECT_LT(p("10.5").z, p("2.13").z + 1.0f * cm);
    EXPECT_LT(p("10.3").z, p("10.9").z - 1.0f * cm) << "the back of the ear lies behind its front";
    const float earHeight = p("10.1").y - p("10.5").y;
    EXPECT_GT(earHeight, 5.0f * cm);
    EXPECT_LT(earHeight, 7.5f * cm);
    // 10.3 halfway up (the facts file's constraint), and the ear stands out of the side of the head.
    EXPECT_NEAR(p("10.3").y, 0.5f * (p("10.1").y + p("10.5").y), 0.6f * cm);
    EXPECT_GT(p("10.3").x, p("10.7").x + 0.5f * cm);
}

// The chin corners lie on the chin's front, between the chin boss and the bottom of the chin in depth, on every
// variant: narrower chins once had them on the chin's underside, 4 cm back (variants 1, 3, 7, 8).
TEST(FacePoints, ChinCornersAreOnTheChinsFront)
{
    const float cm = 0.25f / 23.3f;
    for (int variant = 0; variant < 12; ++variant) {
        FaceOptions o;
        o.variant = variant;
        o.targetVertices = 3000;
        const FaceModel m = generateFace(o);
        const auto p = [&](const char* id) { return vertexOf(m, id); };
        for (const char* corner : {"2.11", "2.12"}) {
            EXPECT_GT(p(corner).z, p("2.1").z - 0.3f * cm) << "variant " << variant << ", " << corner;
            EXPECT_LT(p(corner).z, p("2.10").z) << "variant " << variant << ", " << corner;
            EXPECT_GT(p(corner).y, p("2.1").y) << "variant " << variant << ", " << corner;
            EXPECT_LT(p(corner).y, p("2.10").y) << "variant " << variant << ", " << corner;
        }
    }
}

TEST(FacePoints, HairCoversTheTopOfTheSkull)
{
    const FaceModel m = generateFace(FaceOptions{});
    const int hair = m.surfaceIndex("Hair");
    ASSERT_EQ(hair, 6);
    EXPECT_LT(m.surfaces[std::size_t(hair)].diffuseColor.x, 0.3f) << "dark hair";
    const float cm = 0.25f / 23.3f;
    const glm::vec3 top = vertexOf(m, "11.4");
    const glm::vec3 over = vertexOf(m, "11.5");
    EXPECT_EQ(m.landmark("11.5")->surface, hair);
    EXPECT_GT(over.y - top.y, 0.2f * cm);
    EXPECT_LT(over.y - top.y, 1.5f * cm);
    EXPECT_NEAR(over.x, top.x, 1e-6f);
    EXPECT_NEAR(over.z, top.z, 1e-6f);
    // The hair line: the cap reaches down to 11.1 at the front, not onto the forehead below it.
    float lowestFront = INFINITY;
    for (const glm::vec3& v : m.surfaces[std::size_t(hair)].positions)
        if (std::abs(v.x) < 1.0f * cm && v.z > 0.0f)
            lowestFront = std::min(lowestFront, v.y);
    EXPECT_NEAR(lowestFront, vertexOf(m, "11.1").y, 0.6f * cm);
}

TEST(FacePoints, SpineTopIsOnTheBackOfTheNeck)
{
    const FaceModel m = generateFace(FaceOptions{});
    const glm::vec3 spine = vertexOf(m, "7.1");
    EXPECT_NEAR(spine.x, 0.0f, 1e-6f) << "on the midline";
    EXPECT_LT(spine.z, vertexOf(m, "10.3").z) << "behind the ears";
    EXPECT_LT(spine.y, vertexOf(m, "10.5").y) << "below the ear lobes";
    EXPECT_GT(spine.y, vertexOf(m, "2.1").y) << "above the chin";
}

// Writes NAME.wrl and NAME.fdp, loads them back with the project's readers and compares bit for bit.
TEST(FacePoints, FdpHoldsExactlyWhatTheVrmlReaderGets)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fdp-facegen-exact";
    std::filesystem::create_directories(dir);
    for (const Case& c : kCases) {
        SCOPED_TRACE(describe(c));
        const FaceModel m = generateFace(optionsOf(c));
        const std::string wrl = (dir / "face.wrl").string();
        const std::string fdpPath = (dir / "face.fdp").string();
        std::string error;
        ASSERT_TRUE(writeFaceFiles(m, wrl, fdpPath, &error)) << error;

        const vrml::LoadResult loaded = vrml::loadFile(wrl);
        ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
        const ReadResult read = readFdpFile(fdpPath);
        ASSERT_TRUE(read.loaded);
        EXPECT_FALSE(read.hasErrors());
        EXPECT_FALSE(read.file.oldFormat);
        ASSERT_EQ(read.file.points.size(), 84u);
        const std::vector<vrml::Surface>& surfaces = loaded.scene->surfaces;
        ASSERT_EQ(surfaces.size(), m.surfaces.size());
        for (const FeaturePoint& p : read.file.points) {
            SCOPED_TRACE(formatFeaturePointId(p.id()));
            ASSERT_GE(p.surface, 0);
            ASSERT_LT(std::size_t(p.surface), surfaces.size());
            ASSERT_GE(p.vertex, 0);
            ASSERT_LT(std::size_t(p.vertex), surfaces[std::size_t(p.surface)].positions.size());
            const glm::vec3 v = surfaces[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
            EXPECT_EQ(std::bit_cast<std::uint32_t>(v.x), std::bit_cast<std::uint32_t>(p.position.x));
            EXPECT_EQ(std::bit_cast<std::uint32_t>(v.y), std::bit_cast<std::uint32_t>(p.position.y));
            EXPECT_EQ(std::bit_cast<std::uint32_t>(v.z), std::bit_cast<std::uint32_t>(p.position.z));
        }
        // And the model in memory is what the reader built, vertex for vertex.
        for (std::size_t s = 0; s < surfaces.size(); ++s)
            EXPECT_EQ(surfaces[s].positions, m.surfaces[s].positions) << m.surfaces[s].name;
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fdp::facegen
