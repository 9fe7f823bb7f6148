// The committed guide face (guide_faces/, made by scripts/make-guide-face) is what the generator now writes.
// When this fails after a change to the generator, run scripts/make-guide-face and commit the result.
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "fdp/fdp_file.h"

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

}  // namespace
}  // namespace fdp::facegen
