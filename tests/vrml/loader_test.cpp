#include "vrml/loader.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fdp::vrml {
namespace {

namespace fs = std::filesystem;

std::string messages(const LoadResult& r)
{
    std::string s;
    for (const Diagnostic& d : r.diagnostics)
        s += d.format() + "\n";
    return s;
}

Scene load(const std::string& body, const std::string& path = "test.wrl")
{
    const LoadResult r = loadText("#VRML V2.0 utf8\n" + body, path);
    EXPECT_TRUE(r.ok()) << messages(r);
    return r.ok() ? *r.scene : Scene{};
}

constexpr const char* kQuad =
    "IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } coordIndex [ 0 1 2 3 -1 ] }";

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f)
{
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

// A temporary folder for tests that need files (Inline, textures, gzip).
struct TempDir {
    fs::path path;
    TempDir()
    {
        path = fs::temp_directory_path() / ("fdp-loader-" + std::to_string(::getpid()) + "-" +
                                            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const
    {
        const fs::path p = path / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
};

TEST(Loader, TransformAppliesTheStandardOrder)
{
    // P' = T * C * R * SR * S * -SR * -C * P, checked against each step applied by hand.
    const Scene scene = load(
        "Transform { translation 1 2 3 center 0.5 0 0 rotation 0 0 1 1.5707963 "
        "scale 2 1 1 scaleOrientation 0 0 1 0.7853982 children Shape { geometry "
        "IndexedFaceSet { coord Coordinate { point [ 1 0 0, 0 1 0, 0 0 1 ] } coordIndex [ 0 1 2 ] } } }");
    ASSERT_EQ(scene.surfaces.size(), 1u);
    const glm::vec3 center(0.5f, 0, 0);
    auto rotateZ = [](glm::vec3 p, float a) {
        return glm::vec3(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y, p.z);
    };
    auto byHand = [&](glm::vec3 p) {
        p -= center;
        p = rotateZ(p, -0.7853982f);
        p *= glm::vec3(2, 1, 1);
        p = rotateZ(p, 0.7853982f);
        p = rotateZ(p, 1.5707963f);
        p += center;
        return p + glm::vec3(1, 2, 3);
    };
    expectNear(scene.surfaces[0].positions[0], byHand({1, 0, 0}));
    expectNear(scene.surfaces[0].positions[1], byHand({0, 1, 0}));
    expectNear(scene.surfaces[0].positions[2], byHand({0, 0, 1}));
}

TEST(Loader, NestedTransformsCompose)
{
    const Scene scene = load(
        "Transform { translation 10 0 0 children Transform { scale 2 2 2 children "
        "Transform { translation 0 1 0 children Shape { geometry " +
        std::string(kQuad) + " } } } }");
    expectNear(scene.surfaces.at(0).positions[2], {12, 4, 0});
}

TEST(Loader, SurfacesAreShapeInstancesInDepthFirstOrderWithNames)
{
    const Scene scene = load(
        "DEF Head Transform { children [\n"
        "  DEF Skin Shape { geometry " +
        std::string(kQuad) +
        " }\n"
        "  DEF EyeL Transform { translation 1 0 0 children DEF Eye Shape { geometry " +
        kQuad +
        " } }\n"
        "  DEF EyeR Transform { translation -1 0 0 children USE Eye }\n"
        "  Transform { children Shape { geometry " +
        kQuad +
        " } }\n"
        "  Shape { geometry DEF TongueMesh " +
        kQuad +
        " }\n"
        "] }\n"
        "Shape { geometry " +
        kQuad + " }\n");
    ASSERT_EQ(scene.surfaces.size(), 6u);
    EXPECT_EQ(scene.surfaces[0].name, "Skin");
    EXPECT_EQ(scene.surfaces[1].name, "Eye");
    EXPECT_EQ(scene.surfaces[2].name, "Eye");   // the USE'd Shape keeps its own DEF name
    EXPECT_EQ(scene.surfaces[3].name, "Head");  // nearest named ancestor
    EXPECT_EQ(scene.surfaces[4].name, "Head");
    EXPECT_EQ(scene.surfaces[5].name, "surface 5");
    expectNear(scene.surfaces[1].positions[0], {1, 0, 0});
    expectNear(scene.surfaces[2].positions[0], {-1, 0, 0});
}

TEST(Loader, VerticesKeepTheCoordinateOrderAndUnusedPoints)
{
    const Scene scene = load(
        "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 5 5 5, 0 0 0, 1 0 0, "
        "0 1 0, 0 0 0, 9 9 9 ] } coordIndex [ 1 2 3 -1 4 2 3 -1 ] } }");
    const Surface& s = scene.surfaces.at(0);
    ASSERT_EQ(s.positions.size(), 6u);  // never merged (0 and 4 coincide) and never dropped (0 and 5 unused)
    expectNear(s.positions[0], {5, 5, 5});
    expectNear(s.positions[4], {0, 0, 0});
    expectNear(s.positions[5], {9, 9, 9});
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[1].v[0], 4u);
}

TEST(Loader, SwitchAndLodChooseOneChildGroupsPassAll)
{
    const std::string shape = std::string("Shape { geometry ") + kQuad + " }";
    const Scene scene = load("Switch { whichChoice 1 choice [ DEF A " + shape + " DEF B " + shape +
                             " ] }\n"
                             "Switch { whichChoice -1 choice [ " +
                             shape +
                             " ] }\n"
                             "LOD { level [ DEF Near " +
                             shape + " DEF Far " + shape +
                             " ] }\n"
                             "Anchor { children DEF InAnchor " +
                             shape +
                             " }\n"
                             "Billboard { children DEF InBillboard " +
                             shape +
                             " }\n"
                             "Collision { children DEF InCollision " +
                             shape +
                             " }\n"
                             "Group { children DEF InGroup " +
                             shape + " }\n");
    std::vector<std::string> names;
    for (const Surface& s : scene.surfaces)
        names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"B", "Near", "InAnchor", "InBillboard", "InCollision", "InGroup"}));
}

TEST(Loader, WindingFollowsCcwAndMirroringTransforms)
{
    auto firstTriangleNormal = [](const Surface& s) {
        const Triangle& t = s.triangles.at(0);
        return glm::normalize(
            glm::cross(s.positions[t.v[1]] - s.positions[t.v[0]], s.positions[t.v[2]] - s.positions[t.v[0]]));
    };
    const Scene scene = load(std::string("Shape { geometry ") + kQuad +
                             " }\n"
                             "Shape { geometry IndexedFaceSet { ccw FALSE coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 "
                             "0 ] } coordIndex [ 0 1 2 ] } }\n"
                             "Transform { scale -1 1 1 children Shape { geometry " +
                             kQuad + " } }\n");
    expectNear(firstTriangleNormal(scene.surfaces[0]), {0, 0, 1});
    expectNear(firstTriangleNormal(scene.surfaces[1]), {0, 0, -1});
    expectNear(firstTriangleNormal(scene.surfaces[2]), {0, 0, 1});  // a mirror flips the winding back
    // Computed normals agree with the front side.
    expectNear(scene.surfaces[2].render.normals.at(0), {0, 0, 1});
}

TEST(Loader, ConcavePolygonsAreTriangulatedInsideTheOutline)
{
    // An L shape: a fan from corner 0 would cover the notch.
    const Scene scene = load(
        "Shape { geometry IndexedFaceSet { convex FALSE coord Coordinate { point [ "
        "0 0 0, 2 0 0, 2 1 0, 1 1 0, 1 2 0, 0 2 0 ] } coordIndex [ 0 1 2 3 4 5 -1 ] } }");
    const Surface& s = scene.surfaces.at(0);
    ASSERT_EQ(s.triangles.size(), 4u);
    float area = 0;
    for (const Triangle& t : s.triangles) {
        const glm::vec3 c =
            glm::cross(s.positions[t.v[1]] - s.positions[t.v[0]], s.positions[t.v[2]] - s.positions[t.v[0]]);
        EXPECT_GT(c.z, 0.0f);
        area += 0.5f * c.z;
    }
    EXPECT_NEAR(area, 3.0f, 1e-5f);
}

TEST(Loader, CreaseAngleDecidesWhereRenderVerticesSplit)
{
    const std::string cube =
        "coord Coordinate { point [ -1 -1 -1, 1 -1 -1, 1 1 -1, -1 1 -1, -1 -1 1, 1 -1 1, 1 1 1, -1 1 1 ] } "
        "coordIndex [ 0 3 2 1 -1 4 5 6 7 -1 0 1 5 4 -1 2 3 7 6 -1 1 2 6 5 -1 0 4 7 3 -1 ]";
    const Scene scene = load("Shape { geometry IndexedFaceSet { " + cube +
                             " } }\n"
                             "Shape { geometry IndexedFaceSet { creaseAngle 3.2 " +
                             cube + " } }\n");
    EXPECT_EQ(scene.surfaces[0].positions.size(), 8u);
    EXPECT_EQ(scene.surfaces[0].render.positionOf.size(), 24u);  // flat: each corner has its face's normal
    EXPECT_EQ(scene.surfaces[1].render.positionOf.size(), 8u);   // smooth
    const glm::vec3 n = scene.surfaces[1].render.normals[0];
    const glm::vec3 p = scene.surfaces[1].positions[scene.surfaces[1].render.positionOf[0]];
    expectNear(n, glm::normalize(p));
    for (const glm::vec3& flat : scene.surfaces[0].render.normals)
        EXPECT_NEAR(std::abs(flat.x) + std::abs(flat.y) + std::abs(flat.z), 1.0f, 1e-6f);
}

TEST(Loader, GivenNormalsPerVertexPerFaceAndIndexed)
{
    const Scene scene = load(
        "Transform { rotation 0 1 0 1.5707963 children [\n"
        "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 ] "
        "  normal Normal { vector [ 0 0 2, 0 1 0 ] } normalIndex [ 0 0 1 ] } }\n"
        "Shape { geometry IndexedFaceSet { normalPerVertex FALSE coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 "
        "] } "
        "  coordIndex [ 0 1 2 -1 0 2 3 ] normal Normal { vector [ 1 0 0, 0 1 0 ] } } }\n"
        "] }");
    const Surface& a = scene.surfaces.at(0);
    ASSERT_EQ(a.render.positionOf.size(), 3u);
    expectNear(a.render.normals[0], {1, 0, 0});  // (0,0,2) normalised, then rotated about y
    expectNear(a.render.normals[2], {0, 1, 0});
    const Surface& b = scene.surfaces.at(1);
    EXPECT_EQ(b.render.positionOf.size(), 6u);  // vertices 0 and 2 carry two face normals each
    for (std::size_t t = 0; t < 2; ++t)
        for (int c = 0; c < 3; ++c)
            expectNear(b.render.normals[b.renderTriangles()[t].v[c]],
                       t == 0 ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0));
}

TEST(Loader, TextureCoordinatesSplitAtSeamsAndDefaultMapping)
{
    const Scene scene = load(
        "Shape { appearance Appearance { texture ImageTexture { url \"none.png\" } } geometry IndexedFaceSet {\n"
        "  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 0 2 3 -1 ]\n"
        "  texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1, 0.5 0.5 ] } texCoordIndex [ 0 1 2 -1 4 2 3 -1 ] } "
        "}\n"
        "Shape { appearance Appearance { texture ImageTexture { url \"none.png\" } } geometry IndexedFaceSet {\n"
        "  coord Coordinate { point [ 0 0 0, 4 0 0, 4 2 0 ] } coordIndex [ 0 1 2 ] } }\n"
        "Shape { appearance Appearance { texture ImageTexture { url \"none.png\" } "
        "  textureTransform TextureTransform { translation 0.5 0 scale 2 2 } } geometry IndexedFaceSet {\n"
        "  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 ] "
        "  texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1 ] } } }\n");
    const Surface& seam = scene.surfaces.at(0);
    EXPECT_EQ(seam.render.positionOf.size(), 5u);  // vertex 0 has two texture coordinates
    ASSERT_EQ(seam.render.texCoords.size(), 5u);
    const Surface& automatic = scene.surfaces.at(1);
    ASSERT_EQ(automatic.render.texCoords.size(), 3u);
    // s along x (the longest side, 4 units), t along y with the same scale.
    EXPECT_FLOAT_EQ(automatic.render.texCoords[2].x, 1.0f);
    EXPECT_FLOAT_EQ(automatic.render.texCoords[2].y, 0.5f);
    const Surface& transformed = scene.surfaces.at(2);
    EXPECT_FLOAT_EQ(transformed.render.texCoords[0].x, 1.0f);  // (0 + 0.5) * 2
    EXPECT_FLOAT_EQ(transformed.render.texCoords[1].x, 3.0f);
    EXPECT_FALSE(scene.surfaces[0].texture.urls.empty());
    EXPECT_TRUE(scene.surfaces[0].texture.path.empty());
}

TEST(Loader, ColorsPerVertexAndPerFace)
{
    const Scene scene = load(
        "Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] } "
        "  coordIndex [ 0 1 2 -1 0 2 3 ] color Color { color [ 1 0 0, 0 1 0 ] } colorPerVertex FALSE } }");
    const Surface& s = scene.surfaces.at(0);
    ASSERT_FALSE(s.render.colors.empty());
    EXPECT_EQ(s.render.colors[s.renderTriangles()[0].v[0]], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(s.render.colors[s.renderTriangles()[1].v[0]], glm::vec4(0, 1, 0, 1));
}

TEST(Loader, MaterialAllFieldsAndPixelTexture)
{
    const Scene scene = load(
        "Shape { appearance Appearance { material Material { diffuseColor 0.1 0.2 0.3 ambientIntensity 0.4 "
        "  emissiveColor 0.5 0.6 0.7 specularColor 0.8 0.9 1 shininess 0.25 transparency 0.75 }\n"
        "  texture PixelTexture { image 2 1 3 0xFF0000 0x0000FF repeatS FALSE } } geometry " +
        std::string(kQuad) +
        " }\n"
        "Shape { geometry " +
        kQuad + " }");
    const Surface& s = scene.surfaces.at(0);
    ASSERT_TRUE(s.hasMaterial);
    EXPECT_EQ(s.material.diffuseColor, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(s.material.ambientIntensity, 0.4f);
    EXPECT_EQ(s.material.emissiveColor, glm::vec3(0.5f, 0.6f, 0.7f));
    EXPECT_EQ(s.material.specularColor, glm::vec3(0.8f, 0.9f, 1.0f));
    EXPECT_FLOAT_EQ(s.material.shininess, 0.25f);
    EXPECT_FLOAT_EQ(s.material.transparency, 0.75f);
    ASSERT_TRUE(s.hasTexture);
    EXPECT_TRUE(s.texture.isPixelTexture());
    EXPECT_FALSE(s.texture.repeatS);
    EXPECT_TRUE(s.texture.repeatT);
    EXPECT_EQ(s.texture.pixels, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}));
    EXPECT_FALSE(scene.surfaces.at(1).hasMaterial);
}

TEST(Loader, PrimitivesLinesAndPointsAreDecorationsNotSurfaces)
{
    const Scene scene = load(
        "Shape { geometry Box { size 2 4 6 } }\n"
        "Shape { geometry Sphere { } } Shape { geometry Cone { } } Shape { geometry Cylinder { } }\n"
        "Shape { geometry " +
        std::string(kQuad) +
        " }\n"
        "Shape { geometry IndexedLineSet { coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 -1 ] "
        "} }\n"
        "Shape { geometry PointSet { coord Coordinate { point [ 0 0 0, 1 0 0 ] } } }\n");
    ASSERT_EQ(scene.surfaces.size(), 1u);
    ASSERT_EQ(scene.decorations.size(), 6u);
    EXPECT_EQ(scene.decorations[0].nodeType, "Box");
    const Bounds box = [&] {
        Bounds b;
        for (auto& p : scene.decorations[0].positions)
            b.extend(p);
        return b;
    }();
    expectNear(box.size(), {2, 4, 6});
    EXPECT_EQ(scene.decorations[4].kind, DecorationKind::Lines);
    EXPECT_EQ(scene.decorations[4].indices, (std::vector<std::uint32_t>{0, 1, 1, 2}));
    EXPECT_EQ(scene.decorations[5].kind, DecorationKind::Points);
    EXPECT_EQ(scene.decorations[5].positions.size(), 2u);
}

TEST(Loader, BadFacesAreSkippedWithWarningsAndTheRestLoads)
{
    const LoadResult r = loadText(
        "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
        "coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n"
        "coordIndex [ 0 1 2 -1 0 9 2 -1 0 1 -1 0 2 3 -1 ] } }",
        "bad.wrl");
    ASSERT_TRUE(r.ok()) << messages(r);
    EXPECT_EQ(r.scene->surfaces[0].triangles.size(), 2u);
    ASSERT_EQ(r.diagnostics.size(), 2u) << messages(r);
    EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
    EXPECT_EQ(r.diagnostics[0].pos.line, 4);
    EXPECT_EQ(r.diagnostics[0].message, "face 1 uses vertex 9 but the Coordinate has 4 points; the face is skipped");
    EXPECT_EQ(r.diagnostics[1].message, "face 2 has 2 vertices; a face needs at least 3 and is skipped");
}

// The attribute indices of every corner drawn are checked: the first one out of range, in corner order, is
// reported and that attribute is dropped; indices of faces that are skipped do not count.
TEST(Loader, AttributeIndicesOutOfRangeAreReportedOnce)
{
    const auto warnings = [](const std::string& attributes, const std::string& coordIndex = "0 1 2 -1 0 2 3 -1") {
        const LoadResult r = loadText(
            "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
            "coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n"
            "coordIndex [ " +
                coordIndex + " ]\n" + attributes + " } }",
            "bad.wrl");
        EXPECT_TRUE(r.ok()) << messages(r);
        std::string text;
        for (const Diagnostic& d : r.diagnostics)
            text += d.message + "\n";
        return text;
    };
    const std::string normals = "normal Normal { vector [ 0 0 1, 0 0 1, 0 0 1 ] } ";
    EXPECT_EQ(warnings(normals + "normalIndex [ 0 1 2 -1 0 2 7 -1 0 9 -1 ]"),
              "normal index 7 is out of range (3 normals); normals are computed instead\n");
    EXPECT_EQ(warnings(normals + "normalIndex [ 0 1 2 -1 0 2 ]"),
              "normal index -1 is out of range (3 normals); normals are computed instead\n")
        << "an index shorter than coordIndex";
    EXPECT_EQ(warnings(normals + "normalPerVertex FALSE normalIndex [ 2 3 ]"),
              "normal index 3 is out of range (3 normals); normals are computed instead\n");
    EXPECT_EQ(warnings(normals + "normalPerVertex FALSE", "0 1 2 -1 0 2 3 -1 0 3 1 -1 1 2 3 -1"),
              "normal index 3 is out of range (3 normals); normals are computed instead\n")
        << "per face without an index: face 3 has no normal";
    EXPECT_EQ(warnings(normals), "normal index 3 is out of range (3 normals); normals are computed instead\n")
        << "per vertex without an index: point 3 has no normal";
    EXPECT_EQ(warnings(normals + "normalIndex [ 0 1 2 -1 0 2 1 -1 5 5 5 -1 ]", "0 1 2 -1 0 2 3 -1 0 9 1 -1"),
              "face 2 uses vertex 9 but the Coordinate has 4 points; the face is skipped\n")
        << "the bad normal indices belong to a face that is skipped";
    EXPECT_EQ(warnings("texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } texCoordIndex [ 0 1 2 -1 0 2 4 ]"),
              "texture coordinate index 4 is out of range (4 coordinates); texture coordinates are ignored\n");
    EXPECT_EQ(warnings("color Color { color [ 1 0 0, 0 1 0 ] } colorPerVertex FALSE colorIndex [ 1 2 ]"),
              "color index 2 is out of range (2 colors); colors are ignored\n");
    EXPECT_EQ(warnings(normals + "normalIndex [ 0 1 2 -1 0 2 1 -1 ] "
                                 "texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } "
                                 "color Color { color [ 1 0 0, 0 1 0 ] } colorPerVertex FALSE"),
              "")
        << "all in range";
}

TEST(Loader, UseBombIsRefusedQuickly)
{
    std::string text = "#VRML V2.0 utf8\nDEF L0 Shape { geometry " + std::string(kQuad) + " }\n";
    for (int level = 1; level <= 15; ++level) {
        text += "DEF L" + std::to_string(level) + " Group { children [";
        for (int i = 0; i < 10; ++i)
            text += " USE L" + std::to_string(level - 1);
        text += " ] }\n";
    }
    const LoadResult r = loadText(text, "bomb.wrl");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errorMessage().find("expands to more than 100000 Shape instances"), std::string::npos)
        << r.errorMessage();
}

TEST(Loader, InlineLoadsRelativeFilesAndGuardsCycles)
{
    TempDir dir;
    dir.write("parts/eye.wrl", std::string("#VRML V2.0 utf8\nDEF EyeShape Shape { geometry ") + kQuad +
                                   " }\n"
                                   "Inline { url \"../main.wrl\" }\n");
    const std::string main = dir.write("main.wrl",
                                       "#VRML V2.0 utf8\nTransform { translation 0 0 5 children "
                                       "Inline { url [ \"http://example.invalid/eye.wrl\" \"parts/eye.wrl\" ] } }\n"
                                       "Inline { url \"parts/eye.wrl\" }\n");
    const LoadResult r = loadFile(main);
    ASSERT_TRUE(r.ok()) << messages(r);
    ASSERT_EQ(r.scene->surfaces.size(), 2u);  // the same Inline file used twice gives two surfaces
    EXPECT_EQ(r.scene->surfaces[0].name, "EyeShape");
    expectNear(r.scene->surfaces[0].positions[0], {0, 0, 5});
    expectNear(r.scene->surfaces[1].positions[0], {0, 0, 0});
    for (const Surface& s : r.scene->surfaces) {  // loading releases parsed arrays, but not those of a shared file
        EXPECT_EQ(s.positions.size(), 4u);
        EXPECT_EQ(s.triangles.size(), 2u);
    }
    const std::string all = messages(r);
    EXPECT_NE(all.find("is not fetched"), std::string::npos) << all;
    EXPECT_NE(all.find("includes itself"), std::string::npos) << all;
}

TEST(Loader, GzipFilesReadTransparentlyWhateverTheirName)
{
    TempDir dir;
    const std::string text = std::string("#VRML V2.0 utf8\nShape { geometry ") + kQuad + " }\n";
    for (const char* name : {"face.wrl.gz", "face-compressed.wrl"}) {
        const std::string path = (dir.path / name).string();
        gzFile gz = gzopen(path.c_str(), "wb");
        ASSERT_NE(gz, nullptr);
        gzwrite(gz, text.data(), unsigned(text.size()));
        gzclose(gz);
        const LoadResult r = loadFile(path);
        ASSERT_TRUE(r.ok()) << messages(r);
        EXPECT_EQ(r.scene->surfaces.at(0).positions.size(), 4u);
    }
}

TEST(Loader, TextureUrlsResolveBesideTheModel)
{
    TempDir dir;
    dir.write("maps/skin.png", "not really a png");
    dir.write("eyes.jpg", "x");
    const std::string model = dir.write(
        "face.wrl",
        std::string("#VRML V2.0 utf8\n") +
            "Shape { appearance Appearance { texture ImageTexture { url \"maps/skin.png\" } } geometry " + kQuad +
            " }\n"
            "Shape { appearance Appearance { texture ImageTexture { url \"C:\\\\Users\\\\artist\\\\eyes.jpg\" } } "
            "geometry " +
            kQuad +
            " }\n"
            "Shape { appearance Appearance { texture ImageTexture { url \"file:maps/skin%2Epng\" } } geometry " +
            kQuad +
            " }\n"
            "Shape { appearance Appearance { texture ImageTexture { url \"https://example.invalid/t.png\" } } "
            "geometry " +
            kQuad + " }\n");
    const LoadResult r = loadFile(model);
    ASSERT_TRUE(r.ok()) << messages(r);
    const auto& s = r.scene->surfaces;
    EXPECT_EQ(fs::path(s[0].texture.path), dir.path / "maps/skin.png");
    EXPECT_EQ(fs::path(s[1].texture.path), dir.path / "eyes.jpg");
    EXPECT_EQ(fs::path(s[2].texture.path), dir.path / "maps/skin.png");
    EXPECT_TRUE(s[3].texture.path.empty());
    EXPECT_NE(messages(r).find("never reads from the network"), std::string::npos);
}

TEST(Loader, MissingFileIsAnError)
{
    const LoadResult r = loadFile("/nonexistent/face.wrl");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.errorMessage(), "/nonexistent/face.wrl: error: cannot open the file: No such file or directory");
}

TEST(Loader, RealHeadFromSharedDataWhenPresent)
{
    const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
    if (!fs::exists(path))
        GTEST_SKIP() << path << " is not on this machine";
    const LoadResult r = loadFile(path);
    ASSERT_TRUE(r.ok()) << messages(r);
    EXPECT_EQ(r.scene->vertexCount(), 9796u);
    EXPECT_EQ(r.scene->triangleCount(), 18608u);
    std::vector<std::string> names;
    for (const Surface& s : r.scene->surfaces)
        names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"skin", "eye_L", "eye_R", "teeth_upper", "teeth_lower", "tongue",
                                               "eyebrows", "eyelashes"}));
    EXPECT_TRUE(r.diagnostics.empty()) << messages(r);
}

}  // namespace
}  // namespace fdp::vrml

namespace fdp::vrml {
namespace {

std::string bigModel(int points)
{
    std::string text = "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet { coord Coordinate { point [\n";
    for (int i = 0; i < points; ++i)
        text += std::to_string(i) + " 0.5 -1.25\n";
    text += "] } coordIndex [ 0 1 2 -1 ] } }\n";
    return text;
}

TEST(Loader, ReportsProgressAndCanBeCancelled)
{
    TempDir dir;
    const std::string path = dir.write("big.wrl", bigModel(300000));  // about 5 MB: several windows
    std::vector<double> seen;
    LoadOptions options;
    options.progress = [&](double f) {
        seen.push_back(f);
        return true;
    };
    const LoadResult full = loadFile(path, options);
    ASSERT_TRUE(full.ok()) << messages(full);
    ASSERT_GE(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);

    int calls = 0;
    options.progress = [&](double) { return ++calls < 2; };
    const LoadResult cancelled = loadFile(path, options);
    EXPECT_FALSE(cancelled.ok());
    EXPECT_TRUE(cancelled.cancelled);
    EXPECT_EQ(cancelled.errorMessage(), path + ": error: loading was cancelled");
}

}  // namespace
}  // namespace fdp::vrml
