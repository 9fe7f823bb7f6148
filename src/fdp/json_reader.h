#pragma once

// JSON text read with nlohmann-json, keeping where each value starts so that messages about the content can name
// line and column, and with syntax errors said in fdpedit's words at the character that does not fit. Plain C++,
// no Qt; never throws. Internal to src/fdp (the point JSON reader).

#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace fdp {

// A parsed document and the byte offset at which each of its values starts, by JSON pointer (RFC 6901: "" for the
// root, "/points/3/id"). When an object repeats a member name the first one counts.
struct JsonDocument {
    nlohmann::json root;
    std::map<std::string, std::size_t> offsets;

    // Where the value at `pointer` starts; 0 for a pointer the document does not have.
    std::size_t offsetOf(const std::string& pointer) const;
};

// `parent` extended by a member name (escaped as RFC 6901 says) or by an array index.
std::string memberPointer(const std::string& parent, std::string_view name);
std::string itemPointer(const std::string& parent, std::size_t index);

struct JsonSyntaxError {
    std::size_t offset = 0;  // byte offset of the first character that does not fit
    std::string message;     // "expected ',' or '}' in an object", "unterminated string", ...
};

struct JsonReadResult {
    std::optional<JsonDocument> document;  // empty on a syntax error
    JsonSyntaxError error;
};

// Reads one JSON value (RFC 8259, strings in UTF-8, nested at most 64 deep) with nothing but white space after it.
JsonReadResult readJson(std::string_view text);

}  // namespace fdp
