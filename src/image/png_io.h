#pragma once

#include "texture_image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fdp::image {

// A minimal PNG codec on zlib, so the CLI and the image tests need no Qt. The encoder writes 8-bit RGBA,
// non-interlaced; the decoder reads that and every other non-interlaced PNG (grey of 1 to 16 bits, palette of 1
// to 8 bits with tRNS, grey+alpha, RGB and RGBA of 8 or 16 bits; 16 bits keep the high byte) into RGBA8.
// Images are RGBA8 with rows from the top, as TextureImage holds them.

// Returns false (and sets `error` when given) when the image is empty or its pixel count does not match.
bool encodePng(const TextureImage& image, std::vector<std::uint8_t>& png, std::string* error = nullptr);
bool writePngFile(const std::string& path, const TextureImage& image, std::string* error = nullptr);

// Returns false with a message for anything it cannot read: bad signature or CRC, truncated data, interlaced
// images, sizes over 16384x16384. Never reads out of bounds.
bool decodePng(std::span<const std::uint8_t> png, TextureImage& image, std::string* error = nullptr);
bool readPngFile(const std::string& path, TextureImage& image, std::string* error = nullptr);

// True when the bytes start with the PNG signature.
bool looksLikePng(std::span<const std::uint8_t> data);

}  // namespace fdp::image
