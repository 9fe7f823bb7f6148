#pragma once

#include <string>
#include <string_view>

namespace fdp {

// `s` as the inside of a JSON string (RFC 8259): quotes, backslashes and control characters escaped, every other
// byte as it is (UTF-8 passes through).
std::string jsonEscape(std::string_view s);

// `s` as a JSON string, quotes included.
inline std::string jsonString(std::string_view s) { return '"' + jsonEscape(s) + '"'; }

}  // namespace fdp
