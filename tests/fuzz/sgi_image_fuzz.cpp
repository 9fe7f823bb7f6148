// Feeds arbitrary bytes to the SGI texture decoder (verbatim and RLE, 8 and 16 bits, 1 to 4 channels). Any
// crash, sanitizer report, leak or hang is a bug; a refusal with a message is the expected outcome.
#include "image/sgi_image.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fdp::image::TextureImage image;
    std::string error;
    const bool ok = fdp::image::decodeSgi(std::span<const std::uint8_t>(data, size), image, &error);
    // A success is a whole image and no message; a failure says why.
    if (ok != error.empty())
        __builtin_trap();
    if (ok && image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        __builtin_trap();
    return 0;
}
