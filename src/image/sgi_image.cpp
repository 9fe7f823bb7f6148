#include "sgi_image.h"

#include "binary_file.h"

#include <algorithm>
#include <vector>

namespace fdp::image {

namespace {

constexpr std::size_t kHeaderSize = 512;
constexpr std::uint32_t kMaxSide = 16384;

bool fail(std::string* error, const std::string& message)
{
    if (error)
        *error = "SGI image: " + message;
    return false;
}

std::uint16_t be16(const std::uint8_t* p) { return std::uint16_t(p[0] << 8 | p[1]); }

std::uint32_t be32(const std::uint8_t* p)
{
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]);
}

// Decodes one RLE row of `width` samples of `bpc` bytes from data[start, start + length) into `out`, keeping the
// high byte of 16-bit samples. A run that would leave the row or the data is an error.
bool decodeRleRow(std::span<const std::uint8_t> data, std::uint32_t start, std::uint32_t length, int bpc,
                  std::uint32_t width, std::uint8_t* out, std::string* error, std::uint32_t row, std::uint32_t channel)
{
    const auto where = [&] { return " in row " + std::to_string(row) + ", channel " + std::to_string(channel); };
    if (start < kHeaderSize || start > data.size() || length > data.size() - start)
        return fail(error, "RLE offset or length outside the file" + where());
    const std::uint8_t* p = data.data() + start;
    const std::uint8_t* end = p + length;
    std::uint32_t x = 0;
    for (;;) {
        if (end - p < bpc)
            return fail(error, "RLE data ends before the row's end marker" + where());
        const unsigned control = bpc == 1 ? p[0] : be16(p) & 0xff;
        p += bpc;
        const std::uint32_t count = control & 0x7f;
        if (count == 0)
            break;
        if (count > width - x)
            return fail(error, "RLE run longer than the row" + where());
        if (control & 0x80) {
            if (std::size_t(end - p) < std::size_t(count) * std::size_t(bpc))
                return fail(error, "RLE literal run outside the data" + where());
            for (std::uint32_t i = 0; i < count; ++i, p += bpc)
                out[x++] = p[0];
        } else {
            if (end - p < bpc)
                return fail(error, "RLE repeat run outside the data" + where());
            std::fill_n(out + x, count, p[0]);
            x += count;
            p += bpc;
        }
    }
    if (x != width)
        return fail(error, "RLE row has " + std::to_string(x) + " of " + std::to_string(width) + " pixels" + where());
    return true;
}

// The header fields decodeSgi uses, with height and channels already 1 where the dimension leaves them out.
struct SgiHeader {
    int storage = 0;  // 0 verbatim, 1 RLE
    int bpc = 1;      // bytes per channel
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t channels = 0;
    std::uint32_t used = 0;  // channels kept: at most 4
    std::size_t planeRows() const { return std::size_t(height) * channels; }
};

bool readHeader(std::span<const std::uint8_t> data, SgiHeader& header, std::string* error)
{
    if (data.size() < kHeaderSize)
        return fail(error, "truncated header (" + std::to_string(data.size()) + " of 512 bytes)");
    const std::uint8_t* h = data.data();
    if (be16(h) != 474)
        return fail(error, "bad magic number (not an SGI file)");
    header.storage = h[2];
    header.bpc = h[3];
    const unsigned dimension = be16(h + 4);
    header.width = be16(h + 6);
    header.height = be16(h + 8);
    header.channels = be16(h + 10);
    const std::uint32_t colormap = be32(h + 104);
    if (header.storage != 0 && header.storage != 1)
        return fail(error, "unknown storage type " + std::to_string(header.storage));
    if (header.bpc != 1 && header.bpc != 2)
        return fail(error, "unsupported " + std::to_string(header.bpc) + " bytes per channel");
    if (dimension < 1 || dimension > 3)
        return fail(error, "bad dimension " + std::to_string(dimension));
    if (dimension == 1)
        header.height = header.channels = 1;
    else if (dimension == 2)
        header.channels = 1;
    if (colormap != 0)
        return fail(error, "colour-mapped images are not supported");
    if (header.width == 0 || header.height == 0 || header.channels == 0)
        return fail(error, "empty image (" + std::to_string(header.width) + "x" + std::to_string(header.height) + "x" +
                               std::to_string(header.channels) + ")");
    if (header.width > kMaxSide || header.height > kMaxSide)
        return fail(error, "image too large (" + std::to_string(header.width) + "x" + std::to_string(header.height) +
                               ", at most 16384x16384)");
    header.used = std::min<std::uint32_t>(header.channels, 4);
    return true;
}

// Whether the data can describe the image, checked before allocating for it.
bool checkDataSize(std::span<const std::uint8_t> data, const SgiHeader& header, std::string* error)
{
    if (header.storage == 0) {
        const std::size_t need = kHeaderSize + header.planeRows() * header.width * std::size_t(header.bpc);
        if (data.size() < need)
            return fail(error, "truncated pixel data (" + std::to_string(data.size()) + " of " + std::to_string(need) +
                                   " bytes)");
    } else if (data.size() - kHeaderSize < header.planeRows() * 8) {
        return fail(error, "truncated RLE offset table");
    }
    return true;
}

// The kept channels as planes of 8-bit rows, bottom row first as the file stores them.
bool readPlanes(std::span<const std::uint8_t> data, const SgiHeader& header, std::vector<std::uint8_t>& planes,
                std::string* error)
{
    const std::uint32_t width = header.width;
    const std::size_t bpc = std::size_t(header.bpc);
    planes.assign(std::size_t(width) * header.height * header.used, 0);
    for (std::uint32_t z = 0; z < header.used; ++z) {
        for (std::uint32_t y = 0; y < header.height; ++y) {
            const std::size_t index = std::size_t(z) * header.height + y;
            std::uint8_t* out = planes.data() + index * width;
            if (header.storage == 0) {
                const std::uint8_t* src = data.data() + kHeaderSize + index * width * bpc;
                for (std::uint32_t x = 0; x < width; ++x)
                    out[x] = src[std::size_t(x) * bpc];
            } else {
                const std::uint32_t start = be32(data.data() + kHeaderSize + index * 4);
                const std::uint32_t length = be32(data.data() + kHeaderSize + header.planeRows() * 4 + index * 4);
                if (!decodeRleRow(data, start, length, header.bpc, width, out, error, y, z))
                    return false;
            }
        }
    }
    return true;
}

// RGBA8 with rows from the top: grey (and alpha) spread to RGB, missing channels opaque.
void interleavePlanes(const SgiHeader& header, const std::vector<std::uint8_t>& planes, TextureImage& image)
{
    const std::uint32_t width = header.width, height = header.height, used = header.used;
    image.width = int(width);
    image.height = int(height);
    image.rgba.assign(std::size_t(width) * height * 4, 255);
    const auto plane = [&](std::uint32_t z, std::uint32_t y) {
        return planes.data() + (std::size_t(z) * height + y) * width;
    };
    for (std::uint32_t y = 0; y < height; ++y) {
        std::uint8_t* dst = image.rgba.data() + std::size_t(height - 1 - y) * width * 4;
        for (std::uint32_t x = 0; x < width; ++x, dst += 4) {
            if (used <= 2) {
                dst[0] = dst[1] = dst[2] = plane(0, y)[x];
                if (used == 2)
                    dst[3] = plane(1, y)[x];
            } else {
                for (std::uint32_t c = 0; c < used; ++c)
                    dst[c] = plane(c, y)[x];
            }
        }
    }
}

}  // namespace

bool looksLikeSgi(std::span<const std::uint8_t> data) { return data.size() >= 2 && be16(data.data()) == 474; }

bool decodeSgi(std::span<const std::uint8_t> data, TextureImage& image, std::string* error)
{
    SgiHeader header;
    if (!readHeader(data, header, error) || !checkDataSize(data, header, error))
        return false;
    std::vector<std::uint8_t> planes;
    if (!readPlanes(data, header, planes, error))
        return false;
    interleavePlanes(header, planes, image);
    return true;
}

bool readSgiFile(const std::string& path, TextureImage& image, std::string* error)
{
    std::vector<std::uint8_t> bytes;
    if (!readBinaryFile(path, bytes, error))
        return false;
    std::string message;
    if (!decodeSgi(bytes, image, &message)) {
        if (error)
            *error = path + ": " + message;
        return false;
    }
    return true;
}

}  // namespace fdp::image
