// Export to VRML97 keeps the numbering (docs/model-formats.md): a model read from any format, written by
// vrml::writeSceneFile and read back by the VRML reader gives the same surfaces, names, vertex order and
// positions bit for bit, triangles, normals, texture coordinates, colours, materials and textures.
#include "import/model_import.h"
#include "vrml/scene_writer.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fdp {
namespace {

namespace fs = std::filesystem;
const std::string kData = FDP_TEST_DATA_DIR "/formats/";

class RoundTrip : public ::testing::Test {
protected:
    void SetUp() override
    {
        m_dir = fs::temp_directory_path() / ("fdp-round-trip-" + std::to_string(getpid()));
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    // Writes `scene` to `name` in the temporary folder and reads it back with the VRML reader.
    vrml::Scene writeAndRead(const vrml::Scene& scene, const std::string& name, bool gzip = false)
    {
        const std::string path = (m_dir / name).string();
        const vrml::WriteResult written = vrml::writeSceneFile(scene, path, {gzip});
        EXPECT_TRUE(written.ok) << written.error;
        vrml::LoadResult back = vrml::loadFile(path);
        EXPECT_TRUE(back.ok()) << back.errorMessage();
        for (const vrml::Diagnostic& d : back.diagnostics) {
            // The samples' textures stay in tests/data while the VRML is written to a temporary folder: the
            // reader rightly says it reads them from outside the model's folder. Nothing else may be said.
            if (d.format().find("is outside the model's folder") != std::string::npos)
                continue;
            ADD_FAILURE() << "the written file reads with a message: " << d.format();
        }
        return back.ok() ? std::move(*back.scene) : vrml::Scene{};
    }

    fs::path m_dir;
};

bool sameBits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameSurfaces(const vrml::Scene& a, const vrml::Scene& b)
{
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
    for (std::size_t s = 0; s < a.surfaces.size(); ++s) {
        const vrml::Surface& x = a.surfaces[s];
        const vrml::Surface& y = b.surfaces[s];
        SCOPED_TRACE("surface " + std::to_string(s) + " '" + x.name + "'");
        EXPECT_EQ(vrml::vrmlName(x.name), y.name);
        ASSERT_EQ(x.positions.size(), y.positions.size());
        for (std::size_t v = 0; v < x.positions.size(); ++v)
            ASSERT_TRUE(sameBits(x.positions[v], y.positions[v])) << "vertex " << v;
        ASSERT_EQ(x.triangles.size(), y.triangles.size());
        ASSERT_EQ(y.renderTriangles().size(), y.triangles.size());
        for (std::size_t t = 0; t < x.triangles.size(); ++t)
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(x.triangles[t].v[c], y.triangles[t].v[c]) << "triangle " << t;
                const std::uint32_t rx = x.renderTriangles()[t].v[c], ry = y.renderTriangles()[t].v[c];
                EXPECT_LT(glm::distance(x.render.normals[rx], y.render.normals[ry]), 1e-6f) << "triangle " << t;
                if (!x.render.texCoords.empty()) {
                    EXPECT_EQ(x.render.texCoords[rx], y.render.texCoords[ry]) << "triangle " << t;
                }
                if (!x.render.colors.empty()) {
                    EXPECT_EQ(glm::vec3(x.render.colors[rx]), glm::vec3(y.render.colors[ry])) << "triangle " << t;
                }
            }
        EXPECT_EQ(x.render.texCoords.empty(), y.render.texCoords.empty());
        EXPECT_EQ(x.render.colors.empty(), y.render.colors.empty());
        EXPECT_EQ(x.render.positionOf.size(), y.render.positionOf.size());
        EXPECT_EQ(x.hasMaterial, y.hasMaterial);
        EXPECT_EQ(x.material.diffuseColor, y.material.diffuseColor);
        EXPECT_EQ(x.material.specularColor, y.material.specularColor);
        EXPECT_EQ(x.material.emissiveColor, y.material.emissiveColor);
        EXPECT_EQ(x.material.shininess, y.material.shininess);
        EXPECT_EQ(x.material.transparency, y.material.transparency);
        EXPECT_EQ(x.material.ambientIntensity, y.material.ambientIntensity);
        EXPECT_EQ(x.solid, y.solid);
        EXPECT_EQ(x.hasTexture, y.hasTexture);
        if (x.hasTexture && !x.texture.path.empty()) {
            EXPECT_EQ(fs::weakly_canonical(x.texture.path), fs::weakly_canonical(y.texture.path));
        }
        EXPECT_EQ(x.texture.width, y.texture.width);
        EXPECT_EQ(x.texture.height, y.texture.height);
        EXPECT_EQ(x.texture.pixels, y.texture.pixels);
        EXPECT_EQ(x.texture.repeatS, y.texture.repeatS);
    }
}

class EveryFormat : public RoundTrip, public ::testing::WithParamInterface<const char*> {};

TEST_P(EveryFormat, WrittenVrmlReadsBackTheSameSurfaces)
{
    vrml::LoadResult loaded = import::loadModel(kData + GetParam());
    ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
    expectSameSurfaces(*loaded.scene, writeAndRead(*loaded.scene, "model.wrl"));
}

INSTANTIATE_TEST_SUITE_P(Samples, EveryFormat,
                         ::testing::Values("two_groups.obj", "colored.ply", "two_facets.stl", "textured.gltf",
                                           "embedded.glb", "two_nodes.dae", "quad.fbx"),
                         [](const auto& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                             return name;
                         });

std::string readText(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST_F(RoundTrip, TextureUrlsAreRelativeToTheWrittenFile)
{
    fs::create_directories(m_dir / "models");
    fs::create_directories(m_dir / "out");
    for (const char* name : {"two_groups.obj", "two_groups.mtl", "skin.png"})
        fs::copy_file(kData + name, m_dir / "models" / name);
    vrml::LoadResult loaded = import::loadModel((m_dir / "models" / "two_groups.obj").string());
    ASSERT_TRUE(loaded.ok());
    ASSERT_TRUE(vrml::writeSceneFile(*loaded.scene, (m_dir / "out" / "face.wrl").string()).ok);
    const std::string text = readText(m_dir / "out" / "face.wrl");
    EXPECT_NE(text.find("url [\"../models/skin.png\"]"), std::string::npos) << text.substr(0, 400);

    // A folder that shares nothing with the texture's below the root gets the absolute path.
    if (fs::path(kData).begin() != fs::path(kData).end() &&
        *std::next(fs::path(kData).begin()) != *std::next(m_dir.begin())) {
        ASSERT_TRUE(vrml::writeSceneFile(*import::loadModel(kData + "two_groups.obj").scene,
                                         (m_dir / "out" / "abs.wrl").string())
                        .ok);
        const std::string absolute = fs::weakly_canonical(kData + "skin.png").generic_string();
        EXPECT_NE(readText(m_dir / "out" / "abs.wrl").find("url [\"" + absolute + "\"]"), std::string::npos);
    }
}

TEST_F(RoundTrip, GzipOutputReadsBack)
{
    vrml::LoadResult loaded = import::loadModel(kData + "textured.gltf");
    ASSERT_TRUE(loaded.ok());
    expectSameSurfaces(*loaded.scene, writeAndRead(*loaded.scene, "model.wrl.gz", true));
    std::ifstream in(m_dir / "model.wrl.gz", std::ios::binary);
    char magic[2] = {};
    in.read(magic, 2);
    EXPECT_EQ(static_cast<unsigned char>(magic[0]), 0x1f);
    EXPECT_EQ(static_cast<unsigned char>(magic[1]), 0x8b);
}

TEST_F(RoundTrip, VrmlSurfacesWithUnusedPointsAndDecorationsSurvive)
{
    // Unused points keep their numbers; a line set is written; the Box is dropped with a warning.
    const char* text = R"(#VRML V2.0 utf8
DEF Head Transform { translation 1 2 3 rotation 0 1 0 0.5 children [
  Shape { appearance Appearance { material Material { diffuseColor 0.1 0.2 0.3 } }
    geometry IndexedFaceSet { coord Coordinate { point [9 9 9, 0 0 0, 1 0 0, 1 1 0, 0 1 0] }
      coordIndex [1 2 3 4 -1] creaseAngle 0.1 } }
] }
Shape { geometry IndexedFaceSet { coord Coordinate { point [0 0 0, 1 0 0, 0 1 0] } coordIndex [0 1 2]
  color Color { color [1 0 0, 0 1 0, 0 0 1] } } }
Shape { geometry IndexedLineSet { coord Coordinate { point [0 0 0, 0 0 1, 0 1 1] } coordIndex [0 1 2 -1] } }
Shape { geometry Box { size 1 1 1 } }
)";
    const std::string source = (m_dir / "source.wrl").string();
    vrml::LoadResult loaded = vrml::loadText(text, source);
    ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
    const std::string path = (m_dir / "written.wrl").string();
    const vrml::WriteResult written = vrml::writeSceneFile(*loaded.scene, path);
    ASSERT_TRUE(written.ok) << written.error;
    ASSERT_EQ(written.warnings.size(), 1u);
    EXPECT_NE(written.warnings[0].find("1 primitive decoration"), std::string::npos) << written.warnings[0];
    vrml::LoadResult back = vrml::loadFile(path);
    ASSERT_TRUE(back.ok()) << back.errorMessage();
    expectSameSurfaces(*loaded.scene, *back.scene);
    EXPECT_EQ(loaded.scene->surfaces[1].name, "surface 1");
    EXPECT_EQ(back.scene->surfaces[1].name, "surface_1");
    ASSERT_EQ(back.scene->decorations.size(), 1u);
    EXPECT_EQ(back.scene->decorations[0].kind, vrml::DecorationKind::Lines);
    EXPECT_EQ(back.scene->decorations[0].positions, loaded.scene->decorations[0].positions);
    EXPECT_EQ(back.scene->decorations[0].indices, loaded.scene->decorations[0].indices);
}

TEST_F(RoundTrip, AFailedWriteLeavesTheOldFileAlone)
{
    vrml::LoadResult loaded = import::loadModel(kData + "two_facets.stl");
    ASSERT_TRUE(loaded.ok());
    const vrml::WriteResult missingFolder =
        vrml::writeSceneFile(*loaded.scene, (m_dir / "no-such-folder" / "x.wrl").string());
    EXPECT_FALSE(missingFolder.ok);
    EXPECT_NE(missingFolder.error.find("no-such-folder"), std::string::npos) << missingFolder.error;

    // The target is a folder: the rename fails, the folder and its content stay, no temporary is left.
    fs::create_directories(m_dir / "taken.wrl" / "inside");
    const vrml::WriteResult onFolder = vrml::writeSceneFile(*loaded.scene, (m_dir / "taken.wrl").string());
    EXPECT_FALSE(onFolder.ok);
    EXPECT_TRUE(fs::is_directory(m_dir / "taken.wrl" / "inside"));
    for (const auto& entry : fs::directory_iterator(m_dir))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST(VrmlName, NamesBecomeValidIdentifiers)
{
    const std::pair<const char*, const char*> cases[] = {
        {"Head", "Head"},
        {"surface 3", "surface_3"},
        {"3eyes", "_3eyes"},
        {"-x", "_-x"},
        {"a.b#c{d}", "a_b_c_d_"},
        {"", "surface"},
        {"TRUE", "_TRUE"},
        {"USE", "_USE"},
        {"lip-upper+1", "lip-upper+1"},
        {"Kopf\xc3\xa4", "Kopf\xc3\xa4"},
        {"bad\xff", "bad_"},
    };
    for (const auto& [in, out] : cases)
        EXPECT_EQ(vrml::vrmlName(in), out) << in;
}

TEST_F(RoundTrip, MakeHumanHeadRoundTripsBitForBit)
{
    const std::string head = FDP_SHARED_DATA_DIR "/makehuman-head.wrl";
    if (!fs::exists(head))
        GTEST_SKIP() << head << " is absent";
    vrml::LoadResult loaded = vrml::loadFile(head);
    ASSERT_TRUE(loaded.ok()) << loaded.errorMessage();
    const vrml::Scene back = writeAndRead(*loaded.scene, "head.wrl");
    expectSameSurfaces(*loaded.scene, back);
    EXPECT_EQ(back.vertexCount(), loaded.scene->vertexCount());
}

}  // namespace
}  // namespace fdp
