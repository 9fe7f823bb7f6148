#include "png_io.h"

#include "binary_file.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace fdp::image {

namespace {

constexpr std::array<std::uint8_t, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::uint32_t kMaxSide = 16384;

bool fail(std::string* error, const std::string& message)
{
    if (error)
        *error = message;
    return false;
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v)
{
    out.push_back(std::uint8_t(v >> 24));
    out.push_back(std::uint8_t(v >> 16));
    out.push_back(std::uint8_t(v >> 8));
    out.push_back(std::uint8_t(v));
}

std::uint32_t getU32(const std::uint8_t* p)
{
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

void putChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t size)
{
    putU32(out, std::uint32_t(size));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    if (size)
        out.insert(out.end(), data, data + size);
    const uLong crc = crc32(0L, out.data() + start, uInt(size + 4));
    putU32(out, std::uint32_t(crc));
}

int paeth(int a, int b, int c)
{
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc)
        return a;
    return pb <= pc ? b : c;
}

// Applies (encode) or undoes (decode) filter `type` on one row of `bpp`-byte pixels; `prior` is the row above
// after decoding (zeros for the first row).
// The PNG filter predictor of byte i (RFC 2083, 6): from the byte to the left, above, and above-left.
int predictorAt(int type, const std::uint8_t* row, const std::uint8_t* prior, std::size_t i, std::size_t bpp)
{
    const int a = i >= bpp ? row[i - bpp] : 0;
    const int b = prior[i];
    const int c = i >= bpp ? prior[i - bpp] : 0;
    switch (type) {
        case 1: return a;
        case 2: return b;
        case 3: return (a + b) / 2;
        case 4: return paeth(a, b, c);
        default: return 0;
    }
}

void filterRow(int type, const std::uint8_t* row, const std::uint8_t* prior, std::size_t length, std::size_t bpp,
               std::uint8_t* out)
{
    for (std::size_t i = 0; i < length; ++i)
        out[i] = std::uint8_t(row[i] - predictorAt(type, row, prior, i, bpp));
}

// In place: the bytes to the left are already reconstructed when byte i needs them.
void unfilterRow(int type, std::uint8_t* row, const std::uint8_t* prior, std::size_t length, std::size_t bpp)
{
    for (std::size_t i = 0; i < length; ++i)
        row[i] = std::uint8_t(row[i] + predictorAt(type, row, prior, i, bpp));
}

}  // namespace

bool looksLikePng(std::span<const std::uint8_t> data)
{
    return data.size() >= kSignature.size() && std::equal(kSignature.begin(), kSignature.end(), data.begin());
}

bool encodePng(const TextureImage& image, std::vector<std::uint8_t>& png, std::string* error)
{
    if (image.width <= 0 || image.height <= 0 || std::uint32_t(image.width) > kMaxSide ||
        std::uint32_t(image.height) > kMaxSide)
        return fail(error, "PNG: image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                               " out of range");
    const std::size_t stride = std::size_t(image.width) * 4;
    if (image.rgba.size() != stride * std::size_t(image.height))
        return fail(error, "PNG: pixel buffer does not match the image size");

    // Per row, the filter whose output has the smallest sum of absolute values (the usual heuristic).
    std::vector<std::uint8_t> raw;
    raw.reserve((stride + 1) * std::size_t(image.height));
    std::vector<std::uint8_t> zeros(stride, 0), candidate(stride), best(stride);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.rgba.data() + stride * std::size_t(y);
        const std::uint8_t* prior = y > 0 ? row - stride : zeros.data();
        long bestScore = -1;
        int bestType = 0;
        for (int type = 0; type <= 4; ++type) {
            filterRow(type, row, prior, stride, 4, candidate.data());
            long score = 0;
            for (std::uint8_t v : candidate)
                score += v < 128 ? v : 256 - v;
            if (bestScore < 0 || score < bestScore) {
                bestScore = score;
                bestType = type;
                best.swap(candidate);
            }
        }
        raw.push_back(std::uint8_t(bestType));
        raw.insert(raw.end(), best.begin(), best.end());
    }

    uLongf compressedSize = compressBound(uLong(raw.size()));
    std::vector<std::uint8_t> compressed(compressedSize);
    if (compress2(compressed.data(), &compressedSize, raw.data(), uLong(raw.size()), 9) != Z_OK)
        return fail(error, "PNG: zlib compression failed");

    png.assign(kSignature.begin(), kSignature.end());
    std::uint8_t header[13];
    const std::uint32_t w = std::uint32_t(image.width), h = std::uint32_t(image.height);
    for (int i = 0; i < 4; ++i) {
        header[i] = std::uint8_t(w >> (24 - 8 * i));
        header[4 + i] = std::uint8_t(h >> (24 - 8 * i));
    }
    header[8] = 8;   // bit depth
    header[9] = 6;   // RGBA
    header[10] = 0;  // deflate
    header[11] = 0;  // adaptive filtering
    header[12] = 0;  // not interlaced
    putChunk(png, "IHDR", header, sizeof header);
    putChunk(png, "IDAT", compressed.data(), compressedSize);
    putChunk(png, "IEND", nullptr, 0);
    return true;
}

bool decodePng(std::span<const std::uint8_t> data, TextureImage& image, std::string* error)
{
    if (!looksLikePng(data))
        return fail(error, "PNG: not a PNG file (bad signature)");
    std::size_t pos = kSignature.size();
    std::uint32_t width = 0, height = 0;
    int colorType = -1, depth = 0;
    bool seenHeader = false, seenEnd = false;
    std::vector<std::uint8_t> idat;
    std::vector<std::uint8_t> palette;  // RGBA entries
    std::array<std::uint8_t, 6> transparentKey{};
    bool hasKey = false;

    while (!seenEnd) {
        if (data.size() - pos < 12)
            return fail(error, "PNG: truncated data (chunk header at byte " + std::to_string(pos) + ")");
        const std::uint32_t length = getU32(data.data() + pos);
        const std::uint8_t* type = data.data() + pos + 4;
        if (length > data.size() - pos - 12)
            return fail(error, "PNG: truncated chunk at byte " + std::to_string(pos));
        const std::uint8_t* body = type + 4;
        const std::uint32_t storedCrc = getU32(body + length);
        if (std::uint32_t(crc32(0L, type, uInt(length + 4))) != storedCrc)
            return fail(error, "PNG: CRC mismatch in chunk at byte " + std::to_string(pos));
        const std::string name(reinterpret_cast<const char*>(type), 4);
        if (!seenHeader && name != "IHDR")
            return fail(error, "PNG: the first chunk is not IHDR");
        if (name == "IHDR") {
            if (seenHeader || length != 13)
                return fail(error, "PNG: bad IHDR chunk");
            seenHeader = true;
            width = getU32(body);
            height = getU32(body + 4);
            depth = body[8];
            colorType = body[9];
            if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide)
                return fail(error, "PNG: image size " + std::to_string(width) + "x" + std::to_string(height) +
                                       " out of range (at most 16384x16384)");
            const bool depthOk = colorType == 0 ? (depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16)
                                 : colorType == 3 ? (depth == 1 || depth == 2 || depth == 4 || depth == 8)
                                 : colorType == 2 || colorType == 4 || colorType == 6 ? (depth == 8 || depth == 16)
                                                                                      : false;
            if (!depthOk)
                return fail(error, "PNG: bad colour type " + std::to_string(colorType) + " with " +
                                       std::to_string(depth) + " bits per sample");
            if (body[10] != 0 || body[11] != 0)
                return fail(error, "PNG: unknown compression or filter method");
            if (body[12] != 0)
                return fail(error, "PNG: interlaced images are not supported");
        } else if (name == "PLTE") {
            if (length % 3 != 0 || length / 3 > 256)
                return fail(error, "PNG: bad palette");
            palette.clear();
            for (std::uint32_t i = 0; i < length / 3; ++i)
                palette.insert(palette.end(), {body[3 * i], body[3 * i + 1], body[3 * i + 2], 255});
        } else if (name == "tRNS") {
            if (colorType == 3) {
                for (std::uint32_t i = 0; i < length && 4 * i + 3 < palette.size(); ++i)
                    palette[4 * i + 3] = body[i];
            } else if ((colorType == 0 && length == 2) || (colorType == 2 && length == 6)) {
                std::copy(body, body + length, transparentKey.begin());
                hasKey = true;
            }
        } else if (name == "IDAT") {
            if (idat.size() + length > (std::size_t(1) << 31))
                return fail(error, "PNG: image data too large");
            idat.insert(idat.end(), body, body + length);
        } else if (name == "IEND") {
            seenEnd = true;
        } else if (!(type[0] & 0x20)) {
            return fail(error, "PNG: unknown critical chunk " + name);
        }
        pos += std::size_t(length) + 12;
    }
    if (idat.empty())
        return fail(error, "PNG: no image data");
    if (colorType == 3 && palette.empty())
        return fail(error, "PNG: palette image without a palette");

    const std::size_t channels = colorType == 0 ? 1 : colorType == 2 ? 3 : colorType == 3 ? 1 : colorType == 4 ? 2 : 4;
    const std::size_t bitsPerPixel = channels * std::size_t(depth);
    const std::size_t stride = (std::size_t(width) * bitsPerPixel + 7) / 8;
    const std::size_t filterBpp = std::max<std::size_t>(1, bitsPerPixel / 8);
    const std::size_t rawSize = (stride + 1) * height;
    std::vector<std::uint8_t> raw(rawSize);

    z_stream z{};
    if (inflateInit(&z) != Z_OK)
        return fail(error, "PNG: zlib initialisation failed");
    z.next_in = idat.data();
    z.avail_in = uInt(idat.size());
    z.next_out = raw.data();
    z.avail_out = uInt(raw.size());
    const int status = inflate(&z, Z_FINISH);
    const std::size_t produced = raw.size() - z.avail_out;
    inflateEnd(&z);
    if ((status != Z_STREAM_END && status != Z_BUF_ERROR && status != Z_OK) || produced != rawSize)
        return fail(error, "PNG: corrupt or truncated image data");

    std::vector<std::uint8_t> zeros(stride, 0);
    for (std::uint32_t y = 0; y < height; ++y) {
        std::uint8_t* row = raw.data() + (stride + 1) * y;
        if (row[0] > 4)
            return fail(error, "PNG: bad filter type in row " + std::to_string(y));
        const std::uint8_t* prior = y > 0 ? row - stride : zeros.data();
        unfilterRow(row[0], row + 1, prior, stride, filterBpp);
    }

    // Sample c of pixel x at its own depth (1 to 16 bits).
    const auto sampleAt = [&](const std::uint8_t* src, std::uint32_t x, std::size_t c) -> unsigned {
        const std::size_t index = std::size_t(x) * channels + c;
        if (depth == 16)
            return unsigned(src[2 * index]) << 8 | src[2 * index + 1];
        if (depth == 8)
            return src[index];
        const std::size_t bit = index * std::size_t(depth);
        return (src[bit / 8] >> (8 - depth - int(bit % 8))) & ((1u << depth) - 1);
    };
    const unsigned maxValue = (1u << depth) - 1;
    const auto to8 = [&](unsigned v) { return std::uint8_t(depth == 16 ? v >> 8 : v * 255 / maxValue); };
    const auto key = [&](int i) {
        return unsigned(transparentKey[std::size_t(2 * i)]) << 8 | transparentKey[std::size_t(2 * i + 1)];
    };

    image.width = int(width);
    image.height = int(height);
    image.rgba.assign(std::size_t(width) * height * 4, 255);
    for (std::uint32_t y = 0; y < height; ++y) {
        const std::uint8_t* src = raw.data() + (stride + 1) * y + 1;
        std::uint8_t* dst = image.rgba.data() + std::size_t(width) * 4 * y;
        for (std::uint32_t x = 0; x < width; ++x, dst += 4) {
            switch (colorType) {
                case 0: {
                    const unsigned v = sampleAt(src, x, 0);
                    dst[0] = dst[1] = dst[2] = to8(v);
                    if (hasKey && key(0) == v)
                        dst[3] = 0;
                    break;
                }
                case 2: {
                    const unsigned r = sampleAt(src, x, 0), g = sampleAt(src, x, 1), b = sampleAt(src, x, 2);
                    dst[0] = to8(r);
                    dst[1] = to8(g);
                    dst[2] = to8(b);
                    if (hasKey && key(0) == r && key(1) == g && key(2) == b)
                        dst[3] = 0;
                    break;
                }
                case 3: {
                    const std::size_t entry = sampleAt(src, x, 0);
                    if (entry * 4 >= palette.size())
                        return fail(error, "PNG: palette index out of range");
                    std::memcpy(dst, palette.data() + entry * 4, 4);
                    break;
                }
                case 4:
                    dst[0] = dst[1] = dst[2] = to8(sampleAt(src, x, 0));
                    dst[3] = to8(sampleAt(src, x, 1));
                    break;
                default:
                    for (std::size_t c = 0; c < 4; ++c)
                        dst[c] = to8(sampleAt(src, x, c));
                    break;
            }
        }
    }
    return true;
}

bool readPngFile(const std::string& path, TextureImage& image, std::string* error)
{
    std::vector<std::uint8_t> bytes;
    if (!readBinaryFile(path, bytes, error))
        return false;
    std::string message;
    if (!decodePng(bytes, image, &message))
        return fail(error, path + ": " + message);
    return true;
}

bool writePngFile(const std::string& path, const TextureImage& image, std::string* error)
{
    std::vector<std::uint8_t> png;
    if (!encodePng(image, png, error))
        return false;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out || !out.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size())))
        return fail(error, path + ": cannot write the file");
    return true;
}

}  // namespace fdp::image
