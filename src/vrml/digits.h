#pragma once

// Decimal digits read eight characters at a time: the eight bytes as one 64-bit word, every byte tested and
// converted at once with a few integer operations (no table, no branch per digit). Index arrays are most of a
// face's numbers (six or seven digits each at a million vertices); this is where loading spends its time.

#include <bit>
#include <cstdint>
#include <cstring>

namespace fdp::vrml::digits {

// How many of the eight characters at `s` are decimal digits before the first one that is not (0 to 8), and
// in `value` the number they write. `s` must have eight readable bytes; those after the digits are not used.
inline int leadingDigits8(const char* s, std::uint64_t& value)
{
    std::uint64_t word;
    std::memcpy(&word, s, 8);
    if constexpr (std::endian::native == std::endian::big)
        word = __builtin_bswap64(word);  // the first character in the lowest byte
    // Each byte minus '0'. A borrow only starts at a byte below '0', that is past the first non-digit, and only
    // runs towards later characters, so every byte up to the first non-digit is exact.
    const std::uint64_t x = word - 0x3030303030303030ULL;
    // A byte is not a digit when its value is 10 or more: 10..0x89 carry into the top bit when 0x76 is added,
    // 0x80 and up have it already. The additions' carries again only reach later characters.
    const std::uint64_t notDigit = ((x + 0x7676767676767676ULL) | x) & 0x8080808080808080ULL;
    const int n = notDigit ? std::countr_zero(notDigit) >> 3 : 8;
    if (n == 0) {
        value = 0;
        return 0;
    }
    // The n digits moved to the top bytes, zeros (leading zeros of the number) below them; then the bytes are
    // paired into 2-digit values, those into one 8-digit value with two multiplications.
    std::uint64_t d = x << (8 * (8 - n));
    d = d * 10 + (d >> 8);
    constexpr std::uint64_t kPairs = 0x000000FF000000FFULL;
    d = ((d & kPairs) * (100 + (1000000ULL << 32)) + ((d >> 16) & kPairs) * (1 + (10000ULL << 32))) >> 32;
    value = d;
    return n;
}

constexpr std::uint64_t kPow10[] = {1ULL,      10ULL,      100ULL,      1000ULL,     10000ULL,
                                    100000ULL, 1000000ULL, 10000000ULL, 100000000ULL};

}  // namespace fdp::vrml::digits
