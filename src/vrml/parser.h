#pragma once

#include "diagnostic.h"
#include "input.h"
#include "node.h"

#include <cstddef>
#include <string>

namespace fdp::vrml {

struct ParseOptions {
    int maxNodeDepth = 256;
    std::size_t maxProtoNodes = 200'000;       // nodes PROTO instances may copy in all
    std::size_t maxProtoValues = 100'000'000;  // and field values
};

// Parses a VRML97 classic-encoding file from `input` into `out`. `path` names the file in diagnostics.
// Warnings (unknown node types and fields, skipped PROTO instances) are appended to `diagnostics` and parsing
// goes on; the first error stops it. Returns false exactly when an error was appended.
bool parseVrml(Input& input, const std::string& path, const ParseOptions& options, ParsedFile& out,
               Diagnostics& diagnostics);

}  // namespace fdp::vrml
