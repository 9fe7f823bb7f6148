// Feeds arbitrary bytes to the .fdp reader, then writes what it read and reads that again. Any crash, sanitizer
// report, leak or hang is a bug; so is a file model that does not survive its own writer (every point and lip
// vertex must read back bit for bit when its coordinates are finite).
#include "fdp/fdp_file.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

bool finite(const fdp::Position& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

bool allFinite(const fdp::FdpFile& f)
{
    for (const fdp::FeaturePoint& p : f.points)
        if (!finite(p.position))
            return false;
    for (const auto* list : {&f.upperLip, &f.lowerLip})
        for (const fdp::LipVertex& v : *list)
            if (!finite(v.position))
                return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const fdp::ReadResult read = fdp::readFdp(text, "fuzz.fdp");
    if (!read.loaded)
        return 0;
    for (const fdp::FdpDiagnostic& d : read.diagnostics)
        if (d.message.empty())
            __builtin_trap();  // every diagnostic says something
    for (const fdp::FeaturePoint& p : read.file.points)
        if (read.file.find(p.id()) != &p)
            __builtin_trap();  // one point per id
    if (!allFinite(read.file))
        return 0;
    const std::string written = fdp::writeFdp(read.file);
    const fdp::ReadResult again = fdp::readFdp(written, "again.fdp");
    if (!again.loaded || again.hasErrors())
        __builtin_trap();
    for (const fdp::FeaturePoint& p : again.file.points) {
        const fdp::FeaturePoint* before = read.file.find(p.id());
        if (!before || !(*before == p))
            __builtin_trap();
    }
    if (again.file.upperLip != read.file.upperLip || again.file.lowerLip != read.file.lowerLip)
        __builtin_trap();
    return 0;
}
