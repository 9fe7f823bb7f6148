// X3D left in VRML97 files, as white_dune's X3D emulation PROTOs and X3D-to-VRML97 translators write it
// (tests/data/x3d_protos, see the README there): an IS naming an interface field the PROTO does not declare, X3D
// fields VRML97 nodes lack (`attrib IS attrib`), and X3D's `metadata` field. Coin3D reads such files; fdpedit
// must read them too, with each surface and its counts as the file describes, and warnings at the exact place.

#include "diagnostics_text.h"
#include "vrml/loader.h"
#include "vrml/scene.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace fdp::vrml {
namespace {

struct SurfaceRow {
    const char* name;
    std::size_t vertices;
    std::size_t triangles;
};

// A warning at line:column whose message holds every one of `parts`.
struct WarningRow {
    int line;
    int column;
    std::vector<std::string> parts;
};

void expectWarnings(const Diagnostics& got, const std::vector<WarningRow>& want)
{
    ASSERT_EQ(got.size(), want.size()) << describe(got);
    for (std::size_t i = 0; i < want.size(); ++i) {
        const Diagnostic& d = got[i];
        SCOPED_TRACE(d.format());
        EXPECT_EQ(d.severity, Severity::Warning);
        EXPECT_EQ(d.pos.line, want[i].line);
        EXPECT_EQ(d.pos.column, want[i].column);
        for (const std::string& part : want[i].parts)
            EXPECT_NE(d.message.find(part), std::string::npos) << "missing: " << part;
    }
}

void expectSurfaces(const Scene& scene, const std::vector<SurfaceRow>& want)
{
    ASSERT_EQ(scene.surfaces.size(), want.size());
    for (std::size_t s = 0; s < want.size(); ++s) {
        SCOPED_TRACE("surface " + std::to_string(s));
        EXPECT_EQ(scene.surfaces[s].name, want[s].name);
        EXPECT_EQ(scene.surfaces[s].positions.size(), want[s].vertices);
        EXPECT_EQ(scene.surfaces[s].triangles.size(), want[s].triangles);
    }
}

struct FileCase {
    const char* file;
    std::vector<SurfaceRow> surfaces;
    std::vector<WarningRow> warnings;
};

void PrintTo(const FileCase& c, std::ostream* os) { *os << c.file; }

// clang-format off
const std::vector<FileCase> kFiles = {
    // `ccw IS ccw` with no ccw in PatchSurface: the IndexedFaceSet keeps ccw TRUE (checked below). The Script's
    // `points IS points` names nothing in Points2D, whose PointSet is a decoration. QuadSet declares `attrib` and
    // `fogCoord`, but VRML97's IndexedFaceSet has neither.
    {"undeclared_is.wrl",
     {{"Patch", 4, 2}, {"Quads", 6, 4}, {"After", 3, 1}},
     {{15, 10, {"'ccw'", "PROTO PatchSurface", "keeps its default"}},
      {31, 43, {"'points'", "PROTO Points2D", "keeps its default"}},
      {47, 7, {"'attrib' is not a field of IndexedFaceSet"}},
      {49, 7, {"'fogCoord' is not a field of IndexedFaceSet"}}}},
    // Four `metadata IS metadata` on nodes that have no metadata: one warning, at the first, counting them all.
    // The instances' own `metadata NULL` is an interface field of their PROTOs and needs no word.
    {"metadata_in_protos.wrl",
     {{"Face", 5, 4}, {"Plain", 5, 4}},
     {{10, 11, {"X3D field 'metadata'", "IndexedFaceSet", "ignored", "4 in this file"}}}},
    // Seven on plain nodes and a PROTO instance; the one nested inside a skipped MetadataInteger is not met.
    {"metadata_on_nodes.wrl",
     {{"Skin", 4, 2}, {"Eye", 3, 1}},
     {{19, 30, {"X3D field 'metadata'", "WorldInfo", "ignored", "7 in this file"}}}},
};
// clang-format on

class X3dFile : public testing::TestWithParam<FileCase> {};

TEST_P(X3dFile, LoadsWithTheSurfacesAndWarnsWhereTheX3dIs)
{
    const FileCase& c = GetParam();
    const LoadResult r = loadFile(std::string(FDP_TEST_DATA_DIR) + "/x3d_protos/" + c.file);
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    expectSurfaces(*r.scene, c.surfaces);
    expectWarnings(r.diagnostics, c.warnings);
}

INSTANTIATE_TEST_SUITE_P(TestData, X3dFile, testing::ValuesIn(kFiles),
                         [](const testing::TestParamInfo<FileCase>& info) {
                             std::string name;
                             for (const char* p = info.param.file; *p && *p != '.'; ++p)
                                 name += *p;
                             return name;
                         });

// "Keeps its default" means ccw TRUE: the patch's first triangle faces +z as the file winds it.
TEST(X3dCompat, UndeclaredIsLeavesTheFieldAtItsDefault)
{
    const LoadResult r = loadFile(std::string(FDP_TEST_DATA_DIR) + "/x3d_protos/undeclared_is.wrl");
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    const Surface& patch = r.scene->surfaces.at(0);
    const Triangle& t = patch.triangles.at(0);
    const glm::vec3 n = glm::cross(patch.positions[t.v[1]] - patch.positions[t.v[0]],
                                   patch.positions[t.v[2]] - patch.positions[t.v[0]]);
    EXPECT_GT(n.z, 0.0f);
}

// An undeclared IS on a PROTO instance inside another PROTO's body: the inner instance takes its own default.
TEST(X3dCompat, UndeclaredIsOnAnInstanceGivesTheInstanceDefault)
{
    const LoadResult r = loadText(R"(#VRML V2.0 utf8
PROTO Tri [ exposedField MFVec3f points [ 0 0 0, 1 0 0, 0 1 0, 5 5 5 ] ] {
  IndexedFaceSet { coord Coordinate { point IS points } coordIndex [ 0 1 2 -1 ] }
}
PROTO Outer [ ] { Tri { points IS corners } }
Shape { geometry Outer { } }
)",
                                  "nested.wrl");
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    expectSurfaces(*r.scene, {{"surface 0", 4, 1}});
    expectWarnings(r.diagnostics, {{5, 35, {"'corners'", "PROTO Outer", "'points' of Tri keeps its default"}}});
}

// Whatever follows `metadata` is skipped, and the Shape after it still loads. One row per form of the value.
struct SkipCase {
    const char* name;
    const char* value;  // written as `Group { metadata <value> }`
};

void PrintTo(const SkipCase& c, std::ostream* os) { *os << c.value; }

// clang-format off
const SkipCase kSkipCases[] = {
    {"Null", "NULL"},
    {"Use", "USE Defined"},
    {"UnknownX3dNode", "MetadataString { name \"n\" value [ \"a\" \"b\" ] reference \"\" }"},
    {"DefUnknownNode", "DEF M MetadataFloat { value [ 1.5 -2e3 ] }"},
    {"KnownNode", "WorldInfo { title \"t\" }"},
    {"NestedSets", "MetadataSet { value [ MetadataSet { value [ MetadataInteger { value [ 1 2 ] } ] } ] }"},
    {"MfNodeBrackets", "[ MetadataDouble { } NULL MetadataBoolean { value TRUE } ]"},
    {"EmptyBrackets", "[ ]"},
    {"BracesInStrings", "MetadataString { value [ \"} ] { [\" \"\\\" }\" ] }"},
    {"CommentInside", "MetadataString { # } ]\n value \"x\" }"},
};
// clang-format on

class MetadataValue : public testing::TestWithParam<SkipCase> {};

TEST_P(MetadataValue, IsSkippedAndTheRestLoads)
{
    const std::string text = std::string("#VRML V2.0 utf8\nDEF Defined WorldInfo { }\nGroup { metadata ") +
                             GetParam().value +
                             " }\n"
                             "DEF After Shape { geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, "
                             "0 1 0 ] } coordIndex [ 0 1 2 -1 ] } }\n";
    const LoadResult r = loadText(text, "value.wrl");
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    expectSurfaces(*r.scene, {{"After", 3, 1}});
    expectWarnings(r.diagnostics, {{3, 9, {"X3D field 'metadata' of Group ignored"}}});
}

INSTANTIATE_TEST_SUITE_P(Forms, MetadataValue, testing::ValuesIn(kSkipCases),
                         [](const testing::TestParamInfo<SkipCase>& info) { return std::string(info.param.name); });

// A file with a metadata field on every node says so once, with the first place and the count.
TEST(X3dCompat, TenThousandMetadataFieldsGiveOneWarning)
{
    std::string text = "#VRML V2.0 utf8\nGroup { children [\n";
    for (int i = 0; i < 10'000; ++i)
        text += "  Group { metadata MetadataString { value \"" + std::to_string(i) + "\" } }\n";
    text += "] }\n";
    const LoadResult r = loadText(text, "many.wrl");
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    expectWarnings(r.diagnostics, {{3, 11, {"X3D field 'metadata' of Group ignored", "10000 in this file"}}});
}

// Metadata nested far deeper than nodes may be: the skip counts brackets, it does not recurse.
TEST(X3dCompat, DeeplyNestedMetadataIsSkippedWithoutRecursion)
{
    std::string text = "#VRML V2.0 utf8\nGroup { metadata ";
    for (int i = 0; i < 100'000; ++i)
        text += "MetadataSet { value [ ";
    for (int i = 0; i < 100'000; ++i)
        text += "] } ";
    text += "}\n";
    const LoadResult r = loadText(text, "deep.wrl");
    ASSERT_TRUE(r.ok()) << describe(r.diagnostics);
    expectWarnings(r.diagnostics, {{2, 9, {"X3D field 'metadata' of Group ignored"}}});
}

struct BrokenCase {
    const char* name;
    const char* text;  // after the header line
    int line;
    int column;
    const char* message;
};

void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.text; }

// clang-format off
const BrokenCase kBrokenCases[] = {
    {"IsOutsideAProto", "Group { metadata IS metadata }", 2, 18, "IS is only allowed inside a PROTO body"},
    {"UnclosedNode", "Group { metadata MetadataString { value \"x\"\n", 3, 1,
     "expected '}' to close the block opened near line 2 but found the end of the file"},
    {"NoValue", "Group { metadata }", 2, 18, "expected a value but found '}'"},
    {"IsWithoutName", "PROTO P [ ] { Group { metadata IS } }", 2, 35,
     "expected an interface field name after IS but found '}'"},
};
// clang-format on

class BrokenMetadata : public testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenMetadata, IsAnErrorAtThePlace)
{
    const BrokenCase& c = GetParam();
    const LoadResult r = loadText(std::string("#VRML V2.0 utf8\n") + c.text, "broken.wrl");
    ASSERT_FALSE(r.ok());
    const Diagnostic& error = r.diagnostics.back();
    EXPECT_EQ(error.severity, Severity::Error) << describe(r.diagnostics);
    EXPECT_EQ(error.pos.line, c.line) << describe(r.diagnostics);
    EXPECT_EQ(error.pos.column, c.column) << describe(r.diagnostics);
    EXPECT_EQ(error.message, c.message);
}

INSTANTIATE_TEST_SUITE_P(Values, BrokenMetadata, testing::ValuesIn(kBrokenCases),
                         [](const testing::TestParamInfo<BrokenCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fdp::vrml
