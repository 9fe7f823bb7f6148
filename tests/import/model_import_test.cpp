// Other formats in through Assimp (docs/model-formats.md): the sample files of tests/data/formats/, one case
// per format, and the error paths (missing file, unreadable file, limits, cancel).
#include "import/model_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <filesystem>
#include <fstream>

namespace fdp::import {
namespace {

const std::string kData = FDP_TEST_DATA_DIR "/formats/";

vrml::Scene load(const std::string& name)
{
    vrml::LoadResult r = loadModel(kData + name);
    EXPECT_TRUE(r.ok()) << r.errorMessage();
    return r.ok() ? std::move(*r.scene) : vrml::Scene{};
}

std::string canonical(const std::string& path) { return std::filesystem::weakly_canonical(path).string(); }

TEST(ModelImport, FormatsAreKnownByTheirSuffix)
{
    EXPECT_EQ(formatOf("a/face.WRL"), ModelFormat::Vrml);
    EXPECT_EQ(formatOf("face.wrl.gz"), ModelFormat::Vrml);
    for (const char* name : {"f.obj", "f.PLY", "f.stl", "f.gltf", "f.glb", "f.fbx", "f.dae"})
        EXPECT_EQ(formatOf(name), ModelFormat::Assimp) << name;
    EXPECT_EQ(formatOf("face.txt"), ModelFormat::Unknown);
    const std::string filter = openDialogFilter();
    EXPECT_TRUE(filter.starts_with("All models (*.wrl")) << filter;
    EXPECT_NE(filter.find("Wavefront OBJ (*.obj)"), std::string::npos) << filter;
    EXPECT_NE(filter.find("glTF 2.0 (*.gltf *.glb)"), std::string::npos) << filter;
}

TEST(ModelImport, ObjGroupsAreSurfacesAndSeamsAreMerged)
{
    const vrml::Scene scene = load("two_groups.obj");
    ASSERT_EQ(scene.surfaces.size(), 2u);
    const vrml::Surface& face = scene.surfaces[0];
    const vrml::Surface& eye = scene.surfaces[1];
    EXPECT_EQ(face.name, "face");
    EXPECT_EQ(eye.name, "eye");
    EXPECT_EQ(face.positions.size(), 9u) << "the 16 corner vertices are 9 points";
    EXPECT_EQ(face.triangles.size(), 8u);
    EXPECT_EQ(face.render.positionOf.size(), 12u) << "the seam column keeps two uvs per point";
    ASSERT_EQ(face.render.texCoords.size(), 12u);
    // First-appearance order: the corners of the first quad (v 1 2 5 4), then 8 and 7 of the second.
    EXPECT_EQ(face.positions[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(face.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(face.positions[2], glm::vec3(1, 1, 0));
    EXPECT_EQ(face.positions[3], glm::vec3(0, 1, 0));
    EXPECT_EQ(face.positions[4], glm::vec3(1, 2, 0.5f));
    EXPECT_EQ(eye.positions.size(), 3u);
    EXPECT_EQ(eye.triangles.size(), 1u);

    EXPECT_TRUE(face.hasMaterial);
    EXPECT_FLOAT_EQ(face.material.diffuseColor.g, 0.6f);
    EXPECT_FLOAT_EQ(face.material.specularColor.r, 0.25f);
    EXPECT_FLOAT_EQ(face.material.shininess, 0.5f) << "Ns 64 is VRML shininess 64/128";
    ASSERT_TRUE(face.hasTexture);
    EXPECT_EQ(canonical(face.texture.path), canonical(kData + "skin.png"));
    EXPECT_FLOAT_EQ(eye.material.transparency, 0.5f);
    EXPECT_FLOAT_EQ(eye.material.emissiveColor.b, 0.125f);
    EXPECT_FALSE(eye.hasTexture);
}

TEST(ModelImport, PlyKeepsVertexColours)
{
    const vrml::Scene scene = load("colored.ply");
    ASSERT_EQ(scene.surfaces.size(), 1u);
    const vrml::Surface& s = scene.surfaces[0];
    EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.triangles.size(), 4u);
    ASSERT_FALSE(s.render.colors.empty());
    bool red = false;
    for (std::size_t r = 0; r < s.render.colors.size(); ++r)
        red |= s.positions[s.render.positionOf[r]] == glm::vec3(0, 0, 0) && s.render.colors[r].r > 0.99f &&
               s.render.colors[r].g < 0.01f;
    EXPECT_TRUE(red) << "the vertex at the origin is red";
}

TEST(ModelImport, StlFacetsShareTheirCorners)
{
    const vrml::Scene scene = load("two_facets.stl");
    ASSERT_EQ(scene.surfaces.size(), 1u);
    EXPECT_EQ(scene.surfaces[0].positions.size(), 4u) << "6 facet corners, 4 points";
    EXPECT_EQ(scene.surfaces[0].triangles.size(), 2u);
}

TEST(ModelImport, GltfNodesCarryTheirTransformsMaterialsAndTexture)
{
    const vrml::Scene scene = load("textured.gltf");
    ASSERT_EQ(scene.surfaces.size(), 2u);
    const vrml::Surface& head = scene.surfaces[0];
    const vrml::Surface& jaw = scene.surfaces[1];
    EXPECT_EQ(head.name, "head");
    EXPECT_EQ(jaw.name, "jaw");
    EXPECT_EQ(head.positions.size(), 4u);
    EXPECT_EQ(head.render.positionOf.size(), 6u);
    for (const glm::vec3& p : head.positions)
        EXPECT_EQ(p.z, 2.0f) << "translated by its node";
    // jaw: scaled by 2 inside head's translation.
    EXPECT_EQ(jaw.positions[1], glm::vec3(1, 0, 2.5f));
    EXPECT_NEAR(head.material.diffuseColor.r, 0.9f, 1e-6);
    ASSERT_TRUE(head.hasTexture);
    EXPECT_EQ(canonical(head.texture.path), canonical(kData + "skin.png"));
    EXPECT_NEAR(jaw.material.emissiveColor.g, 0.1f, 1e-6);
    EXPECT_FALSE(jaw.hasTexture);
}

TEST(ModelImport, GlbEmbeddedPngBecomesPixels)
{
    const vrml::Scene scene = load("embedded.glb");
    ASSERT_EQ(scene.surfaces.size(), 2u);
    const vrml::Texture& t = scene.surfaces[0].texture;
    ASSERT_TRUE(scene.surfaces[0].hasTexture);
    ASSERT_TRUE(t.isPixelTexture());
    EXPECT_EQ(t.width, 4);
    EXPECT_EQ(t.height, 4);
    // make_samples.py: pixel (x, y) from the top is (60x+10, 60y+10, 200); PixelTexture rows run bottom up.
    ASSERT_EQ(t.pixels.size(), 64u);
    EXPECT_EQ(t.pixels[0], 10);
    EXPECT_EQ(t.pixels[1], 190) << "the first stored row is the image's bottom row";
    EXPECT_EQ(t.pixels[4 * 1 + 0], 70);
}

TEST(ModelImport, ColladaInstancesAreSurfacesInNodeOrder)
{
    const vrml::Scene scene = load("two_nodes.dae");
    ASSERT_EQ(scene.surfaces.size(), 2u);
    EXPECT_EQ(scene.surfaces[0].name, "left");
    EXPECT_EQ(scene.surfaces[1].name, "right");
    for (const vrml::Surface& s : scene.surfaces)
        EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(scene.surfaces[0].positions[1].x, -1.0f);
    EXPECT_EQ(scene.surfaces[1].positions[1].x, 3.0f);
    EXPECT_NEAR(scene.surfaces[0].material.diffuseColor.r, 0.75f, 1e-6);
    EXPECT_NEAR(scene.surfaces[0].material.shininess, 0.25f, 1e-6);
}

TEST(ModelImport, AsciiFbxModelIsASurface)
{
    const vrml::Scene scene = load("quad.fbx");
    ASSERT_EQ(scene.surfaces.size(), 1u);
    const vrml::Surface& s = scene.surfaces[0];
    EXPECT_EQ(s.name, "Cheek");
    EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.triangles.size(), 2u) << "the quad is triangulated";
    EXPECT_EQ(s.positions[2], glm::vec3(1, 1, 3)) << "Lcl Translation applied";
    EXPECT_NEAR(s.material.diffuseColor.g, 0.25f, 1e-6);
    EXPECT_NEAR(s.material.shininess, 0.125f, 1e-6);
}

TEST(ModelImport, MissingAndUnreadableFilesAreClearErrors)
{
    vrml::LoadResult missing = loadModel(kData + "no-such-model.obj");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.errorMessage().find("no-such-model.obj"), std::string::npos) << missing.errorMessage();
    EXPECT_NE(missing.errorMessage().find("cannot open"), std::string::npos) << missing.errorMessage();

    vrml::LoadResult broken = loadModel(kData + "broken.fbx");
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.errorMessage().find("broken.fbx: error: cannot read the model"), std::string::npos)
        << broken.errorMessage();

    vrml::LoadResult truncated = loadModel(kData + "truncated.glb");
    ASSERT_FALSE(truncated.ok());
    EXPECT_NE(truncated.errorMessage().find("truncated.glb"), std::string::npos) << truncated.errorMessage();
}

TEST(ModelImport, DamagedFilesAreErrorsThatSayWhat)
{
    const std::pair<const char*, const char*> cases[] = {
        {"nan_coordinate.obj", "vertex 2 of mesh 'defaultobject' has a coordinate that is not a finite number"},
        {"face_index_out_of_range.obj", "vertex index out of range"},
        {"accessor_missing.gltf", "Missing section \"accessors\""},
        {"truncated.stl", "cannot read the model"},
        {"empty.obj", "cannot read the model"},
        {"faces_without_count.ply", "mNumIndices is 0"},
    };
    for (const auto& [file, expected] : cases) {
        const vrml::LoadResult r = loadModel(kData + file);
        ASSERT_FALSE(r.ok()) << file;
        EXPECT_TRUE(r.errorMessage().starts_with(kData + file + ": error: ")) << r.errorMessage();
        EXPECT_NE(r.errorMessage().find(expected), std::string::npos) << r.errorMessage();
    }
}

TEST(ModelImport, AFailedAssimpCheckIsAReadErrorNotAnAbort)
{
    // Faces of no vertices (the PLY face lines lack their count) trip a check in Assimp's triangulation that
    // Debian's build turns into abort(). fdp_import's handler makes it an exception ReadFile reports.
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(kData + "faces_without_count.ply", aiProcess_Triangulate);
    EXPECT_EQ(scene, nullptr);
    EXPECT_NE(std::string(importer.GetErrorString()).find("Assimp's internal check"), std::string::npos)
        << importer.GetErrorString();
}

TEST(ModelImport, TheVertexCeilingStopsAHugeModel)
{
    vrml::LoadOptions options;
    options.limits.maxWorldVertices = 10;
    vrml::LoadResult r = loadModel(kData + "two_groups.obj", options);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errorMessage().find("more than 10 vertices"), std::string::npos) << r.errorMessage();
}

TEST(ModelImport, ProgressCanCancel)
{
    vrml::LoadOptions options;
    int calls = 0;
    options.progress = [&calls](double) { return ++calls < 1; };
    vrml::LoadResult r = loadModel(kData + "two_groups.obj", options);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.cancelled);
    EXPECT_GE(calls, 1);
}

}  // namespace
}  // namespace fdp::import
