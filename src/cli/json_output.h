#pragma once

// The --json output of fdptool's commands: each builds one nlohmann::ordered_json (members stay in the order they
// were set) and writes it on one line.

#include <nlohmann/json.hpp>

#include <ostream>

namespace fdp::cli {

using Json = nlohmann::ordered_json;

// A number as fdptool writes it: integral values without a fraction ("2", not "2.0"), others in the shortest form
// that reads back to the same double, NaN and infinities as null.
Json jsonNumber(double value);

// `document` on one line, no spaces, then a newline. Bytes in strings that are not UTF-8 are written as U+FFFD.
void writeJsonLine(const Json& document, std::ostream& out);

}  // namespace fdp::cli
