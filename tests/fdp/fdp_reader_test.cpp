// The .fdp reader: the thesis' Appendix B example as printed, the number rules (s.v is two integers), the
// undefined sentinel, the old position-only form, and one row per kind of damaged line.

#include "fdp/fdp_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fdp {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(FDP_TEST_DATA_DIR) / "fdp";
constexpr const char* kHeader = "1.0 test 0 0 0 0 0 0\n";

int count(const ReadResult& r, FdpDiagnostic::Severity severity)
{
    return static_cast<int>(std::count_if(r.diagnostics.begin(), r.diagnostics.end(),
                                          [&](const FdpDiagnostic& d) { return d.severity == severity; }));
}

std::string allMessages(const ReadResult& r)
{
    std::string out;
    for (const FdpDiagnostic& d : r.diagnostics)
        out += d.format() + '\n';
    return out;
}

struct PointRow {
    FeaturePointId id;
    Position position;
    int surface;
    int vertex;
};

TEST(FdpReader, ReadsTheAppendixBExample)
{
    const std::string path = (kData / "appendix-b.fdp").string();
    const ReadResult r = readFdpFile(path);
    ASSERT_TRUE(r.loaded) << allMessages(r);
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    EXPECT_TRUE(r.dropped.empty());
    EXPECT_FALSE(r.file.oldFormat);
    EXPECT_EQ(r.file.version, "1.0");
    EXPECT_EQ(r.file.headerRest, "C:\\My Documents\\test face\\Kungen 0 0 0 0 0 0");
    ASSERT_EQ(r.file.comments.size(), 1u);
    EXPECT_EQ(r.file.comments[0], "# FDP file, created by visage|life software.");

    const PointRow rows[] = {
        {{2, 1}, {-0.465706f, 1.11888f, 0.766281f}, 0, 21},   {{2, 9}, {-0.0769459f, 0.9872f, 1.11523f}, 0, 35},
        {{3, 1}, {0.349297f, 1.9445f, 0.975959f}, 5, 41},     {{4, 2}, {-0.0953243f, 1.9651f, 1.11924f}, 3, 77},
        {{6, 1}, {-0.0151413f, 0.976439f, 0.959201f}, 7, 1},  {{8, 2}, {6.13594e-005f, 0.8769f, 1.1281f}, 2, 356},
        {{8, 10}, {0.0428235f, 1.1128f, 1.21202f}, 2, 365},   {{9, 13}, {0.127852f, 1.5859f, 1.11105f}, 4, 2},
        {{11, 5}, {-0.000486522f, 3.48f, -0.216998f}, 2, 56},
    };
    ASSERT_EQ(r.file.points.size(), std::size(rows));
    for (std::size_t i = 0; i < std::size(rows); ++i) {
        const FeaturePoint& p = r.file.points[i];
        const std::string name = formatFeaturePointId(rows[i].id);
        EXPECT_EQ(p.id(), rows[i].id) << name;
        EXPECT_EQ(p.position, rows[i].position) << name;
        EXPECT_EQ(p.surface, rows[i].surface) << name;
        EXPECT_EQ(p.vertex, rows[i].vertex) << name;
    }
    EXPECT_EQ(r.file.find({8, 1}), nullptr);
    ASSERT_NE(r.file.find({8, 10}), nullptr);

    const std::vector<LipVertex> upper = {
        {{-0.34525f, 1.22543f, 0.005673f}, 0, 5, true},
        {{2.97853f, 1.357345f, 4.237454f}, 0, 10, true},
        {{0.320513f, 0.652401f, 1.027583f}, 0, 54, true},
    };
    const std::vector<LipVertex> lower = {
        {{0.127852f, 0.363243f, 1.002432f}, 0, 45, true},
        {{1.201263f, 1.353637f, 0.997612f}, 0, 46, true},
        {{0.367441f, 0.534275f, 0.059986f}, 0, 50, true},
        {{2.134992f, 1.998476f, 2.001024f}, 0, 57, true},
    };
    EXPECT_EQ(r.file.upperLip, upper);
    EXPECT_EQ(r.file.lowerLip, lower);
}

TEST(FdpReader, SurfaceVertexIsTwoIntegers)
{
    const ReadResult r = readFdp(std::string(kHeader) +
                                     "2.1 0 0 0 0.5\n"
                                     "2.2 0 0 0 0.50\n"
                                     "2.3 0 0 0 0.050\n"
                                     "2.4 0 0 0 12.0\n"
                                     "8.1 0 0 0 1.1\n"
                                     "8.10 0 0 0 1.10\n",
                                 "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    struct Row {
        FeaturePointId id;
        int surface;
        int vertex;
    };
    for (const Row& row : {Row{{2, 1}, 0, 5}, Row{{2, 2}, 0, 50}, Row{{2, 3}, 0, 50}, Row{{2, 4}, 12, 0},
                           Row{{8, 1}, 1, 1}, Row{{8, 10}, 1, 10}}) {
        const FeaturePoint* p = r.file.find(row.id);
        ASSERT_NE(p, nullptr) << formatFeaturePointId(row.id);
        EXPECT_EQ(p->surface, row.surface) << formatFeaturePointId(row.id);
        EXPECT_EQ(p->vertex, row.vertex) << formatFeaturePointId(row.id);
    }
}

TEST(FdpReader, AcceptsNumberForms)
{
    const ReadResult r =
        readFdp(std::string(kHeader) + "2.1 6.13594e-005 +1.5 -.25 0.1\n2.2\t1\t2.\t3E2\t0.2\r\n", "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    ASSERT_EQ(r.file.points.size(), 2u);
    EXPECT_EQ(r.file.points[0].position, (Position{6.13594e-5f, 1.5f, -0.25f}));
    EXPECT_EQ(r.file.points[1].position, (Position{1.0f, 2.0f, 300.0f}));
}

TEST(FdpReader, HeaderWithoutTrailingFieldsAndOtherVersion)
{
    ReadResult r = readFdp("1.0\n2.1 0 0 0 0.1\n", "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    EXPECT_EQ(r.file.headerRest, "");
    r = readFdp("2.0 name 0 0 0 0 0 0\n2.1 0 0 0 0.1\n", "t.fdp");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].severity, FdpDiagnostic::Severity::Warning);
    EXPECT_EQ(r.file.version, "2.0");
    EXPECT_EQ(r.file.points.size(), 1u);
}

TEST(FdpReader, MissingHeaderKeepsThePoints)
{
    const ReadResult r = readFdp("# no header\n2.1 1.0 2.0 3.0 0.1\n2.2 1.0 2.0 3.0 0.2\n", "t.fdp");
    EXPECT_TRUE(r.loaded);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].line, 2);
    EXPECT_EQ(r.file.points.size(), 2u);
}

TEST(FdpReader, EmptyTextIsNotLoaded)
{
    for (const char* text : {"", "\n\n", "# only a comment\n"}) {
        const ReadResult r = readFdp(text, "t.fdp");
        EXPECT_FALSE(r.loaded) << text;
        EXPECT_TRUE(r.hasErrors()) << text;
    }
}

TEST(FdpReader, MissingFileIsNotLoaded)
{
    const ReadResult r = readFdpFile((kData / "no-such-file.fdp").string());
    EXPECT_FALSE(r.loaded);
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_NE(r.diagnostics[0].message.find("cannot read"), std::string::npos);
}

TEST(FdpReader, UndefinedSentinelLeavesThePointOut)
{
    const ReadResult r = readFdp(std::string(kHeader) +
                                     "2.1 -10000 -10000 -10000 0.1\n"
                                     "2.2 -10000 -10000 5 0.2\n"
                                     "2.3 -1e5 -99999.5 -10000.0\n",
                                 "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    EXPECT_TRUE(r.dropped.empty());
    EXPECT_EQ(r.file.find({2, 1}), nullptr);
    EXPECT_NE(r.file.find({2, 2}), nullptr);
    EXPECT_EQ(r.file.find({2, 3}), nullptr);
    EXPECT_FALSE(r.file.oldFormat);
}

TEST(FdpReader, OldPositionOnlyFormIsKeptWithOneWarning)
{
    const ReadResult r = readFdp(std::string(kHeader) + "2.1 1.5 2.5 3.5\n2.2 1 2 3\n8.3 0.1 0.2 0.3 0.7\n", "t.fdp");
    EXPECT_TRUE(r.file.oldFormat);
    EXPECT_EQ(count(r, FdpDiagnostic::Severity::Warning), 1) << allMessages(r);
    EXPECT_EQ(count(r, FdpDiagnostic::Severity::Error), 0);
    EXPECT_EQ(r.diagnostics[0].line, 2);
    ASSERT_EQ(r.file.points.size(), 3u);
    EXPECT_TRUE(r.file.points[0].positionOnly());
    EXPECT_EQ(r.file.points[0].surface, -1);
    EXPECT_EQ(r.file.points[0].position, (Position{1.5f, 2.5f, 3.5f}));
    EXPECT_FALSE(r.file.points[2].positionOnly());
}

TEST(FdpReader, NegativeSurfaceIsPositionOnly)
{
    const ReadResult r = readFdp(std::string(kHeader) + "2.1 1.0 2.0 3.0 -1.0\n", "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    ASSERT_EQ(r.file.points.size(), 1u);
    EXPECT_TRUE(r.file.points[0].positionOnly());
    EXPECT_FALSE(r.file.oldFormat);
}

TEST(FdpReader, OldLipFormWithoutPosition)
{
    const ReadResult r = readFdp(std::string(kHeader) + "NUL 2\nUL 0.5\nUL 1.50\nNLL 1\nLL 2.7\n", "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    const std::vector<LipVertex> upper = {{{}, 0, 5, false}, {{}, 1, 50, false}};
    const std::vector<LipVertex> lower = {{{}, 2, 7, false}};
    EXPECT_EQ(r.file.upperLip, upper);
    EXPECT_EQ(r.file.lowerLip, lower);
}

TEST(FdpReader, DuplicateIdLastWins)
{
    const ReadResult r =
        readFdp(std::string(kHeader) + "2.1 1.0 1.0 1.0 0.1\n2.2 0 0 0 0.2\n2.1 2.0 2.0 2.0 0.3\n", "t.fdp");
    ASSERT_EQ(r.diagnostics.size(), 1u);
    EXPECT_EQ(r.diagnostics[0].severity, FdpDiagnostic::Severity::Warning);
    EXPECT_EQ(r.diagnostics[0].line, 4);
    EXPECT_NE(r.diagnostics[0].message.find("line 2"), std::string::npos) << r.diagnostics[0].message;
    ASSERT_EQ(r.file.points.size(), 2u);
    EXPECT_EQ(r.file.find({2, 1})->vertex, 3);
    EXPECT_EQ(r.file.find({2, 1})->position.x, 2.0f);
}

TEST(FdpReader, Group12IsKept)
{
    const ReadResult r = readFdp(std::string(kHeader) + "12.1 1.0 2.0 3.0 0.1\n12.47 1.0 2.0 3.0 0.2\n", "t.fdp");
    EXPECT_TRUE(r.diagnostics.empty()) << allMessages(r);
    EXPECT_EQ(r.file.points.size(), 2u);
}

TEST(FdpReader, DiagnosticFormat)
{
    const FdpDiagnostic d{FdpDiagnostic::Severity::Error, "a.fdp", 3, 7, "expected x"};
    EXPECT_EQ(d.format(), "a.fdp:3:7: error: expected x");
    const FdpDiagnostic w{FdpDiagnostic::Severity::Warning, "", 0, 0, "m"};
    EXPECT_EQ(w.format(), "<input>: warning: m");
}

// One row per kind of damage. Every text has the header on line 1, the good point 2.1 on line 2, the bad line
// on line 3 and the good point 2.2 on line 4; both good points must survive.
struct DamageRow {
    const char* name;
    const char* badLine;
    FdpDiagnostic::Severity severity;
    int line;
    int column;
    const char* message;  // a part of the message
    bool dropped;         // the bad line is in ReadResult::dropped
    int upper;            // UL entries kept
};

constexpr auto E = FdpDiagnostic::Severity::Error;
constexpr auto W = FdpDiagnostic::Severity::Warning;

const DamageRow kDamageRows[] = {
    {"missing z", "    8.1 0.5 0.25", E, 3, 17, "expected the z coordinate", true, 0},
    {"missing y and z", "8.1 0.5", E, 3, 8, "expected the y coordinate", true, 0},
    {"bad id", "    8.x 0.5 0.25 1.0 0.1", E, 3, 5, "expected a feature point id", true, 0},
    {"text in a number", "8.1 0.5 0.2a5 1.0 0.1", E, 3, 9, "number for the y coordinate, found '0.2a5'", true, 0},
    {"comma decimal", "8.1 0,5 0.25 1.0 0.1", E, 3, 5, "number for the x coordinate", true, 0},
    {"float surface.vertex", "8.1 0.5 0.25 1.0 0.1e2", E, 3, 18, "expected <surface>.<vertex>", true, 0},
    {"vertex without surface", "8.1 0.5 0.25 1.0 21", E, 3, 18, "expected <surface>.<vertex>", true, 0},
    {"extra field", "8.1 0.5 0.25 1.0 0.1 7", E, 3, 22, "unexpected '7'", true, 0},
    {"overflow", "8.1 1e39 0.25 1.0 0.1", E, 3, 5, "out of range", true, 0},
    {"nan", "8.1 nan 0.25 1.0 0.1", E, 3, 5, "not a finite number", true, 0},
    {"unknown group", "13.1 0.5 0.25 1.0 0.1", W, 3, 1, "unknown feature point 13.1", true, 0},
    {"unknown index", "  2.15 0.5 0.25 1.0 0.1", W, 3, 3, "unknown feature point 2.15", true, 0},
    {"unknown keyword", "XUL 3", E, 3, 1, "unknown keyword 'XUL'", true, 0},
    {"lip line before NUL", "UL 0.1 0.2 0.3 0.5", E, 3, 1, "UL before NUL", true, 0},
    {"lower lip line before NLL", "LL 0.1 0.2 0.3 0.5", E, 3, 1, "LL before NLL", true, 0},
    {"count is not a number", "NUL three", E, 3, 5, "number of vertices after NUL", true, 0},
    {"count mismatch", "NUL  2\nUL  0.1 0.2 0.3 0.5", W, 3, 6, "NUL says 2 but 1 UL lines", false, 1},
    {"lip line missing s.v", "NUL 0\nUL 0.1 0.2 0.3", E, 4, 15, "after the z coordinate", true, 0},
    {"trailing comment", "8.1 0.5 0.25 1.0 0.1 # lip", W, 3, 22, "text after '#'", false, 0},
};

TEST(FdpReader, DamagedLinesAreDroppedAndTheRestIsRead)
{
    for (const DamageRow& row : kDamageRows) {
        SCOPED_TRACE(row.name);
        const std::string text =
            std::string(kHeader) + "2.1 1.0 2.0 3.0 0.1\n" + row.badLine + "\n2.2 4.0 5.0 6.0 0.2\n";
        const ReadResult r = readFdp(text, "bad.fdp");
        EXPECT_TRUE(r.loaded);
        ASSERT_EQ(r.diagnostics.size(), 1u) << allMessages(r);
        const FdpDiagnostic& d = r.diagnostics[0];
        EXPECT_EQ(d.severity, row.severity) << d.format();
        EXPECT_EQ(d.file, "bad.fdp");
        EXPECT_EQ(d.line, row.line) << d.format();
        EXPECT_EQ(d.column, row.column) << d.format();
        EXPECT_NE(d.message.find(row.message), std::string::npos) << d.format();
        if (row.dropped) {
            ASSERT_EQ(r.dropped.size(), 1u);
            EXPECT_EQ(r.dropped[0].line, row.line);
        } else {
            EXPECT_TRUE(r.dropped.empty());
        }
        ASSERT_NE(r.file.find({2, 1}), nullptr);
        ASSERT_NE(r.file.find({2, 2}), nullptr);
        EXPECT_EQ(r.file.find({2, 2})->position, (Position{4.0f, 5.0f, 6.0f}));
        EXPECT_EQ(static_cast<int>(r.file.upperLip.size()), row.upper);
    }
}

TEST(FdpReader, CountMismatchWhenMoreLinesFollow)
{
    const ReadResult r =
        readFdp(std::string(kHeader) + "NUL 1\nUL 0.1 0.2 0.3 0.5\nUL 0.1 0.2 0.3 0.6\nNLL 0\n", "t.fdp");
    ASSERT_EQ(r.diagnostics.size(), 1u) << allMessages(r);
    EXPECT_EQ(r.diagnostics[0].severity, FdpDiagnostic::Severity::Warning);
    EXPECT_EQ(r.diagnostics[0].line, 2);
    EXPECT_EQ(r.file.upperLip.size(), 2u);
    EXPECT_TRUE(r.file.lowerLip.empty());
}

}  // namespace
}  // namespace fdp
