// The .fdp writer: format, round trips (text and bit-exact floats) and the atomic save.
#include "fdp/fdp_file.h"

#include "../sys/temp_folder.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

namespace fdp {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(FDP_TEST_DATA_DIR) / "fdp";

std::string readText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

using testing_support::TempFolder;

FdpFile sampleFile()
{
    FdpFile f;
    f.headerRest = "face 0 0 0 0 0 0";
    f.points = {{8, 10, {0.5f, 1.0f, -2.0f}, 2, 365}, {2, 1, {1.0f, 2.0f, 3.0f}, 0, 21}};
    f.upperLip = {{{0.25f, 1.0f, 2.0f}, 0, 5, true}, {{3.0f, 4.0f, 5.0f}, 3, 50, true}};
    f.lowerLip = {{{1.5f, 2.5f, 3.5f}, 1, 7, true}};
    return f;
}

TEST(FdpWriter, WritesTheDocumentedFormat)
{
    const std::string expected =
        "# FDP file, created by fdpedit.\n"
        "1.0 face 0 0 0 0 0 0\n"
        "    2.1 1.0 2.0 3.0 0.21\n"
        "    8.10 0.5 1.0 -2.0 2.365\n"
        "NUL  2\n"
        "UL  0.25 1.0 2.0 0.5\n"
        "UL  3.0 4.0 5.0 3.50\n"
        "NLL  1\n"
        "LL  1.5 2.5 3.5 1.7\n";
    EXPECT_EQ(writeFdp(sampleFile()), expected);
}

TEST(FdpWriter, DefaultHeaderAndNoEmptyLipLists)
{
    FdpFile f;
    f.points = {{3, 5, {1.0f, 2.0f, 3.0f}, -1, -1}};
    EXPECT_EQ(writeFdp(f, "Kungen"),
              "# FDP file, created by fdpedit.\n"
              "1.0 Kungen 0 0 0 0 0 0\n"
              "    3.5 1.0 2.0 3.0\n");
}

TEST(FdpWriter, KeepsCommentsButNotOldSignatures)
{
    FdpFile f;
    f.comments = {"# FDP file, created by visage|life software.", "# checked by Anna", "no hash"};
    const std::string text = writeFdp(f);
    EXPECT_EQ(text, "# FDP file, created by fdpedit.\n# checked by Anna\n# no hash\n1.0 untitled 0 0 0 0 0 0\n");
    // Writing what was read does not pile up signatures.
    EXPECT_EQ(writeFdp(readFdp(text, "t.fdp").file), text);
}

struct FloatRow {
    float value;
    const char* text;
};

TEST(FdpWriter, CoordinatesAlwaysHaveADecimalPoint)
{
    const FloatRow rows[] = {
        {1.0f, "1.0"},
        {0.0f, "0.0"},
        {-0.0f, "-0.0"},
        {-3.0f, "-3.0"},
        {100.0f, "100.0"},
        {1e20f, "1.0e+20"},
        {1e-30f, "1.0e-30"},
        {0.5f, "0.5"},
        {6.13594e-05f, "6.13594e-05"},
        {std::numeric_limits<float>::denorm_min(), "1.0e-45"},
    };
    for (const FloatRow& row : rows) {
        FdpFile f;
        f.headerRest = "t";
        f.points = {{2, 1, {row.value, 0.0f, 0.0f}, 0, 1}};
        f.upperLip = {{{row.value, row.value, row.value}, 0, 1, true}};
        const std::string text = writeFdp(f);
        const std::string pointLine = std::string("    2.1 ") + row.text + " 0.0 0.0 0.1\n";
        const std::string lipLine = std::string("UL  ") + row.text + ' ' + row.text + ' ' + row.text + " 0.1\n";
        EXPECT_NE(text.find(pointLine), std::string::npos) << text;
        EXPECT_NE(text.find(lipLine), std::string::npos) << text;
    }
}

TEST(FdpWriter, EachLipVertexKeepsItsOwnSurface)
{
    FdpFile f;
    f.points = {{2, 1, {0.0f, 0.0f, 0.0f}, 9, 9}};
    f.upperLip = {{{0.0f, 0.0f, 0.0f}, 1, 2, true}, {{0.0f, 0.0f, 0.0f}, 4, 3, true}};
    const ReadResult r = readFdp(writeFdp(f), "t.fdp");
    EXPECT_EQ(r.file.upperLip, f.upperLip);
}

TEST(FdpWriter, UnchangedAppendixBRoundTrips)
{
    const ReadResult first = readFdpFile((kData / "appendix-b.fdp").string());
    ASSERT_TRUE(first.diagnostics.empty());
    const std::string text = writeFdp(first.file);
    const ReadResult second = readFdp(text, "again.fdp");
    EXPECT_TRUE(second.diagnostics.empty());
    EXPECT_EQ(second.file.version, first.file.version);
    EXPECT_EQ(second.file.headerRest, first.file.headerRest);
    EXPECT_EQ(second.file.points, first.file.points);
    EXPECT_EQ(second.file.upperLip, first.file.upperLip);
    EXPECT_EQ(second.file.lowerLip, first.file.lowerLip);
    EXPECT_NE(text.find("1.0 C:\\My Documents\\test face\\Kungen 0 0 0 0 0 0\n"), std::string::npos);
    // And the second write is byte-identical to the first.
    EXPECT_EQ(writeFdp(second.file), text);
}

TEST(FdpWriter, OldFormatRoundTripsPositionOnly)
{
    const ReadResult first = readFdp("1.0 t\n2.1 1 2 3\n2.2 4 5 6 0.7\n", "t.fdp");
    const ReadResult second = readFdp(writeFdp(first.file), "t.fdp");
    EXPECT_EQ(second.file.points, first.file.points);
    EXPECT_TRUE(second.file.oldFormat);
}

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(FdpWriter, FloatsRoundTripBitForBit)
{
    std::vector<float> values = {0.0f,
                                 -0.0f,
                                 1e-30f,
                                 -1e-30f,
                                 3e38f,
                                 -3e38f,
                                 std::numeric_limits<float>::max(),
                                 std::numeric_limits<float>::lowest(),
                                 std::numeric_limits<float>::min(),
                                 std::numeric_limits<float>::denorm_min(),
                                 -std::numeric_limits<float>::denorm_min(),
                                 std::bit_cast<float>(0x007fffffu),  // largest denormal
                                 std::bit_cast<float>(0x00012345u),
                                 1.0f,
                                 0.1f,
                                 1.0f / 3.0f,
                                 16777216.0f,
                                 16777217.0f,
                                 -9999.0f};
    std::mt19937 random(20240601u);
    std::uniform_int_distribution<std::uint32_t> anyBits;
    while (values.size() < 30000) {
        const float f = std::bit_cast<float>(anyBits(random));
        if (std::isfinite(f))
            values.push_back(f);
    }
    // Keep the triples away from the undefined sentinel (all three below -9999) by making y non-negative.
    FdpFile f;
    f.headerRest = "random";
    std::size_t next = 0;
    for (int group = 2; group <= 12 && next + 3 <= values.size(); ++group)
        for (int index = 1; index <= groupSize(group) && next + 3 <= values.size(); ++index, next += 3)
            f.points.push_back({group, index, {values[next], std::fabs(values[next + 1]), values[next + 2]}, 0, index});
    for (; next + 3 <= values.size(); next += 3) {
        auto& list = next % 2 ? f.upperLip : f.lowerLip;
        list.push_back({{values[next], values[next + 1], values[next + 2]},
                        static_cast<int>(next % 7),
                        static_cast<int>(next),
                        true});
    }
    const ReadResult r = readFdp(writeFdp(f), "random.fdp");
    ASSERT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().format();
    ASSERT_EQ(r.file.points.size(), f.points.size());
    for (std::size_t i = 0; i < f.points.size(); ++i) {
        EXPECT_EQ(bits(r.file.points[i].position.x), bits(f.points[i].position.x));
        EXPECT_EQ(bits(r.file.points[i].position.y), bits(f.points[i].position.y));
        EXPECT_EQ(bits(r.file.points[i].position.z), bits(f.points[i].position.z));
    }
    const auto sameLips = [](const std::vector<LipVertex>& a, const std::vector<LipVertex>& b) {
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(bits(a[i].position.x), bits(b[i].position.x));
            EXPECT_EQ(bits(a[i].position.y), bits(b[i].position.y));
            EXPECT_EQ(bits(a[i].position.z), bits(b[i].position.z));
            EXPECT_EQ(a[i].surface, b[i].surface);
            EXPECT_EQ(a[i].vertex, b[i].vertex);
        }
    };
    sameLips(r.file.upperLip, f.upperLip);
    sameLips(r.file.lowerLip, f.lowerLip);
    EXPECT_GT(f.upperLip.size(), 1000u);
}

TEST(FdpSave, WritesAndReplacesWithoutLeavingTemporaries)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    std::string error;
    FdpFile f = sampleFile();
    f.headerRest.clear();
    ASSERT_TRUE(writeFdpFile(f, target.string(), &error)) << error;
    EXPECT_EQ(readText(target), writeFdp(f, "face"));
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);

    f.points.pop_back();
    ASSERT_TRUE(writeFdpFile(f, target.string(), &error)) << error;
    EXPECT_EQ(readText(target), writeFdp(f, "face"));
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(FdpSave, RefusesNonFiniteCoordinates)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    FdpFile f = sampleFile();
    f.points[0].position.y = std::numeric_limits<float>::quiet_NaN();
    std::string error;
    EXPECT_FALSE(writeFdpFile(f, target.string(), &error));
    EXPECT_NE(error.find("8.10"), std::string::npos) << error;
    EXPECT_EQ(readText(target), "old");
}

TEST(FdpSave, FailsWhenTheParentIsAFile)
{
    TempFolder folder;
    const fs::path parent = folder.path() / "not-a-folder";
    writeText(parent, "old");
    std::string error;
    EXPECT_FALSE(writeFdpFile(sampleFile(), (parent / "face.fdp").string(), &error));
    EXPECT_NE(error.find("cannot save"), std::string::npos) << error;
    EXPECT_EQ(readText(parent), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"not-a-folder"});
    EXPECT_FALSE(writeFdpFile(sampleFile(), (parent / "face.fdp").string(), nullptr));
}

TEST(FdpSave, ReadOnlyFolderLeavesTheOldFileIntact)
{
    if (::geteuid() == 0)
        GTEST_SKIP() << "root writes into read-only folders; FailedWriteLeavesTheOldFileIntact covers this";
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    fs::permissions(folder.path(), fs::perms::owner_read | fs::perms::owner_exec);
    std::string error;
    EXPECT_FALSE(writeFdpFile(sampleFile(), target.string(), &error));
    EXPECT_FALSE(error.empty());
    fs::permissions(folder.path(), fs::perms::owner_all);
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
}

// Works as root too: a file size limit makes write() fail half way through the temporary.
TEST(FdpSave, FailedWriteLeavesTheOldFileIntact)
{
    TempFolder folder;
    const fs::path target = folder.path() / "face.fdp";
    writeText(target, "old");
    FdpFile big = sampleFile();
    for (int i = 0; i < 2000; ++i)
        big.upperLip.push_back({{0.123456f, 1.234567f, 2.345678f}, 0, i, true});

    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 4096;
    auto* previous = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    const bool written = writeFdpFile(big, target.string(), &error);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);

    EXPECT_FALSE(written);
    EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(folder.names(), std::vector<std::string>{"face.fdp"});
}

}  // namespace
}  // namespace fdp
