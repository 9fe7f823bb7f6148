// The glTF export read back by Assimp (the importer Blender-like tools and src/import/ use): one aiAnimMesh per
// exported FAP that moves a mesh, named after it, with the mesh's vertex count and the posed positions.
#include "export_fixture.h"
#include "motion/gltf_export.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <string>

namespace fdp::motion {
namespace {

const aiScene* readWithAssimp(Assimp::Importer& importer, const std::vector<std::uint8_t>& bytes, const char* hint)
{
    return importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, hint);
}

TEST(GltfAssimp, ReadsOneMorphTargetPerExportedFapWithTheRightVertexCountAndName)
{
    for (const bool binary : {true, false}) {
        const std::vector<Keyframe> keys = test::exportKeyframes();
        GltfOptions options;
        options.sequence = {keys, 2.0f};
        options.binary = binary;
        const std::vector<std::uint8_t> bytes = animatedGltf(test::exportScene(), test::exportMotion(), options);
        Assimp::Importer importer;
        const aiScene* scene = readWithAssimp(importer, bytes, binary ? "glb" : "gltf");
        ASSERT_NE(scene, nullptr) << importer.GetErrorString();
        ASSERT_EQ(scene->mNumMeshes, 3u);
        const aiMesh* skin = scene->mMeshes[0];
        EXPECT_EQ(std::string(skin->mName.C_Str()), "Skin");
        EXPECT_EQ(skin->mNumVertices, 5u);
        ASSERT_EQ(skin->mNumAnimMeshes, 1u);
        const aiAnimMesh* jaw = skin->mAnimMeshes[0];
        EXPECT_EQ(std::string(jaw->mName.C_Str()), "open_jaw");
        EXPECT_EQ(jaw->mNumVertices, skin->mNumVertices);
        ASSERT_NE(jaw->mVertices, nullptr);
        // Assimp stores a target's positions, not its displacements: vertex 1 lowered by 0.5.
        EXPECT_FLOAT_EQ(jaw->mVertices[1].y, skin->mVertices[1].y - 0.5f);
        EXPECT_FLOAT_EQ(jaw->mVertices[2].y, skin->mVertices[2].y);
        const aiMesh* lid = scene->mMeshes[1];
        ASSERT_EQ(lid->mNumAnimMeshes, 1u);
        EXPECT_EQ(std::string(lid->mAnimMeshes[0]->mName.C_Str()), "close_t_l_eyelid");
        EXPECT_EQ(lid->mAnimMeshes[0]->mNumVertices, 3u);
        EXPECT_EQ(scene->mMeshes[2]->mNumAnimMeshes, 0u);
        ASSERT_GE(scene->mNumAnimations, 1u);
        EXPECT_EQ(scene->mAnimations[0]->mNumMorphMeshChannels, 2u);
    }
}

TEST(GltfAssimp, APosedStillHasNoMorphTargets)
{
    Pose pose;
    pose[3] = 1024.0f;
    const std::vector<std::uint8_t> bytes = posedGltf(test::exportScene(), test::exportMotion(), pose, true);
    Assimp::Importer importer;
    const aiScene* scene = readWithAssimp(importer, bytes, "glb");
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        EXPECT_EQ(scene->mMeshes[m]->mNumAnimMeshes, 0u);
    EXPECT_FLOAT_EQ(scene->mMeshes[0]->mVertices[1].y, -0.5f);
}

}  // namespace
}  // namespace fdp::motion
