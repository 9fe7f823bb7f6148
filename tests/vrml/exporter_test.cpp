// Models written in the styles of real exporters (tests/data/exporters, see the README there): each must load
// without a message, give one surface per Shape instance in traversal order with the counts the file describes,
// and put spot-checked vertices where the file's transforms say (P' = T C R SR S -SR -C P, ISO/IEC 14772-1 6.52).
// The expected positions were worked out from the numbers as printed in each file, in double precision, outside
// the code under test; the comments show the working for the ones that are easy to follow by hand.

#include "diagnostics_text.h"
#include "vrml/loader.h"
#include "vrml/scene.h"

#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace fdp::vrml {
namespace {

namespace fs = std::filesystem;

std::string exporterFile(const std::string& name) { return std::string(FDP_TEST_DATA_DIR) + "/exporters/" + name; }

bool sameFile(const std::string& a, const std::string& b)
{
    std::error_code ec;
    return !a.empty() && fs::equivalent(a, b, ec);
}

std::array<std::uint32_t, 3> corners(const Triangle& t) { return {t.v[0], t.v[1], t.v[2]}; }

struct SurfaceRow {
    const char* name;
    std::size_t vertices;
    std::size_t triangles;
};

struct PointRow {
    std::size_t surface;
    std::size_t vertex;
    double x, y, z;  // world space
};

struct ExporterCase {
    const char* file;
    double size;  // about the size of the model: positions must match to 1e-6 of it
    std::vector<SurfaceRow> surfaces;
    std::vector<PointRow> points;
};

void PrintTo(const ExporterCase& c, std::ostream* os) { *os << c.file; }

// clang-format off
const std::vector<ExporterCase> kCases = {
    // Blender 2.4x vrml97_export.py. The head mesh has two materials: two Shapes in DEF ME_Head Group, the second
    // with `coord USE coord_Head`, so both carry all 41 points. Skin: 8 triangles, 28 quads and the 8-gon neck
    // cap = 8 + 56 + 6 triangles; lips: 4 quads. The surfaces take the nearest DEF (ME_, not OB_). OB_EyeR only
    // says USE ME_Eye. Eye point 1 is (0 .0084853 .0084853); OB_EyeL turns it 90 degrees about y, (x y z) ->
    // (z y -x), then moves it by (.032 1.59 .105): (.0404853 1.5984853 .105). OB_EyeR turns it -90: (-z y x).
    // OB_Tongue scales y by .5 before it tilts 0.2 about x: with the order reversed point 11 would be off by 1e-4.
    {"blender24_face.wrl", 2.0,
     {{"ME_Head", 41, 70}, {"ME_Head", 41, 8}, {"ME_Eye", 20, 36}, {"ME_Eye", 20, 36}, {"ME_Teeth", 16, 28},
      {"ME_Tongue", 12, 12}},
     {{0, 0, 0, 1.67, 0.02},  // pole (0 .12 0) + (0 1.55 .02)
      {0, 1, 0, 1.65392305, 0.0700000007},
      {0, 40, -0.0318198055, 1.44607695, 0.0553553407},
      {1, 40, -0.0318198055, 1.44607695, 0.0553553407},
      {2, 1, 0.0404852809, 1.59848528, 0.105000003},
      {3, 1, -0.0404852809, 1.59848528, 0.105000003},
      {4, 15, 0.0180380959, 1.491, 0.0714155819},
      {5, 11, 0.0149999997, 1.48454987, 0.0618528295}}},
    // Blender 2.7x io_scene_vrml2: no DEF anywhere, so the surfaces are numbered; points are already in world
    // space and every face is a triangle.
    {"blender27_face.wrl", 2.0,
     {{"surface 0", 20, 36}, {"surface 1", 20, 36}, {"surface 2", 42, 80}, {"surface 3", 16, 28},
      {"surface 4", 12, 12}},
     {{0, 1, 0.040485, 1.598485, 0.105},
      {1, 1, -0.040485, 1.598485, 0.105},
      {2, 0, 0, 1.67, 0.02},
      {2, 41, 0, 1.43, 0.02},
      {3, 15, 0.018038, 1.491, 0.071416},
      {4, 11, 0.015, 1.48455, 0.061853}}},
    // 3ds Max 8: centimetres, Z-up objects under `rotation -1 0 0 1.571` and `scale 1.05 1.05 1.05`; the eyes and
    // the Jaw (with Teeth and the animated Tongue) are children of Head. Head point 17 is (0 -10 0): scaled to
    // (0 -10.5 0), turned by -1.571 about x: y = -10.5 cos 1.571 = .00214, z = 10.5 sin 1.571 = 10.4999998, moved
    // by (0 155 2): (0 155.00214 12.4999998). 1.571 is not pi/2, and the test sees the difference.
    {"max8_face.wrl", 200.0,
     {{"Head", 42, 80}, {"EyeL", 20, 36}, {"EyeR", 20, 36}, {"Teeth", 16, 28}, {"Tongue", 12, 12}},
     {{0, 0, -0.000105, 167.6, 1.99743372},  // the pole printed as "-0.0001 -0 12"
      {0, 17, 0, 155.002139, 12.4999998},
      {0, 41, 1.6023e-05, 142.4, 2.00256628},  // printed as "1.526e-005 -0 -12"
      {1, 1, 3.20532139, 160.092921, 11.8013579},
      {2, 1, -3.20532139, 160.092921, 11.8013579},
      {3, 0, -2.2995, 149.827886, 8.22992511},  // Head * Jaw * Teeth
      {4, 11, 1.575, 148.941485, 6.19653825}}},  // the Transform's own rotation, not the interpolator's
    // Maya: `center` is the rotate pivot. pSphere1 point 0 is (0 12 0): minus the centre (0 -10 0) gives (0 22 0),
    // turned .1 about x: (0 21.890092 2.196335), plus the centre and (0 160 0): (0 171.890092 2.196335).
    // pCube1 has 24 points for its 8 corners; points 0 and 15 are the same corner.
    {"maya_face.wrl", 200.0,
     {{"pSphere1", 42, 80}, {"pSphere2", 20, 36}, {"pSphere3", 20, 36}, {"pCube1", 24, 12}, {"pPlane1", 12, 12}},
     {{0, 0, 0, 171.890092, 2.19633517},
      {0, 9, 0, 165.055484, 10.2143195},
      {1, 1, 3.2, 165.348528, 9.1788224},
      {2, 1, -3.2, 165.348528, 9.1788224},
      {3, 0, -1.46813789, 150.05, 7.17421891},
      {3, 15, -1.46813789, 150.05, 7.17421891},
      {4, 11, 1.8, 148.96601, 7.1948473}}},
    // DEF Eye Shape under EyeL, USE Eye under EyeR with scale -1 1 1. Eye point 1 is (.003 .0084853 .0084853):
    // (.035 ...) on the left, (-.003 - .032 = -.035 ...) on the right; without the mirror it would be -.029.
    {"use_mirror_eye.wrl", 2.0,
     {{"Skin", 42, 80}, {"Eye", 20, 36}, {"Eye", 20, 36}},
     {{0, 0, 0, 1.72, 0},
      {1, 1, 0.035, 1.6534853, 0.0934853},
      {2, 1, -0.035, 1.6534853, 0.0934853}}},
    // PROTO EyeBall: translation, rotation and scale IS position, gaze, size; GlassEye takes every default, so its
    // points stay where the PROTO body put them. Mouth's body is a Transform whose children IS parts.
    {"proto_face.wrl", 2.0,
     {{"Skin", 42, 80}, {"EyeL", 20, 36}, {"EyeR", 20, 36}, {"GlassEye", 20, 36}, {"Teeth", 16, 28},
      {"Tongue", 12, 12}},
     {{1, 1, 0.0336857689, 1.6534853, 0.0933161589},
      {2, 1, -0.0333486151, 1.6534853, 0.0916529271},
      {3, 1, 0, 0.0084853, 0.0084853},
      {4, 15, 0.018038, 1.541, 0.051416},
      {5, 11, 0.015, 1.542, 0.0405}}},
    // Only the first node of a PROTO body is drawn (4.8.3): the Highlight Shape after it is no surface.
    {"proto_body_extra_nodes.wrl", 2.0,
     {{"EyeL", 20, 36}, {"EyeR", 20, 36}},
     {{0, 1, 0.032, 1.6534853, 0.0934853},
      {1, 1, -0.032, 1.6534853, 0.0934853}}},
    // Switch whichChoice 1 takes SkinSmile (point 25 is raised .006 from the neutral 1.54), the Switch with the
    // default whichChoice -1 shows nothing, LOD shows its first level (EyesHigh, 20 points an eye, not EyesLow's
    // 10), Anchor, Billboard (at rest) and Collision pass their children on, the Collision proxy is not drawn.
    {"grouping_face.wrl", 2.0,
     {{"SkinSmile", 42, 80}, {"EyeL", 20, 36}, {"EyeR", 20, 36}, {"Teeth", 16, 28}, {"NameTag", 4, 2},
      {"Tongue", 12, 12}},
     {{0, 25, 0, 1.546, 0.086603},
      {0, 37, 0, 1.49608, -0.05},
      {1, 1, 0.032, 1.6534853, 0.0934853},
      {2, 1, -0.032, 1.6534853, 0.0934853},
      {3, 15, 0.018038, 1.541, 0.071416},
      {4, 2, 0.03, 1.812, 0},
      {5, 11, 0.015, 1.538, 0.0625}}},
    // center and scaleOrientation on Head, the eyes and the Jaw, two levels deep.
    {"pivots_face.wrl", 2.0,
     {{"Head", 42, 80}, {"EyeL", 20, 36}, {"EyeR", 20, 36}, {"Teeth", 16, 28}, {"Tongue", 12, 12}},
     {{0, 0, -0.00139805863, 1.61888422, 0.00514278246},
      {0, 29, 0.011184469, 1.44808583, -0.127850864},
      {1, 1, 0.0316626476, 1.62928007, 0.104059281},
      {2, 1, -0.0391402061, 1.63385667, 0.105227878},
      {3, 15, 0.027735257, 1.44603613, 0.0248374022},
      {4, 11, 0.0245651677, 1.44830046, 0.0159868522}}},
    // The skin is in the file; the rest comes from part.wrl through an Inline under Head and Features (turned .1
    // about y), and keeps the DEF names of part.wrl.
    {"inline_face.wrl", 2.0,
     {{"Head", 42, 80}, {"EyeL", 20, 36}, {"EyeR", 20, 36}, {"Teeth", 16, 28}, {"Tongue", 12, 12}},
     {{0, 0, 0, 1.72, 0},
      {1, 1, 0.0411730902, 1.6534853, 0.0898235936},
      {2, 1, -0.0225071764, 1.6534853, 0.0962129322},
      {3, 15, 0.0250775884, 1.541, 0.0692584223},
      {4, 11, 0.021164651, 1.538, 0.0606902591}}},
};
// clang-format on

class ExporterModel : public testing::TestWithParam<ExporterCase> {};

TEST_P(ExporterModel, LoadsIntoTheSurfacesTheFileDescribes)
{
    const ExporterCase& c = GetParam();
    const LoadResult result = loadFile(exporterFile(c.file));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    EXPECT_TRUE(result.diagnostics.empty()) << describe(result.diagnostics);
    const Scene& scene = *result.scene;

    ASSERT_EQ(scene.surfaces.size(), c.surfaces.size());
    for (std::size_t i = 0; i < c.surfaces.size(); ++i) {
        const Surface& s = scene.surfaces[i];
        SCOPED_TRACE("surface " + std::to_string(i));
        EXPECT_EQ(s.name, c.surfaces[i].name);
        EXPECT_EQ(s.positions.size(), c.surfaces[i].vertices);
        EXPECT_EQ(s.triangles.size(), c.surfaces[i].triangles);
        for (const Triangle& t : s.triangles)
            for (std::uint32_t v : t.v)
                ASSERT_LT(v, s.positions.size());
    }

    const double tolerance = 1e-6 * c.size;
    for (const PointRow& p : c.points) {
        ASSERT_LT(p.surface, scene.surfaces.size());
        const Surface& s = scene.surfaces[p.surface];
        ASSERT_LT(p.vertex, s.positions.size());
        const glm::vec3 got = s.positions[p.vertex];
        SCOPED_TRACE("surface " + std::to_string(p.surface) + " vertex " + std::to_string(p.vertex));
        EXPECT_NEAR(got.x, p.x, tolerance);
        EXPECT_NEAR(got.y, p.y, tolerance);
        EXPECT_NEAR(got.z, p.z, tolerance);
    }
}

INSTANTIATE_TEST_SUITE_P(Exporters, ExporterModel, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<ExporterCase>& info) {
                             std::string name = info.param.file;
                             name = name.substr(0, name.find('.'));
                             return name;
                         });

TEST(ExporterModels, Blender24ShapesOfOneMeshShareTheCoordinatePoints)
{
    const LoadResult result = loadFile(exporterFile("blender24_face.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    const std::vector<Surface>& s = result.scene->surfaces;
    ASSERT_EQ(s.size(), 6u);
    EXPECT_EQ(s[0].positions, s[1].positions);
    // The lips' first face is the quad "17 25 26 18 -1": a fan from its first corner.
    ASSERT_EQ(s[1].triangles.size(), 8u);
    EXPECT_EQ(corners(s[1].triangles[0]), (std::array<std::uint32_t, 3>{17, 25, 26}));
    EXPECT_EQ(corners(s[1].triangles[1]), (std::array<std::uint32_t, 3>{17, 26, 18}));
    // The skin ends with the neck's 8-gon "40 39 38 37 36 35 34 33 -1": six triangles, the last one (40 34 33).
    EXPECT_EQ(corners(s[0].triangles.back()), (std::array<std::uint32_t, 3>{40, 34, 33}));
    EXPECT_TRUE(s[0].hasMaterial);
    EXPECT_FLOAT_EQ(s[1].material.diffuseColor.r, 0.7f);
    // Both eyes are one mesh: the same triangles, placed differently.
    ASSERT_EQ(s[2].triangles.size(), s[3].triangles.size());
    for (std::size_t t = 0; t < s[2].triangles.size(); ++t)
        EXPECT_EQ(corners(s[2].triangles[t]), corners(s[3].triangles[t]));
    EXPECT_NE(s[2].positions, s[3].positions);
}

TEST(ExporterModels, TextureUrlsResolveToTheImageBesideTheModel)
{
    const std::string image = exporterFile("skin.jpg");
    ASSERT_TRUE(fs::is_regular_file(image));
    struct Row {
        const char* file;
        std::size_t surface;
        std::vector<std::string> urls;
    };
    const std::vector<Row> rows = {
        {"blender24_face.wrl", 0, {"skin.jpg"}},
        {"blender24_face.wrl", 1, {"skin.jpg"}},                       // texture USE skin_jpg
        {"blender27_face.wrl", 2, {"textures/skin.jpg", "skin.jpg"}},  // no textures/ folder: the file name
        {"max8_face.wrl", 0, {"maps/skin.jpg"}},
        {"maya_face.wrl", 0, {R"(C:\Users\artist\maps\skin.jpg)"}},  // "C:\\Users\\..." in the file
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(std::string(row.file) + " surface " + std::to_string(row.surface));
        const LoadResult result = loadFile(exporterFile(row.file));
        ASSERT_TRUE(result.ok()) << result.errorMessage();
        ASSERT_LT(row.surface, result.scene->surfaces.size());
        const Surface& s = result.scene->surfaces[row.surface];
        EXPECT_TRUE(s.hasTexture);
        EXPECT_FALSE(s.texture.isPixelTexture());
        EXPECT_EQ(s.texture.urls, row.urls);
        EXPECT_TRUE(sameFile(s.texture.path, image)) << "resolved to '" << s.texture.path << "'";
        EXPECT_EQ(s.render.texCoords.size(), s.render.positionOf.size());
    }
    // Surfaces without an ImageTexture have none.
    const LoadResult max = loadFile(exporterFile("max8_face.wrl"));
    ASSERT_TRUE(max.ok());
    for (std::size_t i = 1; i < max.scene->surfaces.size(); ++i)
        EXPECT_FALSE(max.scene->surfaces[i].hasTexture) << i;
}

TEST(ExporterModels, Blender27TexturedShapeHasNoMaterialAndFaceColoursElsewhere)
{
    const LoadResult result = loadFile(exporterFile("blender27_face.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    const std::vector<Surface>& s = result.scene->surfaces;
    ASSERT_EQ(s.size(), 5u);
    EXPECT_FALSE(s[2].hasMaterial);  // io_scene_vrml2 writes the texture instead of the Material
    EXPECT_TRUE(s[0].hasMaterial);
    // colorPerVertex FALSE: the first six triangles of an eye are the iris colour (.2 .35 .6), the rest white.
    ASSERT_FALSE(s[0].render.colors.empty());
    const Triangle& iris = s[0].renderTriangles().front();
    EXPECT_NEAR(s[0].render.colors[iris.v[0]].b, 0.6f, 1e-6f);
    const Triangle& white = s[0].renderTriangles().back();
    EXPECT_NEAR(s[0].render.colors[white.v[0]].b, 1.0f, 1e-6f);
}

TEST(ExporterModels, GzipCopyLoadsLikeThePlainFile)
{
    const LoadResult plain = loadFile(exporterFile("max8_face.wrl"));
    const LoadResult packed = loadFile(exporterFile("max8_face.wrl.gz"));
    ASSERT_TRUE(plain.ok()) << plain.errorMessage();
    ASSERT_TRUE(packed.ok()) << packed.errorMessage();
    EXPECT_TRUE(packed.diagnostics.empty()) << describe(packed.diagnostics);
    ASSERT_EQ(packed.scene->surfaces.size(), plain.scene->surfaces.size());
    for (std::size_t i = 0; i < plain.scene->surfaces.size(); ++i) {
        const Surface& a = plain.scene->surfaces[i];
        const Surface& b = packed.scene->surfaces[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.positions, b.positions);
        ASSERT_EQ(a.triangles.size(), b.triangles.size());
        for (std::size_t t = 0; t < a.triangles.size(); ++t)
            EXPECT_EQ(corners(a.triangles[t]), corners(b.triangles[t]));
    }
}

TEST(ExporterModels, MayaSplitCubeCornersAreNotMerged)
{
    const LoadResult result = loadFile(exporterFile("maya_face.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    const Surface& cube = result.scene->surfaces.at(3);
    ASSERT_EQ(cube.positions.size(), 24u);
    // Corner (-1 -1 1) of the box is point 0 of the front face, 15 of the bottom and 21 of the left one.
    EXPECT_EQ(cube.positions[0], cube.positions[15]);
    EXPECT_EQ(cube.positions[0], cube.positions[21]);
    EXPECT_NE(cube.positions[0], cube.positions[1]);
    // Face k of the cube uses only its own points 4k .. 4k+3.
    for (std::size_t t = 0; t < cube.triangles.size(); ++t)
        for (std::uint32_t v : cube.triangles[t].v)
            EXPECT_EQ(v / 4, t / 2) << "triangle " << t;
}

TEST(ExporterModels, MirroredUseKeepsFrontFacesCounterClockwise)
{
    const LoadResult result = loadFile(exporterFile("use_mirror_eye.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    const Surface& left = result.scene->surfaces.at(1);
    const Surface& right = result.scene->surfaces.at(2);
    ASSERT_EQ(left.triangles.size(), right.triangles.size());
    // scale -1 1 1 turns the winding over; the mirrored instance swaps two corners of every triangle.
    for (std::size_t t = 0; t < left.triangles.size(); ++t) {
        const Triangle& a = left.triangles[t];
        const Triangle& b = right.triangles[t];
        EXPECT_EQ(corners(b), (std::array<std::uint32_t, 3>{a.v[0], a.v[2], a.v[1]})) << "triangle " << t;
    }
    for (std::size_t v = 0; v < left.positions.size(); ++v) {
        EXPECT_NEAR(right.positions[v].x, -left.positions[v].x, 1e-7f) << v;
        EXPECT_FLOAT_EQ(right.positions[v].y, left.positions[v].y) << v;
        EXPECT_FLOAT_EQ(right.positions[v].z, left.positions[v].z) << v;
    }
}

TEST(ExporterModels, ProtoInterfaceFieldsReachTheBody)
{
    const LoadResult result = loadFile(exporterFile("proto_face.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    const std::vector<Surface>& s = result.scene->surfaces;
    ASSERT_EQ(s.size(), 6u);
    // diffuseColor IS iris: EyeR sets it, EyeL and GlassEye keep the interface default.
    EXPECT_EQ(s[1].material.diffuseColor, glm::vec3(0.25f, 0.4f, 0.6f));
    EXPECT_EQ(s[2].material.diffuseColor, glm::vec3(0.3f, 0.25f, 0.1f));
    EXPECT_EQ(s[3].material.diffuseColor, glm::vec3(0.25f, 0.4f, 0.6f));
    // Each instance is its own copy of the body.
    EXPECT_NE(s[1].positions, s[2].positions);
    EXPECT_NE(s[1].positions, s[3].positions);
}

TEST(ExporterModels, GroupingNodesAddNoDecorations)
{
    const LoadResult result = loadFile(exporterFile("grouping_face.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    // The proxy is a Shape too; neither it nor the hidden choices end up anywhere.
    EXPECT_TRUE(result.scene->decorations.empty());
}

TEST(ExporterModels, InlineCanBeLeftOut)
{
    LoadOptions options;
    options.resolveInlines = false;
    const LoadResult result = loadFile(exporterFile("inline_face.wrl"), options);
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    ASSERT_EQ(result.scene->surfaces.size(), 1u);
    EXPECT_EQ(result.scene->surfaces[0].name, "Head");
}

// ISO/IEC 14772-1 4.8.3: an IS inside a PROTO body may name the field of a PROTO instance, so Outer's `p` reaches
// Inner's `where`: the nested instance forwards it until Outer is instantiated.
// Coin places it right, and so does fdpedit.
TEST(ExporterModels, NestedProtoForwardsAnIsField)
{
    const char* text = R"(#VRML V2.0 utf8
PROTO Inner [ field SFVec3f where 0 0 0 ] {
  Transform { translation IS where
    children Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 ] } } }
}
PROTO Outer [ field SFVec3f p 5 5 5 ] { Group { children [ Inner { where IS p } ] } }
Outer { p 1 2 3 }
Outer { }
)";
    const LoadResult result = loadText(text, exporterFile("nested_proto.wrl"));
    ASSERT_TRUE(result.ok()) << result.errorMessage();
    ASSERT_EQ(result.scene->surfaces.size(), 2u);
    EXPECT_EQ(result.scene->surfaces[0].positions[0], glm::vec3(1, 2, 3));
    EXPECT_EQ(result.scene->surfaces[1].positions[0], glm::vec3(5, 5, 5));
}

}  // namespace
}  // namespace fdp::vrml
