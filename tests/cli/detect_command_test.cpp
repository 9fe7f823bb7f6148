// fdptool detect, run as the real binary: the face found with no clicks in the orientations exports come in, the
// left/right convention on what it found, a written file that validates, and the messages and exit codes when
// there is no face, no model or no predictor. Skips when dlib's predictor (libdlib-data) is not installed.
#include "tool_run.h"
#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fdp {
namespace {

using namespace fdp::cli_test;

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

glm::vec3 at(const FeaturePoint& p) { return {p.position.x, p.position.y, p.position.z}; }

bool predictorInstalled()
{
    const char* env = std::getenv("FDP_DLIB_PREDICTOR");
    return std::filesystem::exists(env && *env ? env : "/usr/share/dlib/shape_predictor_68_face_landmarks.dat");
}

class FdptoolDetect : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir = std::filesystem::temp_directory_path() / ("fdptool-detect-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir);
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(dir); }
    void SetUp() override
    {
        if (!predictorInstalled())
            GTEST_SKIP() << "no dlib landmark predictor (Debian's libdlib-data)";
    }

    // A generated face in `pose` ("X,Y,Z" degrees) and its answer.
    static FdpFile makeFace(const std::string& name, int variant, const std::string& pose)
    {
        const ToolRun made = runFdptool("make-face -o " + quoted(dir / (name + ".wrl")) +
                                        " --vertices 6000 --variant " + std::to_string(variant) + " --rotate " + pose);
        EXPECT_EQ(made.exitCode, 0) << made.out;
        return readFdpFile((dir / (name + ".fdp")).string()).file;
    }

    static inline std::filesystem::path dir;
};

// An IndexedFaceSet ellipsoid of `rings` rings (2: a box-like solid), as VRML text.
std::string ellipsoid(float a, float b, float c, int rings)
{
    std::string points, faces;
    const int segments = std::max(4, 2 * rings);
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const float theta = 3.14159265f * float(i) / float(rings), phi = 6.2831853f * float(j) / float(segments);
            points += std::to_string(a * std::sin(theta) * std::cos(phi)) + " " + std::to_string(b * std::cos(theta)) +
                      " " + std::to_string(c * std::sin(theta) * std::sin(phi)) + ",\n";
        }
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const int k = i * segments + j, next = i * segments + (j + 1) % segments;
            faces += std::to_string(k) + " " + std::to_string(next) + " " + std::to_string(next + segments) + " " +
                     std::to_string(k + segments) + " -1\n";
        }
    return "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [\n" + points +
           "] } coordIndex [\n" + faces + "] } }\n";
}

struct Pose {
    const char* name;
    const char* rotation;
};

class FdptoolDetectPose : public FdptoolDetect, public ::testing::WithParamInterface<Pose> {};

// Y-up facing +z, Blender's Z-up, facing -z, turned 30 degrees: the face is found with no point given, every
// point is written, and the points land on their own side of the face (8.3, the left lip corner, is nearer the
// true 8.3 than the true 8.4; the same for the pupils).
TEST_P(FdptoolDetectPose, FindsTheFaceAndKeepsLeftAndRight)
{
    const std::string name = GetParam().name;
    const FdpFile truth = makeFace(name, 3, GetParam().rotation);
    const ToolRun r =
        runFdptool("detect " + quoted(dir / (name + ".wrl")) + " -o " + quoted(dir / (name + "-out.fdp")));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("face found (detector score "), std::string::npos) << r.out;
    const ReadResult out = readFdpFile((dir / (name + "-out.fdp")).string());
    ASSERT_TRUE(out.loaded);
    ASSERT_FALSE(out.hasErrors());
    EXPECT_EQ(out.file.points.size(), 84u);
    const float size = glm::length(at(*truth.find({3, 5})) - at(*truth.find({2, 1})));
    for (const auto& [left, right] : {std::pair{FeaturePointId{8, 3}, FeaturePointId{8, 4}}, {{3, 5}, {3, 6}}}) {
        const glm::vec3 found = at(*out.file.find(left));
        EXPECT_LT(glm::length(found - at(*truth.find(left))), glm::length(found - at(*truth.find(right))))
            << formatFeaturePointId(left) << " is on the wrong side";
        EXPECT_LT(glm::length(found - at(*truth.find(left))), 0.1f * size) << formatFeaturePointId(left);
    }
    // Over every point: the goal of docs/automatic-detection.md (median under 2%, 90th percentile under 5% of
    // |3.5 - 2.1|), with a margin for this coarser 6000-vertex face.
    std::vector<float> errors;
    for (const FeaturePoint& t : truth.points)
        if (const FeaturePoint* p = out.file.find(t.id()))
            errors.push_back(glm::length(at(*p) - at(t)) / size);
    ASSERT_EQ(errors.size(), 84u);
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.025f);
    EXPECT_LT(errors[errors.size() * 9 / 10], 0.06f);
}

INSTANTIATE_TEST_SUITE_P(Orientations, FdptoolDetectPose,
                         ::testing::Values(Pose{"upright", "0,0,0"}, Pose{"z_up", "-90,0,0"},
                                           Pose{"facing_minus_z", "0,180,0"}, Pose{"turned_30", "0,30,0"}),
                         [](const ::testing::TestParamInfo<Pose>& info) { return std::string(info.param.name); });

TEST_F(FdptoolDetect, WritesAFileThatValidatesAndTheDebugImage)
{
    makeFace("valid", 6, "0,0,0");
    const ToolRun r = runFdptool("detect " + quoted(dir / "valid.wrl") + " -o " + quoted(dir / "valid-out.fdp") +
                                 " --image " + quoted(dir / "valid.png"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(std::filesystem::file_size(dir / "valid.png") > 1000);
    const ToolRun v = runFdptool("validate " + quoted(dir / "valid.wrl") + " " + quoted(dir / "valid-out.fdp"));
    EXPECT_EQ(v.exitCode, 0) << v.out;
}

TEST_F(FdptoolDetect, KeepsTheGivenPoints)
{
    const FdpFile truth = makeFace("given", 2, "0,10,0");
    FdpFile given;
    given.points.push_back(*truth.find({10, 5}));
    ASSERT_TRUE(writeFdpFile(given, (dir / "given-partial.fdp").string(), nullptr));
    const ToolRun r = runFdptool("detect " + quoted(dir / "given.wrl") + " --fdp " + quoted(dir / "given-partial.fdp") +
                                 " -o " + quoted(dir / "given-out.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const FdpFile out = readFdpFile((dir / "given-out.fdp").string()).file;
    EXPECT_EQ(*out.find({10, 5}), *truth.find({10, 5}));
    EXPECT_NE(r.out.find(" 1 given;"), std::string::npos) << r.out;
}

// A model with no face (a box), the back of a head (the hair cap alone), an empty model: exit 1, a message that
// says what was tried and what to do instead, and no file.
TEST_F(FdptoolDetect, NoFaceSaysWhatWasTriedAndWritesNothing)
{
    const std::pair<const char*, std::string> models[] = {
        {"box", ellipsoid(0.1f, 0.15f, 0.12f, 2)},
        {"egg", ellipsoid(0.1f, 0.14f, 0.11f, 24)},
    };
    for (const auto& [name, text] : models) {
        std::ofstream(dir / (std::string(name) + ".wrl")) << text;
        const std::filesystem::path out = dir / (std::string(name) + "-out.fdp");
        const ToolRun r = runFdptool("detect " + quoted(dir / (std::string(name) + ".wrl")) + " -o " + quoted(out));
        EXPECT_EQ(r.exitCode, 1) << r.out;
        EXPECT_NE(r.out.find("no face found"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("views"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("fdptool suggest"), std::string::npos) << r.out;
        EXPECT_FALSE(std::filesystem::exists(out)) << name;
    }
    std::ofstream(dir / "empty.wrl") << "#VRML V2.0 utf8\n";
    const ToolRun r = runFdptool("detect " + quoted(dir / "empty.wrl") + " -o " + quoted(dir / "empty-out.fdp"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("has no vertices"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "empty-out.fdp"));
}

TEST_F(FdptoolDetect, BackOfTheHeadOnlyIsNoFace)
{
    makeFace("back", 0, "0,0,0");
    // The generated face's hair cap alone: a head seen from behind, whatever the view.
    std::ifstream in(dir / "back.wrl");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t hair = text.find("DEF Hair");
    ASSERT_NE(hair, std::string::npos);
    std::ofstream(dir / "back-only.wrl") << "#VRML V2.0 utf8\n" << text.substr(hair);
    const ToolRun r = runFdptool("detect " + quoted(dir / "back-only.wrl") + " -o " + quoted(dir / "back-out.fdp"));
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("no face found"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "back-out.fdp"));
}

// The realistic head of ../shared/data (skipped without it): ears, tongue and teeth are found present (the guide's
// registered parts once claimed too little of them and 17 points were left undefined), only 11.5 (hair
// thickness; the head is bald) is undefined, the placed points are near the truth placed by eye, the pupils
// are on the eyeballs and the tongue's points measured from its tip.
TEST_F(FdptoolDetect, TheRealisticHeadHasEveryPartButHair)
{
    const std::filesystem::path head = std::filesystem::path(FDP_SHARED_DATA_DIR) / "makehuman-head.wrl";
    if (!std::filesystem::exists(head))
        GTEST_SKIP() << head << " is not here";
    const ToolRun r = runFdptool("detect " + quoted(head) + " -o " + quoted(dir / "head.fdp"));
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("1 undefined"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("11.5\tundefined"), std::string::npos) << r.out;
    const FdpFile out = readFdpFile((dir / "head.fdp").string()).file;
    const FdpFile truth = readFdpFile(std::string(FDP_SOURCE_DIR) + "/tests/data/fdp/makehuman-head-truth.fdp").file;
    const float size = glm::length(at(*truth.find({3, 5})) - at(*truth.find({2, 1})));
    std::vector<float> errors;
    for (const FeaturePoint& t : truth.points) {
        const FeaturePoint* p = out.find(t.id());
        ASSERT_NE(p, nullptr) << formatFeaturePointId(t.id()) << " undefined";
        errors.push_back(glm::length(at(*p) - at(t)) / size);
    }
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.05f);
    // The pupils are on the iris of each eyeball, not on the cornea shell 3.8 mm (3.3%) in front of it.
    for (const FeaturePointId id : {FeaturePointId{3, 5}, FeaturePointId{3, 6}})
        EXPECT_LT(glm::length(at(*out.find(id)) - at(*truth.find(id))) / size, 0.015f) << formatFeaturePointId(id);
    // The tongue's middle and borders are measured from its tip, not slid back along this long tongue with the
    // guide's (14-19% off when they were).
    for (const FeaturePointId id : {FeaturePointId{6, 2}, FeaturePointId{6, 3}, FeaturePointId{6, 4}})
        EXPECT_LT(glm::length(at(*out.find(id)) - at(*truth.find(id))) / size, 0.10f) << formatFeaturePointId(id);
}

TEST_F(FdptoolDetect, AMissingPredictorIsNamed)
{
    makeFace("nopredictor", 0, "0,0,0");
    const ToolRun r = runFdptool("detect " + quoted(dir / "nopredictor.wrl") + " --predictor /nonexistent.dat -o " +
                                 quoted(dir / "np.fdp"));
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.out.find("/nonexistent.dat does not exist"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "np.fdp"));
}

}  // namespace
}  // namespace fdp
