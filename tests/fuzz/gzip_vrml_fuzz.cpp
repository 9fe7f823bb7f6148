// The VRML reader's gzip input path (.wrl.gz, or a gzip file under any name). The first byte chooses how the
// rest reaches the reader: as the raw bytes of a gzip file (damaged streams, bad checksums, concatenated members,
// truncation), or compressed here into a valid gzip stream (the lexer's refills across inflated chunks). The
// file is an in-memory file (memfd), opened through its /proc path as any model file is. Any crash, sanitizer
// report, leak or hang is a bug; errors are the expected outcome.
#include "vrml/loader.h"

#include <zlib.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace {

std::vector<std::uint8_t> gzipped(const std::uint8_t* data, std::size_t size)
{
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        __builtin_trap();
    std::vector<std::uint8_t> out(deflateBound(&z, uLong(size)) + 32);
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = uInt(size);
    z.next_out = out.data();
    z.avail_out = uInt(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END)
        __builtin_trap();
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    static const int fd = memfd_create("fuzz.wrl.gz", 0);
    static const std::string path = "/proc/self/fd/" + std::to_string(fd);
    if (fd < 0)
        __builtin_trap();

    std::vector<std::uint8_t> file;
    if (data[0] & 1) {
        file = gzipped(data + 1, size - 1);
    } else {
        // The gzip magic first, so the reader takes the gzip path whatever follows.
        file = {0x1f, 0x8b, 0x08};
        file.insert(file.end(), data + 1, data + size);
    }
    if (ftruncate(fd, 0) != 0 || pwrite(fd, file.data(), file.size(), 0) != ssize_t(file.size()))
        __builtin_trap();

    fdp::vrml::LoadOptions options;
    options.resolveInlines = false;
    options.threads = 1;
    options.limits.maxShapeInstances = 2000;
    options.limits.maxWorldVertices = 2'000'000;
    options.limits.maxNodeInstances = 200'000;
    options.limits.maxProtoNodes = 20'000;
    const auto result = fdp::vrml::loadFile(path, options);
    if (result.ok() != result.errorMessage().empty())
        __builtin_trap();
    return 0;
}
