#include "binary_file.h"

#include <fstream>

namespace fdp::image {

namespace {

bool fail(std::string* error, const std::string& message)
{
    if (error)
        *error = message;
    return false;
}

}  // namespace

bool readBinaryFile(const std::string& path, std::vector<std::uint8_t>& bytes, std::string* error, std::size_t maxBytes)
{
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        return fail(error, path + ": cannot open the file");
    const std::streamoff size = in.tellg();
    if (size < 0 || std::size_t(size) > maxBytes)
        return fail(error, path + ": the file is too large");
    bytes.resize(std::size_t(size));
    in.seekg(0);
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
        return fail(error, path + ": read error");
    return true;
}

}  // namespace fdp::image
