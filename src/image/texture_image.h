#pragma once

#include <cstdint>
#include <vector>

namespace fdp::image {

// Pixels of a decoded texture image: RGBA8, rows from the top. Decoding is the caller's business (Qt for
// PNG/JPEG/BMP in the editor, png_io.h and sgi_image.h elsewhere): the renderer only takes pixels.
struct TextureImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

}  // namespace fdp::image
