// Surface records: "# surface <index> <vertexCount> <name>" comment lines in the .fdp file.

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fdp {
namespace {

using Record = FdpFile::SurfaceRecord;

TEST(SurfaceRecords, WrittenAfterTheSignatureAndReadBackNotAsComments)
{
    FdpFile file;
    file.headerRest = "face 0 0 0 0 0 0";
    file.comments = {"# made by hand"};
    file.surfaces = {{0, 1200, "Skin"}, {1, 80, "Left Eye"}, {2, 0, ""}};
    file.points.push_back({8, 3, {1.0f, 2.0f, 3.0f}, 0, 7});
    const std::string text = writeFdp(file);
    EXPECT_EQ(text,
              "# FDP file, created by fdpedit.\n"
              "# surface 0 1200 Skin\n"
              "# surface 1 80 Left Eye\n"
              "# surface 2 0\n"
              "# made by hand\n"
              "1.0 face 0 0 0 0 0 0\n"
              "    8.3 1.0 2.0 3.0 0.7\n");
    const ReadResult back = readFdp(text, "f.fdp");
    EXPECT_TRUE(back.diagnostics.empty());
    EXPECT_EQ(back.file.surfaces, file.surfaces);
    EXPECT_EQ(back.file.comments.back(), "# made by hand");  // after the signature, which the writer replaces
    EXPECT_EQ(writeFdp(back.file), text);
}

TEST(SurfaceRecords, MalformedRecordsStayComments)
{
    const std::vector<std::string> notRecords = {
        "# surface",           "# surface 0",       "# surface x 3 Skin",  "# surface 0 -3 Skin",
        "# surface 0 3x Skin", "#surface 0 3 Skin", "# surfaces 0 3 Skin",
    };
    for (const std::string& line : notRecords) {
        const ReadResult r = readFdp(line + "\n1.0 f 0 0 0 0 0 0\n", "f.fdp");
        EXPECT_TRUE(r.file.surfaces.empty()) << line;
        ASSERT_EQ(r.file.comments.size(), 1u) << line;
        EXPECT_EQ(r.file.comments[0], line);
    }
}

TEST(SurfaceRecords, FilesWithoutRecordsHaveNone)
{
    const ReadResult r = readFdp("# FDP file\n1.0 f 0 0 0 0 0 0\n 2.1 0.0 1.0 2.0 0.5\n", "f.fdp");
    EXPECT_TRUE(r.file.surfaces.empty());
}

TEST(SurfaceRecords, StaleRecordsAmongCommentsAreNotWrittenTwice)
{
    FdpFile file;
    file.comments = {"# surface 0 4 Old", "# keep me"};
    file.surfaces = {{0, 5, "New"}};
    const std::string text = writeFdp(file);
    EXPECT_EQ(text.find("Old"), std::string::npos) << text;
    EXPECT_NE(text.find("# surface 0 5 New\n# keep me\n"), std::string::npos) << text;
}

TEST(SurfaceRecords, FilledFromTheModelGeometry)
{
    const std::vector<glm::vec3> skin(3), eye(2);
    const ModelGeometry model = {{"Skin", skin}, {"eye\nball  ", eye}, {"", {}}};
    const std::vector<Record> records = surfaceRecords(model);
    EXPECT_EQ(records, (std::vector<Record>{{0, 3, "Skin"}, {1, 2, "eye ball"}, {2, 0, ""}}));
    FdpFile file;
    file.surfaces = records;
    EXPECT_EQ(readFdp(writeFdp(file), "f").file.surfaces, records);
}

}  // namespace
}  // namespace fdp
