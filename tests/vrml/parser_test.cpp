#include "diagnostics_text.h"
#include "vrml/input.h"
#include "vrml/parser.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

namespace fdp::vrml {
namespace {

struct Parsed {
    ParsedFile file;
    Diagnostics diagnostics;
    bool ok = false;
};

Parsed parse(const std::string& body)
{
    const std::string text = "#VRML V2.0 utf8\n" + body;
    auto input = Input::fromText(text);
    Parsed p;
    p.ok = parseVrml(*input, "test.wrl", ParseOptions{}, p.file, p.diagnostics);
    return p;
}

// One row per field type: a node, the field, and what its value must hold.
struct FieldCase {
    const char* name;
    const char* text;
    const char* field;
    FieldType type;
    std::vector<float> floats = {};
    std::vector<std::int32_t> ints = {};
    std::vector<std::string> strings = {};
    std::vector<double> times = {};
    int nodes = -1;  // expected node count for SFNode/MFNode; -1: not checked
    bool boolean = false;
};

class FieldValueTest : public ::testing::TestWithParam<FieldCase> {};

TEST_P(FieldValueTest, ParsesIntoTheTypedValue)
{
    const FieldCase& c = GetParam();
    const Parsed p = parse(c.text);
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    ASSERT_EQ(p.file.roots.size(), 1u);
    const Field* f = p.file.roots[0]->find(c.field);
    ASSERT_NE(f, nullptr) << c.field;
    EXPECT_EQ(f->value.type, c.type);
    EXPECT_EQ(f->value.floats, c.floats);
    EXPECT_EQ(f->value.ints, c.ints);
    EXPECT_EQ(f->value.strings, c.strings);
    EXPECT_EQ(f->value.times, c.times);
    if (c.nodes >= 0) {
        EXPECT_EQ(int(f->value.nodes.size()), c.nodes);
    }
    if (c.type == FieldType::SFBool) {
        EXPECT_EQ(f->value.boolean, c.boolean);
    }
    EXPECT_TRUE(p.diagnostics.empty()) << describe(p.diagnostics);
}

const FieldCase kFieldCases[] = {
    {"SFBool", "Cylinder { side FALSE top TRUE }", "side", FieldType::SFBool, {}, {}, {}, {}, -1, false},
    {"SFBoolTrue", "Cylinder { top TRUE }", "top", FieldType::SFBool, {}, {}, {}, {}, -1, true},
    {"SFColor", "Material { diffuseColor 1 0.5 0 }", "diffuseColor", FieldType::SFColor, {1, 0.5f, 0}},
    {"SFFloat", "Material { shininess .3 }", "shininess", FieldType::SFFloat, {0.3f}},
    {"SFFloatFromInteger", "Sphere { radius 2 }", "radius", FieldType::SFFloat, {2.0f}},
    {"SFImage",
     "PixelTexture { image 2 1 3 0xFF0000 0x00FF00 }",
     "image",
     FieldType::SFImage,
     {},
     {2, 1, 3, 0xFF0000, 0x00FF00}},
    {"SFInt32", "Switch { whichChoice -1 }", "whichChoice", FieldType::SFInt32, {}, {-1}},
    {"SFNode", "Shape { geometry Box { } }", "geometry", FieldType::SFNode, {}, {}, {}, {}, 1},
    {"SFNodeNull", "Shape { geometry NULL }", "geometry", FieldType::SFNode, {}, {}, {}, {}, 0},
    {"SFRotation", "Transform { rotation 0 1 0 3.14159 }", "rotation", FieldType::SFRotation, {0, 1, 0, 3.14159f}},
    {"SFString",
     "WorldInfo { title \"Kungen \\\"face\\\"\" }",
     "title",
     FieldType::SFString,
     {},
     {},
     {"Kungen \"face\""}},
    {"SFTime", "TimeSensor { cycleInterval 2.5 }", "cycleInterval", FieldType::SFTime, {}, {}, {}, {2.5}},
    {"SFVec2f", "TextureTransform { scale 2 3 }", "scale", FieldType::SFVec2f, {2, 3}},
    {"SFVec3f", "Transform { translation 1,2,3 }", "translation", FieldType::SFVec3f, {1, 2, 3}},
    {"MFColor", "Color { color [ 1 0 0, 0 1 0 ] }", "color", FieldType::MFColor, {1, 0, 0, 0, 1, 0}},
    {"MFColorWithoutBrackets", "Color { color 1 0 0 }", "color", FieldType::MFColor, {1, 0, 0}},
    {"MFFloat", "LOD { range [ 1 2.5 ] }", "range", FieldType::MFFloat, {1, 2.5f}},
    {"MFInt32",
     "IndexedFaceSet { coordIndex [ 0 1 2 -1, 3 4 5 ] }",
     "coordIndex",
     FieldType::MFInt32,
     {},
     {0, 1, 2, -1, 3, 4, 5}},
    {"MFInt32WithoutBrackets", "IndexedFaceSet { coordIndex 5 }", "coordIndex", FieldType::MFInt32, {}, {5}},
    {"MFInt32Empty", "IndexedFaceSet { coordIndex [ ] }", "coordIndex", FieldType::MFInt32},
    {"MFNode", "Group { children [ Shape { } Group { } ] }", "children", FieldType::MFNode, {}, {}, {}, {}, 2},
    {"MFNodeWithoutBrackets", "Group { children Shape { } }", "children", FieldType::MFNode, {}, {}, {}, {}, 1},
    {"MFRotation",
     "OrientationInterpolator { keyValue [ 0 1 0 0, 1 0 0 1.5 ] }",
     "keyValue",
     FieldType::MFRotation,
     {0, 1, 0, 0, 1, 0, 0, 1.5f}},
    {"MFString", "Inline { url [ \"a.wrl\" \"b.wrl\" ] }", "url", FieldType::MFString, {}, {}, {"a.wrl", "b.wrl"}},
    {"MFStringWithoutBrackets", "Inline { url \"a.wrl\" }", "url", FieldType::MFString, {}, {}, {"a.wrl"}},
    {"MFTime", "Script { field MFTime t [ 1 2.25 ] }", "t", FieldType::MFTime, {}, {}, {}, {1, 2.25}},
    {"MFVec2f", "TextureCoordinate { point [ 0 0, 1 0.5 ] }", "point", FieldType::MFVec2f, {0, 0, 1, 0.5f}},
    {"MFVec3f", "Coordinate { point [ 0 0 0, 1 1 1, ] }", "point", FieldType::MFVec3f, {0, 0, 0, 1, 1, 1}},
    {"MFVec3fExponents",
     "Coordinate { point [ 6.13594e-005 -1E2 +.5 ] }",
     "point",
     FieldType::MFVec3f,
     {6.13594e-005f, -100.0f, 0.5f}},
    {"ScriptField",
     "Script { field SFVec3f offset 0 1 0 eventIn SFTime tick eventOut SFBool done }",
     "offset",
     FieldType::SFVec3f,
     {0, 1, 0}},
};

INSTANTIATE_TEST_SUITE_P(Parser, FieldValueTest, ::testing::ValuesIn(kFieldCases),
                         [](const auto& info) { return std::string(info.param.name); });

// One row per error: the text, where the error must be reported and what it must say.
struct ErrorCase {
    const char* name;
    const char* text;  // after the header line, so line 2 is the first line of `text`
    int line;
    int column;
    const char* message;
};

class ParseErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ParseErrorTest, ReportsWhereAndWhat)
{
    const ErrorCase& c = GetParam();
    const Parsed p = parse(c.text);
    ASSERT_FALSE(p.ok);
    ASSERT_FALSE(p.diagnostics.empty());
    const Diagnostic& d = p.diagnostics.back();
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.pos.line, c.line) << d.format();
    EXPECT_EQ(d.pos.column, c.column) << d.format();
    EXPECT_EQ(d.message, c.message) << d.format();
}

const ErrorCase kErrorCases[] = {
    {"MissingBrace", "Transform children [ ]", 2, 11,
     "expected '{' after the node type 'Transform' but found 'children'"},
    {"ShortVector", "Transform { translation 1 2 }", 2, 29,
     "expected SFVec3f (3 numbers) for 'translation' but found '}'"},
    {"StringForFloat", "Material { shininess \"high\" }", 2, 22, "expected SFFloat for 'shininess' but found a string"},
    {"FloatInIndex", "IndexedFaceSet { coordIndex [ 0 1.5 ] }", 2, 33,
     "expected an integer or ']' for 'coordIndex' but found '1.5'"},
    {"BadBool", "Cylinder { side True }", 2, 17, "expected TRUE or FALSE for 'side' but found 'True'"},
    {"UndefinedUse", "Group { children USE Nowhere }", 2, 22, "USE 'Nowhere' names no node defined before it with DEF"},
    {"UnclosedList", "Coordinate { point [ 0 0 0\n", 3, 1,
     "expected MFVec3f (3 numbers) or ']' for 'point' but found the end of the file"},
    {"EventOutWithValue", "TimeSensor { isActive TRUE }", 2, 14,
     "'isActive' of TimeSensor is an eventOut and takes no value"},
    {"IsOutsideProto", "Transform { translation IS t }", 2, 13, "IS is only allowed inside a PROTO body"},
    {"WrongIsType", "PROTO P [ field SFFloat s 1 ] { Transform { translation IS s } }", 2, 60,
     "'translation' of Transform is SFVec3f but 's' is SFFloat"},
    {"BadRoute", "ROUTE a TO b", 2, 7, "expected 'node.eventOut' after ROUTE but found 'a'"},
    {"DefInsideItself", "DEF G Group { children [ USE G ] }", 2, 30,
     "USE 'G' is inside the node DEF G it names; a node cannot contain itself"},
    {"HugeImage", "PixelTexture { image 5000 4000 3 }", 2, 22,
     "SFImage 'image' (5000 x 4000 pixels) is larger than 16 megapixels; the file is refused"},
    {"StrayNumber", "42", 2, 1, "expected a node, PROTO or ROUTE but found the number 42"},
    {"BadFieldType", "PROTO P [ field SFVector v 0 ] { Group { } }", 2, 17, "'SFVector' is not a VRML97 field type"},
};

INSTANTIATE_TEST_SUITE_P(Parser, ParseErrorTest, ::testing::ValuesIn(kErrorCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Parser, UseSharesTheDefinedNode)
{
    const Parsed p = parse("DEF Eye Shape { geometry Sphere { } }\nTransform { children USE Eye }");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    ASSERT_EQ(p.file.roots.size(), 2u);
    EXPECT_EQ(p.file.roots[0]->defName, "Eye");
    EXPECT_EQ(p.file.roots[1]->getNodes("children").at(0).get(), p.file.roots[0].get());
}

TEST(Parser, DefIsBoundOnlyAfterItsNodeSoItCannotContainItself)
{
    const Parsed p = parse("DEF G Group { children [ USE G ] }");
    EXPECT_FALSE(p.ok);
}

TEST(Parser, ProtoInstancesExpandWithGivenAndDefaultValues)
{
    const Parsed p = parse(
        "PROTO Eye [ field SFVec3f at 1 2 3 field SFFloat r 0.5 ] {\n"
        "  Transform { translation IS at children Shape { geometry Sphere { radius IS r } } }\n"
        "}\n"
        "DEF Left Eye { r 0.25 }\n"
        "Eye { at -1 0 0 }\n");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    ASSERT_EQ(p.file.roots.size(), 2u);
    const Node& left = *p.file.roots[0];
    EXPECT_EQ(left.type, "Transform");
    EXPECT_EQ(left.defName, "Left");
    EXPECT_EQ(*left.getFloats("translation"), (std::vector<float>{1, 2, 3}));
    const NodePtr sphere = left.getNodes("children").at(0)->getNode("geometry");
    EXPECT_EQ(sphere->getFloat("radius", 0), 0.25f);
    const Node& right = *p.file.roots[1];
    EXPECT_EQ(*right.getFloats("translation"), (std::vector<float>{-1, 0, 0}));
    EXPECT_EQ(right.getNodes("children").at(0)->getNode("geometry")->getFloat("radius", 0), 0.5f);
    // Each instance has its own copy of the body.
    EXPECT_NE(left.getNodes("children").at(0).get(), right.getNodes("children").at(0).get());
}

TEST(Parser, ExternProtoInstancesAreSkippedWithOneWarning)
{
    const Parsed p = parse(
        "EXTERNPROTO Head [ field SFFloat size ] [ \"lib.wrl#Head\" ]\n"
        "Head { size 2 } Head { } Group { }");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    EXPECT_EQ(p.file.roots.size(), 1u);
    ASSERT_EQ(p.diagnostics.size(), 1u);
    EXPECT_EQ(p.diagnostics[0].severity, Severity::Warning);
    EXPECT_NE(p.diagnostics[0].message.find("EXTERNPROTO Head"), std::string::npos);
}

TEST(Parser, UnknownNodesAndFieldsAreSkippedWithoutLosingSync)
{
    const Parsed p = parse(
        "Group { children [\n"
        "  HAnimHumanoid { name \"x\" joints [ Joint { c [ 1 2 { } ] } ] skin USE Nothing }\n"
        "  Transform { bogus [ 1 2 3 ] other Box { } more 1 2 3 translation 0 1 0 }\n"
        "] }\n");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    const auto& children = p.file.roots.at(0)->getNodes("children");
    ASSERT_EQ(children.size(), 1u);
    EXPECT_EQ(*children[0]->getFloats("translation"), (std::vector<float>{0, 1, 0}));
    ASSERT_EQ(p.diagnostics.size(), 4u) << describe(p.diagnostics);
    EXPECT_EQ(p.diagnostics[0].message, "unknown node type 'HAnimHumanoid'; skipped");
    EXPECT_EQ(p.diagnostics[0].pos.line, 3);
    EXPECT_EQ(p.diagnostics[1].message, "'bogus' is not a field of Transform; its value is skipped");
}

TEST(Parser, RoutesScriptsAndSensorsAreKept)
{
    const Parsed p = parse(
        "DEF Clock TimeSensor { loop TRUE cycleInterval 4 }\n"
        "DEF Mover PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 0, 1 0 0 ] }\n"
        "DEF S Script { url \"javascript: function t(v) { }\" field SFNode target NULL "
        "eventIn SFFloat t }\n"
        "ROUTE Clock.fraction_changed TO Mover.set_fraction\n"
        "Viewpoint { position 0 0 10 description \"front\" } NavigationInfo { type [ \"EXAMINE\" ] }\n"
        "Background { skyColor [ 0 0 0.2 ] } DirectionalLight { direction 0 0 -1 }\n"
        "WorldInfo { info [ \"a\" ] } Sound { source AudioClip { url \"x.wav\" } }\n");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
    EXPECT_EQ(p.file.roots.size(), 9u);
    ASSERT_EQ(p.file.routes.size(), 1u);
    EXPECT_EQ(p.file.routes[0].fromNode, "Clock");
    EXPECT_EQ(p.file.routes[0].toField, "set_fraction");
    EXPECT_TRUE(p.diagnostics.empty()) << describe(p.diagnostics);
}

TEST(Parser, LastValueOfARepeatedFieldWins)
{
    const Parsed p = parse("Transform { translation 1 1 1 translation 2 2 2 }");
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(*p.file.roots[0]->getFloats("translation"), (std::vector<float>{2, 2, 2}));
}

TEST(Parser, ExposedFieldEventNamesResolve)
{
    const Parsed p = parse("PROTO P [ eventIn SFVec3f move ] { Transform { set_translation IS move } } P { }");
    ASSERT_TRUE(p.ok) << describe(p.diagnostics);
}

TEST(Parser, HeaderChecks)
{
    struct Row {
        const char* text;
        const char* start;
    };
    for (const Row& r :
         {Row{"#VRML V1.0 ascii\nSeparator { }", "this is a VRML 1.0 file"},
          Row{"<?xml version=\"1.0\"?>\n<X3D/>", "this is an X3D file"}, Row{"#X3D V3.0 utf8\n", "this is an X3D file"},
          Row{"", "the file is empty"}, Row{"Transform { }", "not a VRML97 file"}}) {
        auto input = Input::fromText(r.text);
        ParsedFile file;
        Diagnostics d;
        EXPECT_FALSE(parseVrml(*input, "x.wrl", ParseOptions{}, file, d)) << r.text;
        ASSERT_EQ(d.size(), 1u);
        EXPECT_EQ(d[0].message.rfind(r.start, 0), 0u) << d[0].message;
        EXPECT_EQ(d[0].pos.line, 1);
    }
    const std::string bom = "\xEF\xBB\xBF#VRML V2.0 utf8\nGroup { }";
    auto input = Input::fromText(bom);
    ParsedFile file;
    Diagnostics d;
    EXPECT_TRUE(parseVrml(*input, "x.wrl", ParseOptions{}, file, d)) << describe(d);
    EXPECT_EQ(file.roots.size(), 1u);
}

TEST(Parser, NestingDepthIsLimited)
{
    std::string text;
    for (int i = 0; i < 40; ++i)
        text += "Group { children [ ";
    for (int i = 0; i < 40; ++i)
        text += "] } ";
    text = "#VRML V2.0 utf8\n" + text;
    auto input = Input::fromText(text);
    ParsedFile file;
    Diagnostics d;
    ParseOptions options;
    options.maxNodeDepth = 30;
    EXPECT_FALSE(parseVrml(*input, "x.wrl", options, file, d));
    ASSERT_FALSE(d.empty());
    EXPECT_NE(d.back().message.find("nested more than 30 levels"), std::string::npos) << d.back().message;
    options.maxNodeDepth = 50;
    auto again = Input::fromText(text);
    Diagnostics d2;
    ParsedFile file2;
    EXPECT_TRUE(parseVrml(*again, "x.wrl", options, file2, d2));
}

}  // namespace
}  // namespace fdp::vrml
