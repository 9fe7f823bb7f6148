// Differential test against Coin3D, an independent VRML97 implementation: every valid .wrl / .wrl.gz under
// tests/data (and the shared MakeHuman head when it is there) is read by fdpedit and by Coin, and both must see
// the same IndexedFaceSet instances in the same order, each with the same number of points and triangles and the
// same points in world space.
//
// What Coin does and how the comparison deals with it (Coin 4.0, checked with small files while writing this):
// - DEF/USE: an SoCallbackAction reaches a USEd Shape once per instance, with that instance's model matrix, as
//   fdpedit makes one surface per instance. Switch: only whichChoice. Collision: the proxy is not traversed.
//   Billboard: no rotation is applied in an SoCallbackAction, and fdpedit keeps a Billboard at rest, so the two
//   agree there. ROUTEs from a TimeSensor do not move anything until time runs, so both read the static pose.
// - LOD: Coin picks a level by the distance between the viewer (the origin, without a camera) and `center`;
//   fdpedit always shows `level[0]`. The ranges of every LOD are cleared before traversal, which makes Coin take
//   level 0 as well (with an empty range Coin draws the first level).
// - Inline: Coin resolves a relative url against the folder of the file that names it, nested Inlines included;
//   the model's folder is also put first on SoInput's search path while a model is read.
// - PROTO: Coin draws every node of a PROTO body; ISO/IEC 14772-1 4.8.3 draws only the first, as fdpedit does.
//   Files that rely on that are listed in kExcluded.
// - Textures are not traversed: Coin would read every image, and only geometry is compared.
// A file that both readers refuse counts as agreement; one that only one of them reads is a failure.

#include "coin_reader.h"
#include "vrml/loader.h"
#include "vrml/scene.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Files under tests/data that Coin does not read as ISO/IEC 14772-1 says, relative to tests/data, with the reason.
const std::map<std::string, std::string> kExcluded = {
    {"exporters/proto_body_extra_nodes.wrl",
     "Coin draws the Shape that follows the first node of a PROTO body; 4.8.3 draws only the first node"},
    {"x3d_protos/metadata_on_nodes.wrl",
     "Coin refuses X3D's metadata field outside a PROTO body ('Unknown field'); fdpedit ignores it with a warning"},
};

using fdp::coin::CoinScene;
using fdp::coin::FaceSet;
using fdp::coin::readTextWithCoin;
using fdp::coin::readWithCoin;

// Shuts Coin down after the last test, so that a sanitizer build does not report what SoDB::init() holds.
class CoinEnvironment : public testing::Environment {
public:
    void TearDown() override { fdp::coin::finishCoin(); }
};

testing::Environment* const g_coinEnvironment = testing::AddGlobalTestEnvironment(new CoinEnvironment);

std::string text(const glm::dvec3& p)
{
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.9g %.9g %.9g)", p.x, p.y, p.z);
    return buffer;
}

std::string counts(const fdp::vrml::Scene& scene, const CoinScene& coin)
{
    std::ostringstream s;
    s << "fdpedit:";
    for (const fdp::vrml::Surface& surface : scene.surfaces)
        s << " '" << surface.name << "' " << surface.positions.size();
    s << "\nCoin:   ";
    for (const FaceSet& set : coin.faceSets)
        s << " " << set.pointCount;
    return s.str();
}

// Compares the two readings of `path`; every difference is a failure that names the file, surface and vertex.
// A file that both readers refuse is no disagreement. Triangle counts are compared only for files that fdpedit
// reads without a warning: where it warns it has dropped faces on purpose (an index out of range, say) that Coin
// may still draw.
void compareWithCoin(const std::string& path)
{
    const fdp::vrml::LoadResult mine = fdp::vrml::loadFile(path);
    const CoinScene coin = readWithCoin(path);
    if (!mine.ok() && !coin.ok)
        return;
    ASSERT_TRUE(mine.ok()) << path << ": Coin reads it but fdpedit refuses it: " << mine.errorMessage();
    ASSERT_TRUE(coin.ok) << path << ": fdpedit reads it but Coin cannot (list it in kExcluded with the reason):\n"
                         << coin.messages;
    const bool compareTriangles = mine.diagnostics.empty();
    const fdp::vrml::Scene& scene = *mine.scene;
    ASSERT_EQ(scene.surfaces.size(), coin.faceSets.size())
        << path << ": fdpedit and Coin see different numbers of IndexedFaceSet instances\n"
        << counts(scene, coin);

    const fdp::vrml::Bounds bounds = scene.bounds();
    const double size = bounds.empty ? 0.0 : double(glm::length(bounds.size()));
    const double tolerance = 1e-5 * std::max(size, 1e-3);
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
        const fdp::vrml::Surface& surface = scene.surfaces[s];
        const FaceSet& set = coin.faceSets[s];
        const std::string where = path + ": surface " + std::to_string(s) + " '" + surface.name + "'";
        if (surface.positions.size() != set.pointCount) {
            ADD_FAILURE() << where << ": fdpedit has " << surface.positions.size() << " points, Coin " << set.pointCount
                          << "\n"
                          << counts(scene, coin);
            continue;
        }
        if (compareTriangles) {
            EXPECT_EQ(surface.triangles.size(), set.triangleCount) << where << ": triangle counts differ";
        }
        int reported = 0, mismatches = 0;
        for (std::size_t v = 0; v < set.points.size(); ++v) {
            const glm::dvec3 a(surface.positions[v]);
            const glm::dvec3& b = set.points[v];
            if (glm::length(a - b) <= tolerance)
                continue;
            ++mismatches;
            if (reported++ < 8)
                ADD_FAILURE() << where << ", vertex " << v << ": fdpedit " << text(a) << ", Coin " << text(b)
                              << " (tolerance " << tolerance << ")";
        }
        if (mismatches > reported)
            ADD_FAILURE() << where << ": " << mismatches - reported << " more vertices differ";
    }
}

bool isVrmlFile(const fs::path& p)
{
    const std::string name = p.filename().string();
    auto endsWith = [&](const std::string& tail) {
        return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
    };
    return endsWith(".wrl") || endsWith(".wrl.gz");
}

// Relative to tests/data, sorted, without folders named `malformed` and without kExcluded.
std::vector<std::string> dataFiles()
{
    std::vector<std::string> out;
    const fs::path root(FDP_TEST_DATA_DIR);
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        if (it->is_directory() && it->path().filename() == "malformed") {
            it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file() || !isVrmlFile(it->path()))
            continue;
        const std::string relative = it->path().lexically_relative(root).generic_string();
        if (!kExcluded.count(relative))
            out.push_back(relative);
    }
    std::sort(out.begin(), out.end());
    return out;
}

class CoinDiff : public testing::TestWithParam<std::string> {};

TEST_P(CoinDiff, SameSurfacesAsCoin) { compareWithCoin(std::string(FDP_TEST_DATA_DIR) + "/" + GetParam()); }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CoinDiff);

INSTANTIATE_TEST_SUITE_P(TestData, CoinDiff, testing::ValuesIn(dataFiles()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string name;
                             for (char c : info.param)
                                 name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return name;
                         });

// Guards against a comparison that passes because it found nothing to compare.
TEST(CoinDiffFiles, FindsTheFixturesAndHonoursTheExclusions)
{
    const std::vector<std::string> files = dataFiles();
    for (const char* expected :
         {"exporters/max8_face.wrl", "exporters/max8_face.wrl.gz", "exporters/part.wrl", "exporters/inline_face.wrl",
          "exporters/grouping_face.wrl", "x3d_protos/undeclared_is.wrl", "x3d_protos/metadata_in_protos.wrl"})
        EXPECT_NE(std::find(files.begin(), files.end(), expected), files.end()) << expected;
    for (const std::string& f : files) {
        EXPECT_EQ(kExcluded.count(f), 0u) << f;
        EXPECT_EQ(f.find("malformed/"), std::string::npos) << f;
    }
    for (const auto& [file, reason] : kExcluded)
        EXPECT_TRUE(fs::is_regular_file(fs::path(FDP_TEST_DATA_DIR) / file)) << "stale exclusion: " << file;
}

// The excluded PROTO file really is a disagreement, and fdpedit is on the side of the standard there.
TEST(CoinDiffFiles, CoinDrawsEveryNodeOfAProtoBody)
{
    const std::string path = std::string(FDP_TEST_DATA_DIR) + "/exporters/proto_body_extra_nodes.wrl";
    const CoinScene coin = readWithCoin(path);
    ASSERT_TRUE(coin.ok) << coin.messages;
    EXPECT_EQ(coin.faceSets.size(), 4u);
    const fdp::vrml::LoadResult mine = fdp::vrml::loadFile(path);
    ASSERT_TRUE(mine.ok()) << mine.errorMessage();
    EXPECT_EQ(mine.scene->surfaces.size(), 2u);
}

// The excluded metadata file really is a disagreement: Coin knows no `metadata` on a VRML97 node, even NULL, but
// ignores `metadata IS metadata` inside a PROTO body (metadata_in_protos.wrl, compared above).
TEST(CoinDiffFiles, CoinRefusesMetadataOnPlainNodes)
{
    const std::string path = std::string(FDP_TEST_DATA_DIR) + "/x3d_protos/metadata_on_nodes.wrl";
    EXPECT_FALSE(readWithCoin(path).ok);
    const CoinScene plain = readTextWithCoin(R"(#VRML V2.0 utf8
Shape { metadata NULL geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }
)",
                                             true);
    EXPECT_FALSE(plain.ok);
    EXPECT_NE(plain.messages.find("metadata"), std::string::npos) << plain.messages;
    const fdp::vrml::LoadResult mine = fdp::vrml::loadFile(path);
    ASSERT_TRUE(mine.ok()) << mine.errorMessage();
    EXPECT_EQ(mine.scene->surfaces.size(), 2u);
}

// Why the LOD ranges are cleared: Coin chooses by the distance from the viewer, here 10 from the origin.
TEST(CoinDiffFiles, CoinChoosesTheLodLevelByDistance)
{
    const std::string text = R"(#VRML V2.0 utf8
LOD { center 0 0 -10 range [ 1 ] level [
  Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] } coordIndex [ 0 1 3 2 -1 ] } }
  Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } } ] }
)";
    const CoinScene byDistance = readTextWithCoin(text, false);
    ASSERT_TRUE(byDistance.ok) << byDistance.messages;
    ASSERT_EQ(byDistance.faceSets.size(), 1u);
    EXPECT_EQ(byDistance.faceSets[0].pointCount, 3u);
    const CoinScene first = readTextWithCoin(text, true);
    ASSERT_TRUE(first.ok) << first.messages;
    ASSERT_EQ(first.faceSets.size(), 1u);
    EXPECT_EQ(first.faceSets[0].pointCount, 4u);
    const fdp::vrml::LoadResult mine = fdp::vrml::loadText(text, "lod.wrl");
    ASSERT_TRUE(mine.ok()) << mine.errorMessage();
    ASSERT_EQ(mine.scene->surfaces.size(), 1u);
    EXPECT_EQ(mine.scene->surfaces[0].positions.size(), 4u);
}

TEST(CoinDiffShared, MakeHumanHead)
{
    const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
    if (!fs::is_regular_file(path))
        GTEST_SKIP() << path << " is not there";
    compareWithCoin(path);
}

}  // namespace
