#pragma once

// The pieces of the .fdp text format shared by its reader and its writer: blanks and tokens, counts, the
// "<surface>.<vertex>" pair, coordinates and the "# surface" record comment. Internal to src/fdp.

#include "fdp_file.h"
#include "vertex_ref.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::tokens {

// A blank-separated word of a line.
struct Token {
    std::string_view text;
    int column = 0;  // from 1
};

inline bool isBlank(char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\f' || ch == '\v'; }

std::string_view trimRight(std::string_view s);
std::vector<Token> tokenize(std::string_view content);

// The index of the first byte no text editor writes into a line (a control byte other than a blank), or npos.
std::size_t firstControlByte(std::string_view s);
// "0x1F": how a byte is named in a message.
std::string hexByte(char c);

// A count of up to 9 decimal digits; nullopt for anything else (a sign, a blank, a letter).
std::optional<int> parseCount(std::string_view s);

// "<surface>.<vertex>", two integers: "0.5" is vertex 5 and "0.50" vertex 50. A negative surface is visage's
// "no vertex" mark. nullopt when `s` is not two digit runs around a '.', with an optional leading '-'.
std::optional<VertexRef> parseSurfaceVertex(std::string_view s);

enum class NumberStatus { Ok, NotANumber, OutOfRange, NotFinite };

// A coordinate into `out`. Underflow rounds to a denormal or zero and is Ok; overflow is OutOfRange.
NumberStatus parseFloat(std::string_view s, float& out);
// The shortest text that reads back to `value`, always with a decimal point ("nan"/"inf" when not finite).
std::string formatFloat(float value);

// "# surface <index> <vertexCount> <name>": two counts then the rest of the line (possibly empty) as the name.
constexpr std::string_view kSurfaceRecordPrefix = "# surface ";

// nullopt when `comment` is not a well-formed surface record.
std::optional<FdpFile::SurfaceRecord> parseSurfaceRecord(std::string_view comment);

}  // namespace fdp::tokens
