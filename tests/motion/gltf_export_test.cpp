// motion/gltf_export.h: the glTF 2.0 export's structure checked against the specification's rules (the .glb
// container, 4-byte alignment, bufferView targets, POSITION min/max, one morph target per FAP that moves a mesh,
// their names, the weights animation), its texture embedded as PNG, and the posed still.
#include "export_fixture.h"
#include "motion/gltf_export.h"
#include "../sys/temp_folder.h"
#include "image/png_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <iterator>

namespace fdp::motion {
namespace {

using nlohmann::json;
using test::exportKeyframes;
using test::exportMotion;
using test::exportScene;

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at)
{
    std::uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}

// The JSON and BIN chunks of a .glb, after checking the container.
struct Glb {
    json document;
    std::vector<std::uint8_t> bin;
};

Glb readGlb(const std::vector<std::uint8_t>& file)
{
    Glb out;
    EXPECT_GE(file.size(), 20u);
    EXPECT_EQ(u32(file, 0), 0x46546C67u);
    EXPECT_EQ(u32(file, 4), 2u);
    EXPECT_EQ(u32(file, 8), file.size());
    const std::uint32_t jsonLength = u32(file, 12);
    EXPECT_EQ(jsonLength % 4, 0u);
    EXPECT_EQ(u32(file, 16), 0x4E4F534Au);
    out.document = json::parse(file.begin() + 20, file.begin() + 20 + jsonLength);
    const std::size_t binAt = 20 + jsonLength;
    if (binAt < file.size()) {
        const std::uint32_t binLength = u32(file, binAt);
        EXPECT_EQ(binLength % 4, 0u);
        EXPECT_EQ(u32(file, binAt + 4), 0x004E4942u);
        EXPECT_EQ(binAt + 8 + binLength, file.size());
        out.bin.assign(file.begin() + std::ptrdiff_t(binAt + 8), file.end());
    }
    return out;
}

std::vector<float> floats(const Glb& g, int accessor)
{
    const json& a = g.document["accessors"][std::size_t(accessor)];
    const json& v = g.document["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t n = a["count"].get<std::size_t>() * (a["type"] == "VEC3" ? 3 : a["type"] == "VEC2" ? 2 : 1);
    std::vector<float> out(n);
    std::memcpy(out.data(), g.bin.data() + v["byteOffset"].get<std::size_t>(), n * 4);
    return out;
}

// The rules every accessor and bufferView of the export must keep.
void checkStructure(const Glb& g)
{
    const json& d = g.document;
    EXPECT_EQ(d["asset"]["version"], "2.0");
    ASSERT_EQ(d["buffers"].size(), 1u);
    EXPECT_LE(d["buffers"][0]["byteLength"].get<std::size_t>(), g.bin.size());
    for (const json& v : d["bufferViews"]) {
        EXPECT_EQ(v["byteOffset"].get<std::size_t>() % 4, 0u);
        EXPECT_GE(v["byteLength"].get<std::size_t>(), 1u);
        EXPECT_LE(v["byteOffset"].get<std::size_t>() + v["byteLength"].get<std::size_t>(),
                  d["buffers"][0]["byteLength"].get<std::size_t>());
    }
    const auto checkView = [&](int accessor, int target) {
        const json& view = d["bufferViews"][d["accessors"][std::size_t(accessor)]["bufferView"].get<std::size_t>()];
        EXPECT_EQ(view.value("target", 0), target) << view;
    };
    for (const json& mesh : d["meshes"]) {
        for (const json& p : mesh["primitives"]) {
            for (const auto& [name, accessor] : p["attributes"].items())
                checkView(accessor.get<int>(), 34962);
            checkView(p["indices"].get<int>(), 34963);
            std::vector<json> positions = {p["attributes"]["POSITION"]};
            for (const json& t : p.value("targets", json::array()))
                positions.push_back(t["POSITION"]);
            for (const json& index : positions) {
                const json& a = d["accessors"][index.get<std::size_t>()];
                ASSERT_TRUE(a.contains("min") && a.contains("max")) << a;
                EXPECT_EQ(a["count"], d["accessors"][p["attributes"]["POSITION"].get<std::size_t>()]["count"]);
                const std::vector<float> v = floats(g, index.get<int>());
                for (std::size_t i = 0; i < v.size(); ++i) {
                    EXPECT_GE(v[i], a["min"][i % 3].get<float>());
                    EXPECT_LE(v[i], a["max"][i % 3].get<float>());
                }
            }
        }
    }
}

vrml::Scene texturedScene()
{
    vrml::Scene scene = exportScene();
    vrml::Texture& t = scene.surfaces[0].texture;
    t.width = 1;
    t.height = 2;
    t.pixels = {255, 0, 0, 255, 0, 0, 255, 255};  // bottom row red, top row blue
    scene.surfaces[0].hasTexture = true;
    return scene;
}

TEST(GltfExport, GlbKeepsTheRulesAndHasOneTargetPerFapThatMovesAMesh)
{
    const std::vector<Keyframe> keys = exportKeyframes();
    GltfOptions options;
    options.sequence = {keys, 2.0f};
    ExportResult result;
    const Glb g = readGlb(animatedGltf(texturedScene(), exportMotion(), options, &result));
    checkStructure(g);
    EXPECT_EQ(result.morphTargets, 2u);
    EXPECT_EQ(result.movingSurfaces, 2u);
    const json& d = g.document;
    ASSERT_EQ(d["meshes"].size(), 3u);
    ASSERT_EQ(d["nodes"].size(), 3u);
    EXPECT_EQ(d["nodes"][0]["name"], "Skin");
    const json& skin = d["meshes"][0];
    EXPECT_EQ(skin["extras"]["targetNames"], json::array({"open_jaw"}));
    EXPECT_EQ(skin["extras"]["fapNumbers"], json::array({3}));
    EXPECT_EQ(skin["weights"], json::array({0.0}));
    const json& prim = skin["primitives"][0];
    EXPECT_EQ(d["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()]["count"], 5);  // render vertices
    EXPECT_TRUE(prim["attributes"].contains("NORMAL"));
    EXPECT_TRUE(prim["attributes"].contains("TEXCOORD_0"));
    // At the full value (1024, the target stored at 512): twice the offsets, on both copies of vertex 0.
    const std::vector<float> jaw = floats(g, prim["targets"][0]["POSITION"].get<int>());
    EXPECT_EQ(jaw[1], -0.5f);
    EXPECT_EQ(jaw[4], -0.5f);
    EXPECT_EQ(jaw[7], 0.0f);
    EXPECT_EQ(jaw[13], -0.5f);
    EXPECT_EQ(d["meshes"][1]["extras"]["targetNames"], json::array({"close_t_l_eyelid"}));
    EXPECT_FALSE(d["meshes"][2]["primitives"][0].contains("targets"));
    EXPECT_FALSE(d["meshes"][2].contains("weights"));
    // v is flipped: glTF's texture origin is the top left.
    const std::vector<float> uv = floats(g, prim["attributes"]["TEXCOORD_0"].get<int>());
    EXPECT_EQ(uv[1], 1.0f);
    EXPECT_EQ(uv[5], 0.0f);
}

TEST(GltfExport, TheAnimationPlaysTheSequenceOnTheWeights)
{
    const std::vector<Keyframe> keys = exportKeyframes();
    GltfOptions options;
    options.sequence = {keys, 2.0f};
    const Glb g = readGlb(animatedGltf(exportScene(), exportMotion(), options));
    const json& d = g.document;
    ASSERT_EQ(d["animations"].size(), 1u);
    const json& a = d["animations"][0];
    ASSERT_EQ(a["channels"].size(), 2u);
    EXPECT_EQ(a["channels"][0]["target"]["path"], "weights");
    EXPECT_EQ(a["channels"][0]["target"]["node"], 0);
    const json& sampler = a["samplers"][0];
    const json& input = d["accessors"][sampler["input"].get<std::size_t>()];
    EXPECT_EQ(input["min"][0], 0.0f);
    EXPECT_EQ(input["max"][0], 2.0f);
    const std::vector<float> times = floats(g, sampler["input"].get<int>());
    const std::vector<float> weights = floats(g, sampler["output"].get<int>());
    ASSERT_EQ(weights.size(), times.size());  // one target on the skin
    for (std::size_t i = 1; i < times.size(); ++i)
        EXPECT_LT(times[i - 1], times[i]);
    // The jaw: 0 at the start, fully open (weight 1) at 1 s, closed again at 2 s.
    const auto at = [&](float t) { return std::size_t(std::find(times.begin(), times.end(), t) - times.begin()); };
    ASSERT_LT(at(1.0f), times.size());
    EXPECT_EQ(weights[at(0.0f)], 0.0f);
    EXPECT_EQ(weights[at(1.0f)], 1.0f);
    EXPECT_EQ(weights.back(), 0.0f);
    const std::vector<float> lid = floats(g, a["samplers"][1]["output"].get<int>());
    EXPECT_EQ(lid.back(), 0.5f);  // FAP 19 at 512 of 1024
}

TEST(GltfExport, ThePixelTextureIsEmbeddedAsPngTopRowFirst)
{
    const Glb g = readGlb(animatedGltf(texturedScene(), exportMotion(), {}));
    const json& d = g.document;
    const json& material = d["materials"][d["meshes"][0]["primitives"][0]["material"].get<std::size_t>()];
    const int texture = material["pbrMetallicRoughness"]["baseColorTexture"]["index"];
    const json& image = d["images"][d["textures"][std::size_t(texture)]["source"].get<std::size_t>()];
    EXPECT_EQ(image["mimeType"], "image/png");
    const json& view = d["bufferViews"][image["bufferView"].get<std::size_t>()];
    EXPECT_FALSE(view.contains("target"));
    image::TextureImage decoded;
    const auto begin = g.bin.begin() + view["byteOffset"].get<std::ptrdiff_t>();
    ASSERT_TRUE(image::decodePng({&*begin, view["byteLength"].get<std::size_t>()}, decoded));
    ASSERT_EQ(decoded.height, 2);
    EXPECT_EQ(decoded.rgba[2], 255);  // top row blue
    EXPECT_EQ(decoded.rgba[4], 255);  // bottom row red
    // The untextured surfaces take their VRML diffuse colour.
    const json& lid = d["materials"][d["meshes"][1]["primitives"][0]["material"].get<std::size_t>()];
    EXPECT_EQ(lid["pbrMetallicRoughness"]["baseColorFactor"], json::array({1.0, 1.0, 1.0, 1.0}));
    EXPECT_EQ(lid["pbrMetallicRoughness"]["metallicFactor"], 0.0);
}

TEST(GltfExport, GltfTextEmbedsTheBufferAsBase64)
{
    GltfOptions options;
    options.binary = false;
    const std::vector<std::uint8_t> text = animatedGltf(exportScene(), exportMotion(), options);
    const json d = json::parse(text.begin(), text.end());
    const std::string uri = d["buffers"][0]["uri"];
    const std::string prefix = "data:application/octet-stream;base64,";
    ASSERT_EQ(uri.rfind(prefix, 0), 0u);
    const std::size_t digits = uri.size() - prefix.size();
    EXPECT_EQ(digits % 4, 0u);
    const std::size_t pad = uri.back() == '=' ? (uri[uri.size() - 2] == '=' ? 2 : 1) : 0;
    EXPECT_EQ(digits / 4 * 3 - pad, d["buffers"][0]["byteLength"].get<std::size_t>());
    EXPECT_EQ(d["meshes"][0]["extras"]["targetNames"], json::array({"open_jaw"}));
}

TEST(GltfExport, PosedStillHasNoTargetsAndThePosedPositions)
{
    Pose pose;
    pose[3] = 512.0f;
    ExportResult result;
    const Glb g = readGlb(posedGltf(exportScene(), exportMotion(), pose, true, &result));
    checkStructure(g);
    EXPECT_EQ(result.movingSurfaces, 1u);
    const json& d = g.document;
    EXPECT_FALSE(d.contains("animations"));
    for (const json& mesh : d["meshes"])
        EXPECT_FALSE(mesh["primitives"][0].contains("targets"));
    const std::vector<float> p = floats(g, d["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>());
    EXPECT_EQ(p[4], -0.25f);  // vertex 1's y
    EXPECT_EQ(p[7], 1.0f);
}

TEST(GltfExport, WritesAtomicallyByExtension)
{
    testing_support::TempFolder folder;
    const std::string glbPath = (folder.path() / "face.glb").string();
    const std::string gltfPath = (folder.path() / "face.gltf").string();
    ASSERT_TRUE(writeAnimatedGltf(exportScene(), exportMotion(), glbPath, {}).ok);
    ASSERT_TRUE(writePosedGltf(exportScene(), exportMotion(), {}, gltfPath).ok);
    std::ifstream glb(glbPath, std::ios::binary), text(gltfPath);
    EXPECT_EQ(glb.get(), 'g');
    EXPECT_EQ(text.get(), '{');
    EXPECT_FALSE(writeAnimatedGltf(exportScene(), exportMotion(), (folder.path() / "no/x.glb").string(), {}).ok);
    EXPECT_EQ(folder.names().size(), 2u);
}

}  // namespace
}  // namespace fdp::motion
