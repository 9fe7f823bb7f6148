#pragma once

// Converting number tokens in place, without a token object: decimals (sign, digits, point, exponent) and
// int32s, the general way and, for the numbers exporters write almost always, a shorter way. Inlined into the
// lexer's loops (lexer.cpp, bulk_number_reader.cpp); this is where loading spends its time. Internal to src/vrml.

#include "char_classes.h"
#include "digits.h"

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace fdp::vrml::number_scan {

using chars::isDigit;

// The powers of ten that are exact doubles.
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The digits of a decimal as they are read: at most 19 significant ones in `value` (exact in 64 bits), the power
// of ten that goes with them, and whether a non-zero digit had to be dropped.
struct Mantissa {
    std::uint64_t value = 0;
    int significant = 0;
    int exponent = 0;
    bool any = false;
    bool lost = false;
};

// The digits from `s` into `m`, eight at a time while the mantissa has room for them, one at a time after
// that; `Fraction`: after the point. Returns where the digits end. (Inlined, so `m` stays in registers.)
template <bool Fraction>
[[gnu::always_inline]] inline const char* readDigits(const char* s, const char* end, Mantissa& m)
{
    for (;;) {
        if (end - s >= 8 && m.significant <= 11) {
            std::uint64_t v;
            const int n = digits::leadingDigits8(s, v);
            if (n == 0)
                return s;
            m.any = true;
            m.value = m.value * digits::kPow10[n] + v;
            if (m.value)
                m.significant += n;  // leading zeros of the chunk may count: a bound, never too few
            if (Fraction)
                m.exponent -= n;
            s += n;
            if (n < 8)
                return s;
            continue;
        }
        if (s == end || !isDigit(*s))
            return s;
        m.any = true;
        if (m.significant < 19) {
            m.value = m.value * 10 + unsigned(*s - '0');
            if (m.value)
                ++m.significant;
            if (Fraction)
                --m.exponent;
        } else {
            if (!Fraction)
                ++m.exponent;
            m.lost |= *s != '0';
        }
        ++s;
    }
}

// Converts the number at `s` (sign, digits, point, exponent) and returns where it ends, or null when no
// number starts there. The decimals exporters write ("-0.123456", "6.13594e-005") have at most 19
// significant digits and a small exponent: then mantissa and power of ten are exact doubles and one
// multiplication or division rounds correctly. Anything else goes to from_chars.
template <typename T>
[[gnu::always_inline]] inline const char* scanNumber(const char* s, const char* end, T& out)
{
    const char* const start = s;
    bool negative = false;
    if (s < end && (*s == '+' || *s == '-')) {
        negative = *s == '-';
        ++s;
    }
    Mantissa m;
    s = readDigits<false>(s, end, m);
    if (s < end && *s == '.')
        s = readDigits<true>(s + 1, end, m);
    std::uint64_t mantissa = m.value;
    int exponent = m.exponent;
    const bool anyDigit = m.any, lost = m.lost;
    if (!anyDigit)
        return nullptr;
    if (s < end && (*s == 'e' || *s == 'E')) {
        ++s;
        bool negativeExp = false;
        if (s < end && (*s == '+' || *s == '-')) {
            negativeExp = *s == '-';
            ++s;
        }
        if (s == end || !isDigit(*s))
            return nullptr;
        int e = 0;
        for (; s < end && isDigit(*s); ++s)
            if (e < 100000)
                e = e * 10 + (*s - '0');
        exponent += negativeExp ? -e : e;
    }
    if (mantissa == 0) {
        out = negative ? T(-0.0) : T(0.0);
        return s;
    }
    if (!lost && mantissa < (std::uint64_t(1) << 53) && exponent >= -22 && exponent <= 22) {
        double value = double(mantissa);
        value = exponent < 0 ? value / kPow10[-exponent] : value * kPow10[exponent];
        out = T(negative ? -value : value);
        return s;
    }
    const char* digits = start + ((*start == '+' || *start == '-') ? 1 : 0);
    T value{};
    const auto result = std::from_chars(digits, s, value);
    if (result.ptr != s && result.ec != std::errc::result_out_of_range)
        return nullptr;
    if (result.ec == std::errc::result_out_of_range)
        value = exponent > 0 ? std::numeric_limits<T>::infinity() : T(0);
    out = negative ? -value : value;
    return s;
}

// The decimal digits from `s`, at most `limit` of them (eight read at once where eight bytes remain): returns
// where they end, their value in `v`.
[[gnu::always_inline]] inline const char* scanDigits(const char* s, const char* end, std::uint64_t& v,
                                                     std::ptrdiff_t limit)
{
    const char* q = s;
    v = 0;
    if (end - s >= 8) {
        const int n = digits::leadingDigits8(s, v);
        q += n;
        if (n < 8)
            return q;
    }
    while (q < end && isDigit(*q) && q - s < limit)
        v = v * 10 + unsigned(*q++ - '0');
    return q;
}

// A decimal int32 without its sign, from `s`: where its digits end, or null when there are none or it is out
// of range (the caller's careful path then says why).
[[gnu::always_inline]] inline const char* scanInt(const char* s, const char* end, bool negative, std::int32_t& out)
{
    std::uint64_t v;
    const char* q = scanDigits(s, end, v, 11);
    if (q == s || q - s >= 11 || v > (negative ? 2147483648ULL : 2147483647ULL))
        return nullptr;
    out = negative ? std::int32_t(-std::int64_t(v)) : std::int32_t(v);
    return q;
}

// Whether the whole of [s, end) is one number token, converted into `out`.
template <typename T>
bool parseNumber(const char* s, const char* end, T& out)
{
    return scanNumber(s, end, out) == end;
}

// How many bytes after `p` the common numbers below may read: a sign, eight bytes of digits, a point, eight more.
inline constexpr std::ptrdiff_t kCommonNumberReach = 18;

// The number exporters write almost always, at `p`: an optional '-', one to seven digits and, for a float,
// optionally a point and up to seven more, then a separator. Converted exactly as scanInt and scanNumber convert
// it (the same digits, the same one division), in fewer steps. Returns where it ends, or null for anything else
// (a '+', eight digits or more, an exponent, no digit before the point), which the caller reads the general way.
// `p` must have kCommonNumberReach readable bytes.
template <typename T>
[[gnu::always_inline]] inline const char* scanCommonNumber(const char* p, T& out)
{
    const bool negative = *p == '-';
    const char* s = p + negative;
    std::uint64_t whole;
    const int n = digits::leadingDigits8(s, whole);
    if (n == 0 || n == 8)
        return nullptr;
    s += n;
    if constexpr (std::is_same_v<T, std::int32_t>) {
        if (chars::kChars.separator[static_cast<unsigned char>(*s)] == chars::kNotSeparator)
            return nullptr;
        out = negative ? std::int32_t(-std::int64_t(whole)) : std::int32_t(whole);  // fewer than 8 digits: in range
        return s;
    } else {
        std::uint64_t mantissa = whole;
        int decimals = 0;
        if (*s == '.') {
            std::uint64_t fraction;
            decimals = digits::leadingDigits8(s + 1, fraction);
            if (decimals == 8)
                return nullptr;
            mantissa = mantissa * digits::kPow10[decimals] + fraction;
            s += 1 + decimals;
        }
        if (chars::kChars.separator[static_cast<unsigned char>(*s)] == chars::kNotSeparator)
            return nullptr;
        const double value = double(mantissa) / kPow10[decimals];  // both exact: one correctly rounded division
        out = T(negative ? -value : value);
        return s;
    }
}

}  // namespace fdp::vrml::number_scan
