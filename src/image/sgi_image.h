#pragma once

#include "texture_image.h"

#include <cstdint>
#include <span>
#include <string>

namespace fdp::image {

// SGI image files (.rgb, .rgba, .bw, .sgi: the format the .fdp header and many VRML97 face models name their
// textures in). Reads verbatim and RLE storage, 1 to 4 channels (grey, grey+alpha, RGB, RGBA; further channels
// are ignored), 8 bits per channel, or 16 bits of which the high byte is kept. The result is RGBA8 with rows
// from the top (SGI stores them bottom-up). Colour-mapped files (colormap != 0) are refused.
//
// Returns false with a message for a bad magic number, truncated data, RLE offsets or runs outside the data or
// the row, and sizes over 16384x16384. Never reads out of bounds and never allocates more than the header
// justifies with the data it carries; safe on hostile input (fuzzed).
bool decodeSgi(std::span<const std::uint8_t> data, TextureImage& image, std::string* error = nullptr);
bool readSgiFile(const std::string& path, TextureImage& image, std::string* error = nullptr);

// True when the bytes start with the SGI magic number (474, big-endian).
bool looksLikeSgi(std::span<const std::uint8_t> data);

}  // namespace fdp::image
