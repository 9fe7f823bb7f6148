#include "png_io.h"

#include "sys/atomic_file.h"

#include "binary_file.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>

namespace fdp::image {

namespace {

constexpr std::array<std::uint8_t, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::uint32_t kMaxSide = 16384;
// The largest chunk libpng may allocate for (a compressed ancillary chunk inflated, say): its own default, pinned.
constexpr png_alloc_size_t kMaxChunkBytes = 8'000'000;

bool fail(std::string* error, const std::string& message)
{
    if (error)
        *error = message;
    return false;
}

// libpng reports an error by calling the handler, which keeps the message and jumps back to the setjmp in
// PngReader::read or PngWriter::write. Nothing between the two holds an object that needs destroying: the message is
// a plain buffer, and the callbacks below keep no C++ objects alive when they call png_error.
struct PngMessage {
    char text[256] = "out of memory";
};

[[noreturn]] void keepMessageAndJump(png_structp png, png_const_charp message)
{
    auto* kept = static_cast<PngMessage*>(png_get_error_ptr(png));
    std::snprintf(kept->text, sizeof kept->text, "%s", message);
    png_longjmp(png, 1);
}

void ignoreWarning(png_structp, png_const_charp) {}

struct MemorySource {
    std::span<const std::uint8_t> bytes;
    std::size_t position = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t length)
{
    auto* source = static_cast<MemorySource*>(png_get_io_ptr(png));
    if (length > source->bytes.size() - source->position)
        png_error(png, "truncated data");
    std::memcpy(out, source->bytes.data() + source->position, length);
    source->position += length;
}

void appendToMemory(png_structp png, png_bytep data, png_size_t length)
{
    auto* sink = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    bool stored = true;
    try {
        sink->insert(sink->end(), data, data + length);
    } catch (const std::bad_alloc&) {
        stored = false;
    }
    if (!stored)
        png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

// One decode: libpng's read structures, freed on every way out.
class PngReader {
public:
    explicit PngReader(std::span<const std::uint8_t> bytes) : m_source{bytes}
    {
        m_png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &m_message, keepMessageAndJump, ignoreWarning);
        if (m_png)
            m_info = png_create_info_struct(m_png);
    }
    ~PngReader() { png_destroy_read_struct(&m_png, &m_info, nullptr); }
    PngReader(const PngReader&) = delete;
    PngReader& operator=(const PngReader&) = delete;

    // False with message() set when libpng or one of our checks refuses the data.
    bool read(TextureImage& image)
    {
        if (!m_png || !m_info)
            return false;
        if (setjmp(png_jmpbuf(m_png)))
            return false;
        setLimits();
        png_read_info(m_png, m_info);
        if (png_get_interlace_type(m_png, m_info) != PNG_INTERLACE_NONE)
            png_error(m_png, "interlaced images are not supported");
        const bool palette = png_get_color_type(m_png, m_info) == PNG_COLOR_TYPE_PALETTE;
        if (palette)
            requestIndices();
        else
            requestRgba8();
        readRows(image, palette);
        png_read_end(m_png, nullptr);  // the rest of the file up to IEND, CRCs included
        return true;
    }

    const char* message() const { return m_message.text; }

private:
    // What the old hand-written decoder refused, libpng refuses too: a bad CRC in any chunk, sizes over the limit.
    // Ancillary chunks other than tRNS are skipped unparsed (their CRC is still checked).
    void setLimits()
    {
        png_set_read_fn(m_png, &m_source, readFromMemory);
        png_set_user_limits(m_png, kMaxSide, kMaxSide);
        png_set_chunk_malloc_max(m_png, kMaxChunkBytes);
        png_set_crc_action(m_png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
        png_set_keep_unknown_chunks(m_png, PNG_HANDLE_CHUNK_NEVER, nullptr, -1);
    }

    void requestRgba8()
    {
        png_set_expand(m_png);    // grey under 8 bits to 8, tRNS to alpha
        png_set_strip_16(m_png);  // 16 bits keep the high byte
        png_set_gray_to_rgb(m_png);
        png_set_add_alpha(m_png, 0xff, PNG_FILLER_AFTER);  // opaque where the file has no alpha
        png_read_update_info(m_png, m_info);
        if (png_get_rowbytes(m_png, m_info) != std::size_t(png_get_image_width(m_png, m_info)) * 4)
            png_error(m_png, "cannot convert the image to RGBA8");
    }

    // libpng would expand a palette itself, but maps an index past its end to black without a word; such a file is
    // damaged. So the indices are read as they are, one byte each, and looked up in lookUpPalette.
    void requestIndices()
    {
        png_set_packing(m_png);
        png_read_update_info(m_png, m_info);
        if (png_get_rowbytes(m_png, m_info) != std::size_t(png_get_image_width(m_png, m_info)))
            png_error(m_png, "cannot unpack the palette indices");
        png_get_PLTE(m_png, m_info, &m_palette, &m_paletteSize);
        if (png_get_valid(m_png, m_info, PNG_INFO_tRNS))
            png_get_tRNS(m_png, m_info, &m_alpha, &m_alphaSize, nullptr);
    }

    void readRows(TextureImage& image, bool palette)
    {
        const png_uint_32 width = png_get_image_width(m_png, m_info);
        const png_uint_32 height = png_get_image_height(m_png, m_info);
        const std::size_t stride = std::size_t(width) * 4;
        image.width = int(width);
        image.height = int(height);
        image.rgba.assign(stride * height, 0);
        for (png_uint_32 y = 0; y < height; ++y) {
            std::uint8_t* row = image.rgba.data() + stride * y;
            png_read_row(m_png, row, nullptr);
            if (palette)
                lookUpPalette(row, width);
        }
    }

    // In place, from the right: the indices fill the row's first quarter, and pixel x is written at 4x, past every
    // index still to be looked up.
    void lookUpPalette(std::uint8_t* row, png_uint_32 width)
    {
        for (png_uint_32 x = width; x-- > 0;) {
            const int index = row[x];
            if (index >= m_paletteSize)
                png_error(m_png, "palette index out of range");
            std::uint8_t* pixel = row + 4 * std::size_t(x);
            pixel[0] = m_palette[index].red;
            pixel[1] = m_palette[index].green;
            pixel[2] = m_palette[index].blue;
            pixel[3] = index < m_alphaSize ? m_alpha[index] : 255;
        }
    }

    MemorySource m_source;
    PngMessage m_message;
    png_structp m_png = nullptr;
    png_infop m_info = nullptr;
    png_colorp m_palette = nullptr;  // palette images only; owned by m_info
    int m_paletteSize = 0;
    png_bytep m_alpha = nullptr;
    int m_alphaSize = 0;
};

// One encode: libpng's write structures, freed on every way out.
class PngWriter {
public:
    PngWriter()
    {
        m_png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &m_message, keepMessageAndJump, ignoreWarning);
        if (m_png)
            m_info = png_create_info_struct(m_png);
    }
    ~PngWriter() { png_destroy_write_struct(&m_png, &m_info); }
    PngWriter(const PngWriter&) = delete;
    PngWriter& operator=(const PngWriter&) = delete;

    // 8-bit RGBA, each row with the filter libpng's heuristic picks, deflated at level 9. False with message() set
    // when libpng fails.
    bool write(const TextureImage& image, std::vector<std::uint8_t>& png)
    {
        if (!m_png || !m_info)
            return false;
        if (setjmp(png_jmpbuf(m_png)))
            return false;
        png_set_write_fn(m_png, &png, appendToMemory, flushNothing);
        png_set_IHDR(m_png, m_info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_set_compression_level(m_png, 9);
        png_set_filter(m_png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
        png_write_info(m_png, m_info);
        const std::size_t stride = std::size_t(image.width) * 4;
        for (int y = 0; y < image.height; ++y)
            png_write_row(m_png, image.rgba.data() + stride * std::size_t(y));
        png_write_end(m_png, nullptr);
        return true;
    }

    const char* message() const { return m_message.text; }

private:
    PngMessage m_message;
    png_structp m_png = nullptr;
    png_infop m_info = nullptr;
};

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
    if (image.rgba.size() != std::size_t(image.width) * 4 * std::size_t(image.height))
        return fail(error, "PNG: pixel buffer does not match the image size");
    png.clear();
    PngWriter writer;
    if (!writer.write(image, png))
        return fail(error, std::string("PNG: ") + writer.message());
    return true;
}

bool decodePng(std::span<const std::uint8_t> data, TextureImage& image, std::string* error)
{
    if (!looksLikePng(data))
        return fail(error, "PNG: not a PNG file (bad signature)");
    PngReader reader(data);
    TextureImage decoded;
    if (!reader.read(decoded))
        return fail(error, std::string("PNG: ") + reader.message());
    image = std::move(decoded);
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
    std::string failure;
    if (!sys::writeFileAtomically(path, {reinterpret_cast<const char*>(png.data()), png.size()}, &failure))
        return fail(error, path + ": cannot write the file: " + failure);
    return true;
}

}  // namespace fdp::image
