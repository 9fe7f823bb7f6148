// Point export/import (src/fdp/point_formats.h): golden text per format on a 3-point file, round trips, and a
// table of malformed inputs with the position each one is reported at.
#include "fdp/point_formats.h"

#include <gtest/gtest.h>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace fdp {
namespace {

FdpFile threePoints()
{
    FdpFile file;
    file.points = {
        {8, 3, {2.5f, -2.6f, 1.5f}, 0, 8}, {2, 1, {0.0f, -6.0f, 1.0f}, 0, 2}, {3, 5, {3.0f, 3.0f, 1.1f}, 1, 2}};
    return file;
}

const std::vector<FdpFile::SurfaceRecord> kSurfaces = {{0, 24, "Skin"}, {1, 3, "Left, Eye"}};

TEST(PointFormats, JsonGolden)
{
    EXPECT_EQ(exportPoints(threePoints(), PointFormat::Json, kSurfaces, "face.wrl"),
              R"({
  "format": "fdpedit-points",
  "version": 1,
  "model": "face.wrl",
  "surfaces": [
    {"index": 0, "name": "Skin", "vertexCount": 24},
    {"index": 1, "name": "Left, Eye", "vertexCount": 3}
  ],
  "points": [
    {"id": "2.1", "position": [0, -6, 1], "surface": 0, "surfaceName": "Skin", "vertex": 2},
    {"id": "3.5", "position": [3, 3, 1.1], "surface": 1, "surfaceName": "Left, Eye", "vertex": 2},
    {"id": "8.3", "position": [2.5, -2.6, 1.5], "surface": 0, "surfaceName": "Skin", "vertex": 8}
  ]
}
)");
}

TEST(PointFormats, CsvGolden)
{
    EXPECT_EQ(exportPoints(threePoints(), PointFormat::Csv, kSurfaces, "face.wrl"),
              "id,x,y,z,surface,surface_name,vertex\n"
              "2.1,0,-6,1,0,Skin,2\n"
              "3.5,3,3,1.1,1,\"Left, Eye\",2\n"
              "8.3,2.5,-2.6,1.5,0,Skin,8\n");
}

TEST(PointFormats, PpGolden)
{
    EXPECT_EQ(exportPoints(threePoints(), PointFormat::Pp, kSurfaces, "face.wrl"),
              "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n  <DataFileName name=\"face.wrl\"/>\n"
              "  <templateName name=\"MPEG-4 FDP\"/>\n </DocumentData>\n"
              " <point x=\"0\" y=\"-6\" z=\"1\" active=\"1\" name=\"2.1\"/>\n"
              " <point x=\"3\" y=\"3\" z=\"1.1\" active=\"1\" name=\"3.5\"/>\n"
              " <point x=\"2.5\" y=\"-2.6\" z=\"1.5\" active=\"1\" name=\"8.3\"/>\n"
              "</PickedPoints>\n");
}

TEST(PointFormats, LjsonGolden)
{
    const std::string text = exportPoints(threePoints(), PointFormat::Ljson, kSurfaces, "face.wrl");
    EXPECT_TRUE(
        text.starts_with("{\n  \"version\": 2,\n  \"labels\": [\n    {\"label\": \"group 2\", \"mask\": [0, 1, 2, "))
        << text;
    EXPECT_NE(text.find("{\"label\": \"group 11\", \"mask\": [78, 79, 80, 81, 82, 83]}\n  ],"), std::string::npos);
    EXPECT_NE(text.find("\"points\": [\n      [0, -6, 1],\n      [null, null, null],\n"), std::string::npos);
    // 2.1 first, 3.5 at 14 + 4, 8.3 at 14 + 14 + 6 + 4 + 4 + 1 + 2 = 45; 84 entries in all.
    std::size_t entries = 0;
    for (std::size_t at = text.find("\n      ["); at != std::string::npos; at = text.find("\n      [", at + 1))
        ++entries;
    EXPECT_EQ(entries, 84u);
    EXPECT_NE(text.find("[null, null, null],\n      [3, 3, 1.1],"), std::string::npos);
    EXPECT_NE(text.find("[null, null, null],\n      [2.5, -2.6, 1.5],"), std::string::npos);
    EXPECT_TRUE(text.ends_with("\n    ],\n    \"connectivity\": []\n  }\n}\n")) << text;
}

TEST(PointFormats, XfaceGolden)
{
    FdpFile file = threePoints();
    file.points.push_back({9, 3, {0.0f, 0.5f, 4.0f}, -1, -1});  // position-only: Xface cannot carry it
    EXPECT_EQ(exportPoints(file, PointFormat::Xface, kSurfaces, "face.wrl"),
              R"(<?xml version="1.0" encoding="UTF-8"?>
<xfdp>
  <head>
    <file version="0.2"/>
  </head>
  <source>
    <entity alias="Rest" category="Expression">
      <mesh file="face.wrl" format="wrl"/>
    </entity>
  </source>
  <fdp name="2.1" index="2" affects="Skin">
    <indices>2</indices>
  </fdp>
  <fdp name="3.5" index="2" affects="Left, Eye">
    <indices>2</indices>
  </fdp>
  <fdp name="8.3" index="8" affects="Skin">
    <indices>8</indices>
  </fdp>
</xfdp>
)");
}

void expectRoundTrip(PointFormat format, bool carriesVertices)
{
    const FdpFile file = threePoints();
    const PointImportResult read = importPoints(exportPoints(file, format, kSurfaces, "face.wrl"), format, "in");
    EXPECT_TRUE(read.diagnostics.empty()) << read.diagnostics.front().format();
    ASSERT_EQ(read.points.size(), 3u);
    const FeaturePointId order[3] = {{2, 1}, {3, 5}, {8, 3}};
    for (int i = 0; i < 3; ++i) {
        const ImportedPoint& p = read.points[i];
        const FeaturePoint* original = file.find(order[i]);
        ASSERT_NE(original, nullptr);
        EXPECT_EQ(p.id, order[i]);
        EXPECT_EQ(p.position, original->position);
        EXPECT_EQ(p.surface, carriesVertices ? original->surface : -1);
        EXPECT_EQ(p.vertex, carriesVertices ? original->vertex : -1);
        if (carriesVertices) {
            EXPECT_EQ(p.surfaceName, kSurfaces[original->surface].name);
        }
    }
}

TEST(PointFormats, JsonRoundTrip) { expectRoundTrip(PointFormat::Json, true); }
TEST(PointFormats, CsvRoundTrip) { expectRoundTrip(PointFormat::Csv, true); }
TEST(PointFormats, PpRoundTripKeepsIdsAndPositions) { expectRoundTrip(PointFormat::Pp, false); }

TEST(PointFormats, ExportOnlyFormatsAreNotImported)
{
    EXPECT_FALSE(canImport(PointFormat::Ljson));
    EXPECT_FALSE(canImport(PointFormat::Xface));
    EXPECT_TRUE(importPoints("{}", PointFormat::Ljson, "a.ljson").hasErrors());
    EXPECT_EQ(parsePointFormat("pp"), PointFormat::Pp);
    EXPECT_FALSE(parsePointFormat("obj"));
}

struct MalformedCase {
    const char* name;
    PointFormat format;
    const char* text;
    const char* expected;  // the first diagnostic, formatted
    std::size_t pointsKept;
};

const MalformedCase kMalformed[] = {
    {"json syntax", PointFormat::Json, "{\n  \"points\": [\n    {\"id\": \"2.1\" \"position\": [0, 0, 0]}\n]}",
     "in:3:18: error: expected ',' or '}' in an object", 0},
    {"json no points", PointFormat::Json, "{\"pts\": []}",
     "in:1:1: error: expected an object with a \"points\" array (docs/point-formats.md)", 0},
    {"json unknown id", PointFormat::Json,
     "{\"points\": [\n{\"id\": \"13.1\", \"position\": [0, 0, 0]},\n{\"id\": \"2.1\", \"position\": [0, 0, 0]}]}",
     "in:2:8: error: unknown feature point '13.1'", 1},
    {"json short position", PointFormat::Json, "{\"points\": [{\"id\": \"2.1\", \"position\": [0, 0]}]}",
     "in:1:39: error: point 2.1 needs a \"position\" of three numbers", 0},
    {"json negative vertex", PointFormat::Json,
     "{\"points\": [{\"id\": \"2.1\", \"position\": [0, 0, 0], \"vertex\": -3}]}",
     "in:1:60: error: \"vertex\" must be a non-negative integer", 0},
    {"json unterminated", PointFormat::Json, "{\"points\": [{\"id\": \"2.1", "in:1:24: error: unterminated string", 0},
    {"csv no header", PointFormat::Csv, "2.1,0,0,0\n",
     "in:1:1: error: the header line has no 'id' column (expected id,x,y,z[,surface,surface_name,vertex])", 0},
    {"csv bad number", PointFormat::Csv, "id,x,y,z\n2.1,0,abc,0\n8.3,1,2,3\n",
     "in:2:7: error: expected a number for y, found 'abc'", 1},
    {"csv missing cell", PointFormat::Csv, "id,x,y,z\n2.1,0,0\n", "in:2:1: error: expected a number for z, found none",
     0},
    {"csv bad vertex", PointFormat::Csv, "id,x,y,z,surface,surface_name,vertex\n2.1,0,0,0,0,Skin,x1\n",
     "in:2:18: error: expected a vertex or surface index for vertex, found 'x1'", 0},
    {"csv duplicate", PointFormat::Csv, "id,x,y,z\n2.1,0,0,0\n2.1,1,1,1\n",
     "in:3:1: warning: feature point 2.1 again (first at line 2); this one is ignored", 1},
    {"csv open quote", PointFormat::Csv, "id,x,y,z,surface_name\n2.1,0,0,0,\"Skin\n",
     "in:2:1: error: a quoted cell is not closed", 0},
    {"pp not pp", PointFormat::Pp, "<foo/>", "in:1:1: error: not a MeshLab PickPoints file: no <PickedPoints> element",
     0},
    {"pp no name", PointFormat::Pp, "<PickedPoints>\n <point x=\"1\" y=\"2\" z=\"3\"/>\n</PickedPoints>",
     "in:2:2: error: <point> has no name attribute (the feature point id, e.g. \"8.3\")", 0},
    {"pp bad coordinate", PointFormat::Pp,
     "<PickedPoints>\n <point name=\"8.3\" x=\"1\" y=\"two\" z=\"3\"/>\n</PickedPoints>",
     "in:2:29: error: <point> needs a number in y", 0},
    {"pp inactive", PointFormat::Pp,
     "<PickedPoints>\n <point name=\"8.3\" x=\"1\" y=\"2\" z=\"3\" active=\"0\"/>\n</PickedPoints>",
     "in:2:2: warning: point 8.3 is not active in MeshLab; ignored", 0},
};

TEST(PointFormats, MalformedInputsAreReportedWithPositions)
{
    for (const MalformedCase& c : kMalformed) {
        SCOPED_TRACE(c.name);
        const PointImportResult r = importPoints(c.text, c.format, "in");
        ASSERT_FALSE(r.diagnostics.empty());
        EXPECT_EQ(r.diagnostics.front().format(), c.expected);
        EXPECT_EQ(r.points.size(), c.pointsKept);
    }
}

TEST(PointFormats, SnapUsesTheGivenVertexElseTheNearest)
{
    const std::vector<glm::vec3> skin = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    const std::vector<glm::vec3> eye = {{1.1f, 0, 0}};
    const ModelGeometry model = {SurfaceGeometry("Skin", skin), SurfaceGeometry("Eye", eye)};
    std::vector<ImportedPoint> points(4);
    points[0] = {{2, 1}, {5, 5, 5}, 0, 2, "Skin"};      // given and present: kept, position from the model
    points[1] = {{8, 3}, {1.1f, 0, 0}, -1, -1, ""};     // nearest anywhere: the eye's vertex
    points[2] = {{3, 5}, {1.9f, 0, 0}, -1, -1, "Eye"};  // named surface: nearest on the eye only
    points[3] = {{8, 4}, {0.9f, 0, 0}, 0, 99, ""};      // vertex not in the model: nearest on surface 0
    const SnapResult r = snapToModel(points, model);
    ASSERT_EQ(r.file.points.size(), 4u);
    EXPECT_EQ(r.file.points[0], (FeaturePoint{2, 1, {2, 0, 0}, 0, 2}));
    EXPECT_EQ(r.file.points[1], (FeaturePoint{8, 3, {1.1f, 0, 0}, 1, 0}));
    EXPECT_EQ(r.file.points[2], (FeaturePoint{3, 5, {1.1f, 0, 0}, 1, 0}));
    EXPECT_EQ(r.file.points[3], (FeaturePoint{8, 4, {1, 0, 0}, 0, 1}));
    ASSERT_GE(r.notes.size(), 4u);
    EXPECT_EQ(r.notes[0], "2.1: on its vertex 0.2 as given");
    EXPECT_EQ(r.notes[1], "8.3: snapped to the nearest vertex 1.0 (Eye, distance 0)");
    EXPECT_EQ(r.notes[4],
              "8.4: its vertex 0.99 is not in the model; snapped to the nearest vertex 0.1 (Skin, "
              "distance 0.1)");
    EXPECT_EQ(r.file.surfaces.size(), 2u);
}

}  // namespace
}  // namespace fdp
