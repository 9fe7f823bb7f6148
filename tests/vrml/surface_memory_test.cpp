// What loading does to save memory: a render mesh that shares the surface's triangles when its vertices are the
// surface's (Surface::renderTriangles), the path that builds such a surface without per-corner tables, and a
// flatten that releases each geometry's parsed arrays as it goes, except where DEF/USE or Inline share them.

#include "vrml/flatten.h"
#include "vrml/input.h"
#include "vrml/loader.h"
#include "vrml/parser.h"

#include <gtest/gtest.h>

#include <string>

namespace fdp::vrml {
namespace {

std::string messages(const Diagnostics& diagnostics)
{
    std::string s;
    for (const Diagnostic& d : diagnostics)
        s += d.format() + "\n";
    return s;
}

Scene load(const std::string& body)
{
    const LoadResult r = loadText("#VRML V2.0 utf8\n" + body, "test.wrl");
    EXPECT_TRUE(r.ok()) << messages(r.diagnostics);
    return r.ok() ? *r.scene : Scene{};
}

ParsedFile parse(const std::string& body)
{
    const std::string text = "#VRML V2.0 utf8\n" + body;
    auto input = Input::fromText(text);
    ParsedFile file;
    Diagnostics diagnostics;
    EXPECT_TRUE(parseVrml(*input, "test.wrl", ParseOptions{}, file, diagnostics)) << messages(diagnostics);
    return file;
}

Scene flatten(ParsedFile& file, bool consuming)
{
    Scene scene;
    Diagnostics diagnostics;
    const FileParser noInlines = [](const std::string&, Diagnostics&) { return std::shared_ptr<ParsedFile>(); };
    const bool ok = consuming ? flattenSceneConsuming(file, {}, noInlines, scene, diagnostics)
                              : flattenScene(file, {}, noInlines, scene, diagnostics);
    EXPECT_TRUE(ok) << messages(diagnostics);
    return scene;
}

// Every corner's position, normal, texture coordinate and colour, read through the render mesh: what is drawn,
// whatever the numbering of the render vertices.
void expectSameCorners(const Surface& a, const Surface& b)
{
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    ASSERT_EQ(a.renderTriangles().size(), a.triangles.size());
    ASSERT_EQ(b.renderTriangles().size(), b.triangles.size());
    EXPECT_EQ(a.render.texCoords.empty(), b.render.texCoords.empty());
    EXPECT_EQ(a.render.colors.empty(), b.render.colors.empty());
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            SCOPED_TRACE("triangle " + std::to_string(t) + " corner " + std::to_string(c));
            const std::uint32_t ra = a.renderTriangles()[t].v[c], rb = b.renderTriangles()[t].v[c];
            EXPECT_EQ(a.positions[a.triangles[t].v[c]], b.positions[b.triangles[t].v[c]]);
            EXPECT_EQ(a.positions[a.render.positionOf[ra]], a.positions[a.triangles[t].v[c]]);
            EXPECT_EQ(a.render.normals[ra], b.render.normals[rb]);
            if (!a.render.texCoords.empty()) {
                EXPECT_EQ(a.render.texCoords[ra], b.render.texCoords[rb]);
            }
            if (!a.render.colors.empty()) {
                EXPECT_EQ(a.render.colors[ra], b.render.colors[rb]);
            }
        }
}

TEST(SurfaceMemory, RenderTrianglesAreTheSurfacesWhenTheRenderMeshHasNone)
{
    Surface s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    s.triangles = {{{0, 1, 2}}};
    s.render.positionOf = {0, 1, 2};
    EXPECT_EQ(&s.renderTriangles(), &s.triangles);
    s.render.positionOf = {0, 1, 2, 0};
    s.render.triangles = {{{3, 1, 2}}};
    EXPECT_EQ(&s.renderTriangles(), &s.render.triangles);
}

// A quad, a convex pentagon and a triangle, with normals, texture coordinates and colours one per point.
constexpr const char* kPerPoint =
    "  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 2 0 0, 3 0 0, 3.5 1 0, 2.5 2 0, 1.5 1 0 ] }\n"
    "  coordIndex [ 0 1 2 3 -1 4 5 6 7 8 -1 1 4 8 -1 ]\n"
    "  texCoord TextureCoordinate { point [ 0 0, .1 0, .1 .1, 0 .1, .2 0, .3 0, .35 .1, .25 .2, .15 .1 ] }\n"
    "  color Color { color [ 1 0 0, 0 1 0, 0 0 1, 1 1 0, 0 1 1, 1 0 1, 1 1 1, .5 .5 .5, .2 .2 .2 ] }\n";

TEST(SurfaceMemory, AttributesIndexedLikeThePointsShareTheSurfacesTriangles)
{
    for (const char* ccw : {"TRUE", "FALSE"}) {
        SCOPED_TRACE(std::string("ccw ") + ccw);
        const Scene scene = load(
            std::string("Shape { geometry IndexedFaceSet {\n") + kPerPoint +
            "  normal Normal { vector [ 0 0 1, 0 0 1, 0 .6 .8, 0 .6 .8, 0 0 1, 0 0 1, .6 0 .8, .6 0 .8, 0 0 1 ] }\n"
            "  normalIndex [ 0 1 2 3 -1 4 5 6 7 8 -1 1 4 8 -1 ] ccw " +
            ccw + " } }");
        ASSERT_EQ(scene.surfaces.size(), 1u);
        const Surface& s = scene.surfaces[0];
        ASSERT_EQ(s.triangles.size(), 6u);
        EXPECT_TRUE(s.render.triangles.empty()) << "render vertex i is point i: no second list";
        EXPECT_EQ(&s.renderTriangles(), &s.triangles);
        ASSERT_EQ(s.render.positionOf.size(), 9u);
        for (std::uint32_t i = 0; i < 9; ++i)
            EXPECT_EQ(s.render.positionOf[i], i);
        EXPECT_EQ(s.render.texCoords.size(), 9u);
        EXPECT_EQ(s.render.colors.size(), 9u);
        EXPECT_NEAR(s.render.normals[2].y, 0.6f, 1e-6f);

        // The same corners as the general path gives for the same model with its normals numbered otherwise
        // (reversed, with a reversed normalIndex), which is not indexed like the points.
        const Scene general = load(
            std::string("Shape { geometry IndexedFaceSet {\n") + kPerPoint +
            "  normal Normal { vector [ 0 0 1, .6 0 .8, .6 0 .8, 0 0 1, 0 0 1, 0 .6 .8, 0 .6 .8, 0 0 1, 0 0 1 ] }\n"
            "  normalIndex [ 8 7 6 5 -1 4 3 2 1 0 -1 7 4 0 -1 ] ccw " +
            ccw + " } }");
        ASSERT_EQ(general.surfaces.size(), 1u);
        EXPECT_FALSE(general.surfaces[0].render.triangles.empty());
        expectSameCorners(s, general.surfaces[0]);
    }
}

TEST(SurfaceMemory, BadFacesAreReportedAsBeforeOnThePerPointPath)
{
    const LoadResult r = loadText(
        "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
        "  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] }\n"
        "  normal Normal { vector [ 0 0 1, 0 0 1, 0 0 1 ] }\n"
        "  coordIndex [ 0 1 2 -1 0 1 7 -1 0 1 -1 ] } }",
        "test.wrl");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.scene->surfaces.size(), 1u);
    EXPECT_EQ(r.scene->surfaces[0].triangles.size(), 1u);
    const std::string said = messages(r.diagnostics);
    EXPECT_NE(said.find("face 1 uses vertex 7 but the Coordinate has 3 points"), std::string::npos) << said;
    EXPECT_NE(said.find("face 2 has 2 vertices"), std::string::npos) << said;
}

constexpr const char* kShared =
    "DEF A Transform { translation 1 0 0 children DEF S Shape { geometry IndexedFaceSet {\n"
    "  coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n"
    "  normal DEF N Normal { vector [ 0 0 1, 0 0 1, 0 0 1, 0 0 1 ] }\n"
    "  coordIndex [ 0 1 2 -1 0 2 3 -1 ] } } }\n"
    "DEF B Transform { translation 0 5 0 children USE S }\n"
    "Shape { geometry IndexedFaceSet { coord USE C normal USE N coordIndex [ 0 1 3 -1 ] } }\n"
    "Shape { geometry IndexedLineSet { coord DEF L Coordinate { point [ 0 0 0, 0 0 1 ] } coordIndex [ 0 1 ] } }\n"
    "Shape { geometry IndexedFaceSet { coord USE L coordIndex [ 0 1 0 -1 ] } }\n"
    "Shape { geometry DEF Alone IndexedFaceSet { coord DEF P Coordinate { point [ 0 0 0, 2 0 0, 0 2 0 ] }\n"
    "  coordIndex [ 0 1 2 -1 ] } }\n";

TEST(SurfaceMemory, SharedGeometryIsKeptForEveryInstanceWhileLoading)
{
    const Scene scene = load(kShared);
    ASSERT_EQ(scene.surfaces.size(), 5u);
    // The USE'd Shape: both instances whole, each in its own place.
    for (std::size_t i : {0u, 1u}) {
        const Surface& s = scene.surfaces[i];
        ASSERT_EQ(s.positions.size(), 4u) << "surface " << i;
        EXPECT_EQ(s.triangles.size(), 2u) << "surface " << i;
        EXPECT_EQ(s.render.normals.size(), 4u) << "surface " << i;
    }
    EXPECT_EQ(scene.surfaces[0].positions[1], glm::vec3(2, 0, 0));
    EXPECT_EQ(scene.surfaces[1].positions[1], glm::vec3(1, 5, 0));
    // Another IndexedFaceSet that USEs the Coordinate and the Normal.
    EXPECT_EQ(scene.surfaces[2].positions.size(), 4u);
    EXPECT_EQ(scene.surfaces[2].triangles.size(), 1u);
    EXPECT_EQ(scene.surfaces[2].render.normals.size(), 4u);
    // A Coordinate shared with an IndexedLineSet: the lines keep their points.
    ASSERT_EQ(scene.decorations.size(), 1u);
    EXPECT_EQ(scene.decorations[0].positions.size(), 2u);
    EXPECT_EQ(scene.decorations[0].indices.size(), 2u);
    EXPECT_EQ(scene.surfaces[3].positions.size(), 2u);
    EXPECT_EQ(scene.surfaces[4].positions.size(), 3u);
}

TEST(SurfaceMemory, ConsumingFlattenReleasesOnlyWhatNoOtherInstanceReads)
{
    ParsedFile kept = parse(kShared);
    ParsedFile consumed = parse(kShared);
    const Scene a = flatten(kept, false);
    const Scene b = flatten(consumed, true);
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
    for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
        SCOPED_TRACE("surface " + std::to_string(i));
        EXPECT_EQ(a.surfaces[i].positions, b.surfaces[i].positions);
        expectSameCorners(a.surfaces[i], b.surfaces[i]);
    }
    ASSERT_EQ(b.decorations.size(), 1u);
    EXPECT_EQ(b.decorations[0].positions.size(), 2u);

    // The last Shape's geometry and points are read by that instance only: released. The others are shared.
    const NodePtr alone = consumed.roots.back()->getNode("geometry");
    ASSERT_TRUE(alone && alone->defName == "Alone");
    EXPECT_EQ(alone->getInts("coordIndex"), nullptr);  // getInts gives null for an empty array
    EXPECT_TRUE(alone->getNode("coord")->getFloats("point")->empty());
    const NodePtr shared = consumed.roots.front()->getNodes("children").front()->getNode("geometry");
    EXPECT_EQ(shared->getInts("coordIndex")->size(), 8u);
    EXPECT_EQ(shared->getNode("coord")->getFloats("point")->size(), 12u);
    EXPECT_EQ(shared->getNode("normal")->getFloats("vector")->size(), 12u);
    // Nothing is released by the flatten that keeps the file.
    EXPECT_EQ(kept.roots.back()->getNode("geometry")->getInts("coordIndex")->size(), 4u);
}

}  // namespace
}  // namespace fdp::vrml
