// The SGI texture decoder: verbatim and RLE, 8 and 16 bits, 1 to 4 channels, files ImageMagick writes, and the
// refusals (table-driven) that keep hostile files from reading out of bounds.
#include "image/sgi_image.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fdp::image {
namespace {

const std::string kSeedDir = FDP_TEST_DATA_DIR "/../fuzz/seeds/sgi_image";

void put16(std::vector<std::uint8_t>& b, std::size_t at, unsigned v)
{
    b[at] = std::uint8_t(v >> 8);
    b[at + 1] = std::uint8_t(v);
}

void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        b[at + std::size_t(i)] = std::uint8_t(v >> (24 - 8 * i));
}

std::vector<std::uint8_t> header(int storage, int bpc, unsigned dimension, unsigned x, unsigned y, unsigned z)
{
    std::vector<std::uint8_t> b(512, 0);
    put16(b, 0, 474);
    b[2] = std::uint8_t(storage);
    b[3] = std::uint8_t(bpc);
    put16(b, 4, dimension);
    put16(b, 6, x);
    put16(b, 8, y);
    put16(b, 10, z);
    put32(b, 16, bpc == 1 ? 255 : 65535);
    return b;
}

// A sample value that tells channel, row and column apart.
std::uint8_t sample(unsigned c, unsigned y, unsigned x) { return std::uint8_t(40 * c + 16 * y + 3 * x + 1); }

// Verbatim: one plane per channel, rows bottom-up; 16-bit samples have a distinct low byte to ignore.
std::vector<std::uint8_t> verbatim(unsigned w, unsigned h, unsigned channels, int bpc)
{
    std::vector<std::uint8_t> b = header(0, bpc, 3, w, h, channels);
    for (unsigned c = 0; c < channels; ++c)
        for (unsigned y = 0; y < h; ++y)
            for (unsigned x = 0; x < w; ++x) {
                b.push_back(sample(c, y, x));
                if (bpc == 2)
                    b.push_back(0x5a);
            }
    return b;
}

// RLE: each row as a literal run of its first half and a repeat run of its last sample for the rest.
std::vector<std::uint8_t> rle(unsigned w, unsigned h, unsigned channels, int bpc)
{
    std::vector<std::uint8_t> b = header(1, bpc, 3, w, h, channels);
    const std::size_t rows = std::size_t(h) * channels;
    b.resize(512 + rows * 8);
    const auto put = [&](unsigned v) {
        if (bpc == 2)
            b.push_back(std::uint8_t(v >> 8));
        b.push_back(std::uint8_t(v));
    };
    for (unsigned c = 0; c < channels; ++c)
        for (unsigned y = 0; y < h; ++y) {
            const std::size_t start = b.size();
            const unsigned literal = w / 2, repeat = w - literal;
            if (literal) {
                put(0x80 | literal);
                for (unsigned x = 0; x < literal; ++x)
                    put(unsigned(sample(c, y, x)) << (bpc == 2 ? 8 : 0));
            }
            put(repeat);
            put(unsigned(sample(c, y, 0)) << (bpc == 2 ? 8 : 0));
            put(0);
            const std::size_t index = std::size_t(c) * h + y;
            put32(b, 512 + index * 4, std::uint32_t(start));
            put32(b, 512 + rows * 4 + index * 4, std::uint32_t(b.size() - start));
        }
    return b;
}

struct Layout {
    const char* name;
    bool compressed;
    unsigned channels;
    int bpc;
};

class SgiLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(SgiLayouts, DecodesTopRowFirstIntoRgba)
{
    const Layout& l = GetParam();
    const unsigned w = 5, h = 3;
    const std::vector<std::uint8_t> file =
        l.compressed ? rle(w, h, l.channels, l.bpc) : verbatim(w, h, l.channels, l.bpc);
    TextureImage image;
    std::string error;
    ASSERT_TRUE(decodeSgi(file, image, &error)) << error;
    ASSERT_EQ(image.width, int(w));
    ASSERT_EQ(image.height, int(h));
    ASSERT_EQ(image.rgba.size(), std::size_t(w * h * 4));
    for (unsigned row = 0; row < h; ++row)
        for (unsigned x = 0; x < w; ++x) {
            const unsigned y = h - 1 - row;  // SGI row y is image row h-1-y
            const unsigned sx = l.compressed && x >= w / 2 ? 0 : x;
            const std::uint8_t* p = image.rgba.data() + (row * w + x) * 4;
            const auto expect = [&](unsigned c) { return sample(c, y, sx); };
            SCOPED_TRACE(std::to_string(x) + "," + std::to_string(row));
            if (l.channels <= 2) {
                EXPECT_EQ(p[0], expect(0));
                EXPECT_EQ(p[1], expect(0));
                EXPECT_EQ(p[2], expect(0));
                EXPECT_EQ(p[3], l.channels == 2 ? expect(1) : 255);
            } else {
                for (unsigned c = 0; c < 3; ++c)
                    EXPECT_EQ(p[c], expect(c));
                EXPECT_EQ(p[3], l.channels >= 4 ? expect(3) : 255);
            }
        }
}

INSTANTIATE_TEST_SUITE_P(All, SgiLayouts,
                         ::testing::Values(Layout{"grey", false, 1, 1}, Layout{"greyAlpha", false, 2, 1},
                                           Layout{"rgb", false, 3, 1}, Layout{"rgba", false, 4, 1},
                                           Layout{"rgb16", false, 3, 2}, Layout{"greyRle", true, 1, 1},
                                           Layout{"rgbRle", true, 3, 1}, Layout{"rgbaRle", true, 4, 1},
                                           Layout{"rgbaRle16", true, 4, 2}, Layout{"fiveChannels", false, 5, 1}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SgiImage, DimensionOneAndTwoIgnoreTheLaterSizes)
{
    std::vector<std::uint8_t> file = verbatim(4, 1, 1, 1);
    put16(file, 4, 1);
    put16(file, 8, 77);  // ysize and zsize are 1 for a one-dimensional image, whatever the header says
    put16(file, 10, 9);
    TextureImage image;
    ASSERT_TRUE(decodeSgi(file, image));
    EXPECT_EQ(image.height, 1);
    file = verbatim(4, 2, 1, 1);
    put16(file, 4, 2);
    put16(file, 10, 3);
    ASSERT_TRUE(decodeSgi(file, image));
    EXPECT_EQ(image.height, 2);
}

// The files ImageMagick writes (also the fuzzer's seeds): a 4x3 image whose top-left pixel is red.
TEST(SgiImage, ReadsImageMagickFiles)
{
    for (const char* name : {"rgb_verbatim.rgb", "rgb_rle.rgb", "rgb16_verbatim.sgi", "rgba_rle.rgba"}) {
        SCOPED_TRACE(name);
        TextureImage image;
        std::string error;
        ASSERT_TRUE(readSgiFile(kSeedDir + "/" + name, image, &error)) << error;
        ASSERT_EQ(image.width, 4);
        ASSERT_EQ(image.height, 3);
        const auto px = [&](int x, int y) {
            const std::uint8_t* p = image.rgba.data() + (std::size_t(y) * 4 + std::size_t(x)) * 4;
            return std::vector<int>{p[0], p[1], p[2]};
        };
        EXPECT_EQ(px(0, 0), (std::vector<int>{255, 0, 0}));
        EXPECT_EQ(px(2, 0), (std::vector<int>{0, 0, 255}));
        EXPECT_EQ(px(1, 1), (std::vector<int>{40, 50, 60}));
        EXPECT_EQ(px(3, 2), (std::vector<int>{50, 100, 200}));
        if (std::string(name).ends_with(".rgba")) {
            EXPECT_NEAR(image.rgba[3], 128, 1);
        }
    }
    TextureImage grey;
    ASSERT_TRUE(readSgiFile(kSeedDir + "/grey_rle.bw", grey));
    EXPECT_EQ(grey.rgba[0], grey.rgba[1]);
    EXPECT_EQ(grey.rgba[12 * 4 - 4], grey.rgba[12 * 4 - 2]);
}

struct Damage {
    const char* name;
    std::vector<std::uint8_t> (*make)();
    const char* message;  // a part of the expected message
};

std::vector<std::uint8_t> truncateHeader()
{
    auto b = verbatim(2, 2, 3, 1);
    b.resize(100);
    return b;
}
std::vector<std::uint8_t> badMagic()
{
    auto b = verbatim(2, 2, 3, 1);
    b[1] = 0;
    return b;
}
std::vector<std::uint8_t> truncatedPixels()
{
    auto b = verbatim(4, 4, 3, 1);
    b.resize(b.size() - 1);
    return b;
}
std::vector<std::uint8_t> tooLarge()
{
    auto b = verbatim(1, 1, 1, 1);
    put16(b, 6, 20000);
    return b;
}
std::vector<std::uint8_t> emptyImage()
{
    auto b = verbatim(1, 1, 1, 1);
    put16(b, 8, 0);
    return b;
}
std::vector<std::uint8_t> badBpc()
{
    auto b = verbatim(1, 1, 1, 1);
    b[3] = 3;
    return b;
}
std::vector<std::uint8_t> badStorage()
{
    auto b = verbatim(1, 1, 1, 1);
    b[2] = 7;
    return b;
}
std::vector<std::uint8_t> badDimension()
{
    auto b = verbatim(1, 1, 1, 1);
    put16(b, 4, 4);
    return b;
}
std::vector<std::uint8_t> colormap()
{
    auto b = verbatim(1, 1, 1, 1);
    put32(b, 104, 3);
    return b;
}
std::vector<std::uint8_t> rleTableTruncated()
{
    auto b = rle(4, 4, 3, 1);
    b.resize(512 + 40);
    return b;
}
std::vector<std::uint8_t> rleOffsetOutside()
{
    auto b = rle(4, 2, 1, 1);
    put32(b, 512, 1u << 30);
    return b;
}
std::vector<std::uint8_t> rleOffsetInHeader()
{
    auto b = rle(4, 2, 1, 1);
    put32(b, 512, 4);
    return b;
}
std::vector<std::uint8_t> rleLengthOutside()
{
    auto b = rle(4, 2, 1, 1);
    put32(b, 512 + 8, 0xffffffffu);
    return b;
}
std::vector<std::uint8_t> rleRunTooLong()
{
    auto b = rle(4, 1, 1, 1);
    b[512 + 8] = 0x85;
    return b;
}
std::vector<std::uint8_t> rleRowShort()
{
    auto b = rle(4, 1, 1, 1);
    b[512 + 8] = 0x81;  // a literal run of 1 where the row needs 4, then the old bytes as runs that end early
    b.resize(512 + 8 + 2);
    b.push_back(0);
    put32(b, 516, 3);
    return b;
}
std::vector<std::uint8_t> rleNoTerminator()
{
    auto b = rle(4, 1, 1, 1);
    b.pop_back();
    put32(b, 516, std::uint32_t(b.size() - (512 + 8)));
    return b;
}

class SgiDamage : public ::testing::TestWithParam<Damage> {};

TEST_P(SgiDamage, IsRefusedWithAMessage)
{
    const Damage& d = GetParam();
    TextureImage image;
    std::string error;
    EXPECT_FALSE(decodeSgi(d.make(), image, &error));
    EXPECT_NE(error.find(d.message), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(
    All, SgiDamage,
    ::testing::Values(Damage{"truncatedHeader", truncateHeader, "truncated header"},
                      Damage{"badMagic", badMagic, "bad magic"},
                      Damage{"truncatedPixels", truncatedPixels, "truncated pixel data"},
                      Damage{"tooLarge", tooLarge, "too large"}, Damage{"empty", emptyImage, "empty image"},
                      Damage{"badBpc", badBpc, "bytes per channel"}, Damage{"badStorage", badStorage, "storage"},
                      Damage{"badDimension", badDimension, "dimension"}, Damage{"colormap", colormap, "colour-mapped"},
                      Damage{"rleTableTruncated", rleTableTruncated, "offset table"},
                      Damage{"rleOffsetOutside", rleOffsetOutside, "outside the file"},
                      Damage{"rleOffsetInHeader", rleOffsetInHeader, "outside the file"},
                      Damage{"rleLengthOutside", rleLengthOutside, "outside the file"},
                      Damage{"rleRunTooLong", rleRunTooLong, "longer than the row"},
                      Damage{"rleRowShort", rleRowShort, "1 of 4 pixels"},
                      Damage{"rleNoTerminator", rleNoTerminator, "ends before the row"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SgiImage, RleRowsMayShareData)
{
    // Encoders point identical rows at the same bytes; that is allowed.
    std::vector<std::uint8_t> b = rle(3, 2, 1, 1);
    const std::uint32_t firstStart =
        (std::uint32_t(b[512]) << 24) | (std::uint32_t(b[513]) << 16) | (std::uint32_t(b[514]) << 8) | b[515];
    put32(b, 516, firstStart);
    put32(b, 524, std::uint32_t(b[520]) << 24 | std::uint32_t(b[521]) << 16 | std::uint32_t(b[522]) << 8 | b[523]);
    TextureImage image;
    std::string error;
    ASSERT_TRUE(decodeSgi(b, image, &error)) << error;
    EXPECT_EQ(std::vector<std::uint8_t>(image.rgba.begin(), image.rgba.begin() + 12),
              std::vector<std::uint8_t>(image.rgba.begin() + 12, image.rgba.end()));
}

TEST(SgiImage, ReadFileReportsMissingFiles)
{
    TextureImage image;
    std::string error;
    EXPECT_FALSE(readSgiFile(kSeedDir + "/no-such-file.rgb", image, &error));
    EXPECT_NE(error.find("no-such-file.rgb"), std::string::npos);
    EXPECT_TRUE(looksLikeSgi(verbatim(1, 1, 1, 1)));
    EXPECT_FALSE(looksLikeSgi(std::vector<std::uint8_t>{0x89, 'P'}));
}

}  // namespace
}  // namespace fdp::image
