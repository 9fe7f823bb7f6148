#pragma once

// The lexer's character classes, shared by the careful token reader (lexer.cpp), the number scanners
// (number_scan.h) and the bulk reader of large arrays (bulk_number_reader.cpp). Internal to src/vrml.

#include <cstdint>

namespace fdp::vrml::chars {

// What separates the numbers of a run (blanks and commas, line ends), and what does not.
enum Separator : std::uint8_t { kNotSeparator, kBlank, kLineEnd };

// Character classes of annex A: IdFirstChar and IdRestChar. And, for runs of numbers: what may be part of one,
// what may not follow one, and what separates them.
struct CharTable {
    bool idFirst[256];
    bool idRest[256];
    bool number[256];
    bool gluedToNumber[256];  // number or idRest: "12a", "1.5.3"
    Separator separator[256];
    constexpr CharTable() : idFirst(), idRest(), number(), gluedToNumber(), separator()
    {
        for (int c = 0; c < 256; ++c) {
            const bool excluded = c <= 0x20 || c == '"' || c == '#' || c == '\'' || c == ',' || c == '.' || c == '[' ||
                                  c == '\\' || c == ']' || c == '{' || c == '}' || c == 0x7f;
            idRest[c] = !excluded;
            idFirst[c] = !excluded && !(c >= '0' && c <= '9') && c != '+' && c != '-';
            number[c] = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E' ||
                        c == 'x' || c == 'X' || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
            gluedToNumber[c] = number[c] || idRest[c];
            separator[c] = c == ' ' || c == '\t' || c == ',' ? kBlank
                           : c == '\n' || c == '\r'          ? kLineEnd
                                                             : kNotSeparator;
        }
    }
};
inline constexpr CharTable kChars;

inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace fdp::vrml::chars
