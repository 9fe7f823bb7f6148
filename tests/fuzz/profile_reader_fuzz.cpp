// Feeds arbitrary bytes to the point profile reader (docs/point-profiles.md). Any crash, sanitizer report, leak
// or hang is a bug; so is a profile that breaks its own promise: required ids sorted, unique, from the catalogue.
#include "fdp/profile.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const fdp::ProfileReadResult read =
        fdp::readProfile(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.profile");
    if (!read.ok && read.diagnostics.empty())
        __builtin_trap();  // a refusal says why
    if (!read.ok)
        return 0;
    const auto& ids = read.profile.required;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        if (!fdp::findFeaturePoint(ids[i]))
            __builtin_trap();
        if (i > 0 && !(ids[i - 1] < ids[i]))
            __builtin_trap();
    }
    for (fdp::FeaturePointId id : ids)
        if (!read.profile.isRequired(id))
            __builtin_trap();
    return 0;
}
