// Feeds arbitrary bytes to the VRML97 reader: lexer, parser, PROTO expansion and flattening into surfaces.
// Any crash, sanitizer report, leak or hang is a bug; errors and warnings are the expected outcome.
#include "vrml/loader.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fdp::vrml::LoadOptions options;
    options.resolveInlines = false;  // the fuzzer must not wander the file system
    options.threads = 1;
    options.limits.maxShapeInstances = 2000;
    options.limits.maxWorldVertices = 2'000'000;
    options.limits.maxNodeInstances = 200'000;
    options.limits.maxProtoNodes = 20'000;  // the corpus' PROTO bomb must stay fast under the sanitizers
    const auto result =
        fdp::vrml::loadText(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.wrl", options);
    if (result.ok() != result.errorMessage().empty())
        __builtin_trap();  // the result must say consistently whether it failed
    return 0;
}
