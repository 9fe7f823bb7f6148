#pragma once

#include "texture_image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fdp::image {

// PNG through libpng, so the CLI, the importer and the image tests need no Qt. The encoder writes 8-bit RGBA,
// non-interlaced; the decoder reads every non-interlaced PNG (grey of 1 to 16 bits, palette of 1 to 8 bits with
// tRNS, grey+alpha, RGB and RGBA of 8 or 16 bits; 16 bits keep the high byte) into RGBA8. Colour management
// chunks (gAMA, cHRM, iCCP, sRGB) are ignored: the samples are taken as they are stored.
// Images are RGBA8 with rows from the top, as TextureImage holds them.

// Returns false (and sets `error` when given) when the image is empty or over 16384x16384, or its pixel count does
// not match its size.
bool encodePng(const TextureImage& image, std::vector<std::uint8_t>& png, std::string* error = nullptr);
bool writePngFile(const std::string& path, const TextureImage& image, std::string* error = nullptr);

// Returns false with a message for anything it cannot read: bad signature or CRC (of any chunk), truncated data,
// unknown critical chunks, palette indices outside the palette, interlaced images, sizes over 16384x16384.
// `image` is left as it was then. Never reads out of bounds; safe on hostile input (fuzzed).
bool decodePng(std::span<const std::uint8_t> png, TextureImage& image, std::string* error = nullptr);
bool readPngFile(const std::string& path, TextureImage& image, std::string* error = nullptr);

// True when the bytes start with the PNG signature.
bool looksLikePng(std::span<const std::uint8_t> data);

}  // namespace fdp::image
