// The PNG codec (libpng underneath): round trips, damaged files, and PNGs as other encoders write them.
#include "image/png_io.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fdp::image {
namespace {

TEST(PngIo, RoundTripsRgba)
{
    TextureImage image{5, 3, {}};
    for (int i = 0; i < 5 * 3 * 4; ++i)
        image.rgba.push_back(std::uint8_t(i * 37 + 11));
    std::vector<std::uint8_t> png;
    ASSERT_TRUE(encodePng(image, png));
    TextureImage back;
    std::string error;
    ASSERT_TRUE(decodePng(png, back, &error)) << error;
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgba, image.rgba);
}

TEST(PngIo, RefusesDamagedFiles)
{
    TextureImage image{4, 4, std::vector<std::uint8_t>(64, 200)};
    std::vector<std::uint8_t> png;
    ASSERT_TRUE(encodePng(image, png));
    TextureImage back;
    std::string error;
    for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(20), png.size() - 13, png.size() - 1}) {
        EXPECT_FALSE(decodePng(std::span(png.data(), cut), back, &error)) << "cut at " << cut;
        EXPECT_FALSE(error.empty());
    }
    std::vector<std::uint8_t> corrupt = png;
    corrupt[40] ^= 0xff;
    EXPECT_FALSE(decodePng(corrupt, back, &error));
    EXPECT_FALSE(encodePng(TextureImage{2, 2, std::vector<std::uint8_t>(3)}, png, &error));
}

// A PNG as other encoders write it: `rows` are the raw scanlines (filter byte first).
std::vector<std::uint8_t> handMadePng(std::uint32_t w, std::uint32_t h, int depth, int colorType,
                                      const std::vector<std::uint8_t>& rows,
                                      const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& extra)
{
    std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const auto chunk = [&](const std::string& type, const std::vector<std::uint8_t>& body) {
        for (int i = 3; i >= 0; --i)
            png.push_back(std::uint8_t(body.size() >> (8 * i)));
        const std::size_t start = png.size();
        png.insert(png.end(), type.begin(), type.end());
        png.insert(png.end(), body.begin(), body.end());
        const uLong crc = crc32(0L, png.data() + start, uInt(png.size() - start));
        for (int i = 3; i >= 0; --i)
            png.push_back(std::uint8_t(crc >> (8 * i)));
    };
    std::vector<std::uint8_t> ihdr(13, 0);
    for (int i = 0; i < 4; ++i) {
        ihdr[std::size_t(i)] = std::uint8_t(w >> (24 - 8 * i));
        ihdr[std::size_t(4 + i)] = std::uint8_t(h >> (24 - 8 * i));
    }
    ihdr[8] = std::uint8_t(depth);
    ihdr[9] = std::uint8_t(colorType);
    chunk("IHDR", ihdr);
    for (const auto& [type, body] : extra)
        chunk(type, body);
    uLongf size = compressBound(uLong(rows.size()));
    std::vector<std::uint8_t> z(size);
    compress2(z.data(), &size, rows.data(), uLong(rows.size()), 6);
    z.resize(size);
    chunk("IDAT", z);
    chunk("IEND", {});
    return png;
}

TEST(PngIo, ReadsLowBitDepthsAndPalettes)
{
    // 1-bit grey, 3x2: 101 / 010.
    TextureImage grey;
    std::string error;
    ASSERT_TRUE(decodePng(handMadePng(3, 2, 1, 0, {0, 0xA0, 0, 0x40}, {}), grey, &error)) << error;
    const std::vector<std::uint8_t> g{255, 0, 255, 0, 255, 0};
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(grey.rgba[4 * i], g[i]) << i;
    // 2-bit palette with a transparent entry, 4x1: indices 0 1 2 1, Up-filtered row.
    TextureImage pal;
    ASSERT_TRUE(
        decodePng(handMadePng(4, 1, 2, 3, {2, 0x19}, {{"PLTE", {255, 0, 0, 0, 255, 0, 0, 0, 255}}, {"tRNS", {255, 0}}}),
                  pal, &error))
        << error;
    EXPECT_EQ(std::vector<std::uint8_t>(pal.rgba.begin(), pal.rgba.begin() + 12),
              (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 0, 0, 0, 255, 255}));
    // 16-bit RGB keeps the high byte.
    TextureImage deep;
    ASSERT_TRUE(decodePng(handMadePng(1, 1, 16, 2, {0, 0x12, 0x34, 0xAB, 0xCD, 0xFF, 0x00}, {}), deep, &error));
    EXPECT_EQ(deep.rgba, (std::vector<std::uint8_t>{0x12, 0xAB, 0xFF, 255}));
    // Interlaced images are refused by name.
    std::vector<std::uint8_t> interlaced = handMadePng(1, 1, 8, 0, {0, 7}, {});
    interlaced[8 + 8 + 12] = 1;
    const uLong crc = crc32(0L, interlaced.data() + 12, 17);
    for (int i = 0; i < 4; ++i)
        interlaced[29 + std::size_t(i)] = std::uint8_t(crc >> (24 - 8 * i));
    EXPECT_FALSE(decodePng(interlaced, deep, &error));
    EXPECT_NE(error.find("interlaced"), std::string::npos) << error;
}

}  // namespace
}  // namespace fdp::image
