// The committed guide face (guide_faces/, made by scripts/make-guide-face) is what the generator now writes.
// When this fails after a change to the generator, run scripts/make-guide-face and commit the result.
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "facegen/face_motion.h"
#include "fdp/fdp_file.h"
#include "image/png_io.h"
#include "motion/motion_file.h"
#include "sys/gzip.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <fstream>
#include <sstream>
#include <string>

namespace fdp::facegen {
namespace {

const std::string kGuideDir = FDP_SOURCE_DIR "/guide_faces/";

// The options scripts/make-guide-face passes to fdptool make-face.
FaceOptions guideOptions()
{
    FaceOptions o;
    o.variant = 0;
    o.targetVertices = 14000;
    o.eyeTextureUrl = "standard-iris.png";
    return o;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The first `count` lines of a gzip file, or "" when it cannot be read.
std::string gzipHead(const std::string& path, int count)
{
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file)
        return {};
    std::string out;
    char buffer[4096];
    for (int i = 0; i < count && gzgets(file, buffer, sizeof buffer); ++i)
        out += buffer;
    gzclose(file);
    return out;
}

TEST(GuideFace, CommittedFdpIsWhatTheGeneratorWrites)
{
    const std::string committed = readText(kGuideDir + "standard.fdp");
    ASSERT_FALSE(committed.empty()) << "missing " << kGuideDir << "standard.fdp";
    const FaceModel model = generateFace(guideOptions());
    EXPECT_EQ(committed, writeFdp(toFdpFile(model, "standard.wrl")))
        << "guide_faces/standard.fdp is stale: run scripts/make-guide-face";
    const ReadResult read = readFdp(committed, "standard.fdp");
    EXPECT_FALSE(read.hasErrors());
    EXPECT_EQ(read.file.points.size(), 84u);
}

TEST(GuideFace, CommittedModelCarriesTheCurrentStamp)
{
    const std::string head = gzipHead(kGuideDir + "standard.wrl.gz", 2);
    ASSERT_FALSE(head.empty()) << "missing or unreadable " << kGuideDir << "standard.wrl.gz";
    EXPECT_EQ(head, "#VRML V2.0 utf8\n" + generatorStamp(guideOptions()) + "\n")
        << "guide_faces/standard.wrl.gz is stale: run scripts/make-guide-face";
}

TEST(GuideFace, CommittedMotionIsWhatTheGeneratorMakes)
{
    const std::string path = kGuideDir + "standard.morphs.json.gz";
    std::string committed, error;
    ASSERT_TRUE(sys::readMaybeGzippedFile(path, committed, &error)) << error;
    const FaceModel model = generateFace(guideOptions());
    const motion::MotionSet now = generateMotion(model);
    EXPECT_EQ(committed, motion::writeMotion(now))
        << "guide_faces/standard.morphs.json.gz is stale: run scripts/make-guide-face";
    // And it is the guide's motion file: found beside the model, read back, made for its surfaces.
    EXPECT_EQ(motion::motionFileBeside(kGuideDir + "standard.wrl.gz"), path);
    const motion::MotionReadResult read = motion::readMotionFile(path);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.motion.targets.size(), now.targets.size());
    ASSERT_EQ(read.motion.surfaces.size(), model.surfaces.size());
    for (std::size_t s = 0; s < model.surfaces.size(); ++s) {
        EXPECT_EQ(read.motion.surfaces[s].name, model.surfaces[s].name);
        EXPECT_EQ(read.motion.surfaces[s].vertexCount, model.surfaces[s].positions.size());
    }
}

TEST(GuideFace, CommittedIrisIsWhatTheGeneratorDraws)
{
    image::TextureImage committed;
    std::string error;
    ASSERT_TRUE(image::readPngFile(kGuideDir + "standard-iris.png", committed, &error)) << error;
    const IrisImage now = irisImage();
    EXPECT_EQ(committed.width, now.width);
    EXPECT_EQ(committed.height, now.height);
    EXPECT_TRUE(committed.rgba == now.rgba) << "guide_faces/standard-iris.png is stale: run scripts/make-guide-face";
}

TEST(GuideFace, EyesCarryTheIrisOnlyWithTextureCoordinates)
{
    FaceOptions options = guideOptions();
    options.targetVertices = 2000;
    const FaceModel textured = generateFace(options);
    EXPECT_EQ(textured.surfaces[std::size_t(textured.surfaceIndex("LeftEye"))].textureUrl, "standard-iris.png");
    EXPECT_EQ(textured.surfaces[std::size_t(textured.surfaceIndex("RightEye"))].textureUrl, "standard-iris.png");
    EXPECT_TRUE(textured.surfaces[std::size_t(textured.surfaceIndex("Skin"))].textureUrl.empty());
    options.texCoords = false;
    const FaceModel plain = generateFace(options);
    EXPECT_TRUE(plain.surfaces[std::size_t(plain.surfaceIndex("LeftEye"))].textureUrl.empty())
        << "a texture without coordinates would be drawn as one colour";
}

TEST(GuideFace, TheIrisIsDarkAtThePupilAndWhiteOutsideTheCornea)
{
    const IrisImage iris = irisImage(64);
    const auto at = [&](int x, int y) { return iris.rgba[std::size_t((y * 64 + x) * 4)]; };
    EXPECT_LT(at(32, 32), 20) << "the pupil is black";
    EXPECT_GT(at(2, 2), 220) << "the sclera is white";
    EXPECT_GT(at(32 + 8, 32), at(32, 32)) << "the iris is lighter than the pupil";
    EXPECT_LT(at(32 + 8, 32), at(2, 2)) << "and darker than the sclera";
}

}  // namespace
}  // namespace fdp::facegen
