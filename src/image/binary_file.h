#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fdp::image {

// The whole file, or false (and a message naming the path in `error` when given) when it cannot be opened or
// read, or is over `maxBytes`. Shared by the image readers and the CLI's texture loading.
bool readBinaryFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string* error,
                    std::size_t maxBytes = std::size_t(1) << 30);

}  // namespace fdp::image
