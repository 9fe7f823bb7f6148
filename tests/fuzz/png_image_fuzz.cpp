// Feeds arbitrary bytes to our PNG decoder (the CLI's and the image tests' texture path; the editor's other
// formats are Qt's). Any crash, sanitizer report, leak or hang is a bug; a refusal with a message is expected.
#include "image/png_io.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::span<const std::uint8_t> bytes(data, size);
    fdp::image::TextureImage image;
    std::string error;
    const bool ok = fdp::image::decodePng(bytes, image, &error);
    if (ok != error.empty())
        __builtin_trap();
    if (ok && !fdp::image::looksLikePng(bytes))
        __builtin_trap();  // nothing without the signature decodes
    if (ok && (image.width <= 0 || image.height <= 0 ||
               image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4))
        __builtin_trap();
    if (ok) {
        // What we decode we can encode and decode again, unchanged.
        std::vector<std::uint8_t> png;
        fdp::image::TextureImage again;
        if (!fdp::image::encodePng(image, png) || !fdp::image::decodePng(png, again) || again.rgba != image.rgba)
            __builtin_trap();
    }
    return 0;
}
