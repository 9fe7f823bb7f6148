#include "number_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace fdp::facegen::detail {

namespace {

constexpr std::array<double, 100> kPowersOfTen = [] {
    std::array<double, 100> t{};
    t[50] = 1.0;
    for (int i = 51; i < 100; ++i)
        t[std::size_t(i)] = t[std::size_t(i - 1)] * 10.0;
    for (int i = 49; i >= 0; --i)
        t[std::size_t(i)] = t[std::size_t(i + 1)] / 10.0;
    return t;
}();

double powerOfTen(int e) { return kPowersOfTen[std::size_t(e + 50)]; }

// Rounds to the nearest integer, ties to even, as printf does (exact for |x| < 2^51; no libm call).
std::int64_t roundEven(double x)
{
    constexpr double kMagic = 6755399441055744.0;  // 1.5 * 2^52
    return std::int64_t((x + kMagic) - kMagic);
}

}  // namespace

// A float with 6 significant digits, exactly as printf("%g") and std::to_chars(..., general, 6) write it, but
// several times faster than the latter; the numbers dominate the writing time. Writes at most 14 characters.
char* formatFloat6(char* p, float value)
{
    if (value == 0.0f) {
        *p++ = '0';  // also for -0
        return p;
    }
    if (!std::isfinite(value))
        return std::to_chars(p, p + 16, value).ptr;
    double v = value;
    if (v < 0.0) {
        *p++ = '-';
        v = -v;
    }
    // The decimal exponent, estimated from the binary one (floats span 10^-45 .. 10^38), then corrected.
    int e = (std::ilogb(v) * 1233) >> 12;
    if (v >= powerOfTen(e + 1))
        ++e;
    else if (v < powerOfTen(e))
        --e;
    std::int64_t mantissa = e >= -40 ? roundEven(v * powerOfTen(5 - e)) : roundEven(v * 1e45 * powerOfTen(-40 - e));
    if (mantissa >= 1'000'000) {
        ++e;
        mantissa = roundEven(v * powerOfTen(std::max(5 - e, -49)));
    }
    char digits[6];
    auto m = std::uint32_t(mantissa);
    for (int i = 5; i >= 0; --i) {
        digits[i] = char('0' + m % 10);
        m /= 10;
    }
    int count = 6;
    while (count > 1 && digits[count - 1] == '0')
        --count;
    if (e < -4 || e >= 6) {
        *p++ = digits[0];
        if (count > 1) {
            *p++ = '.';
            for (int i = 1; i < count; ++i)
                *p++ = digits[i];
        }
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        const int a = e < 0 ? -e : e;
        if (a >= 100)
            *p++ = char('0' + a / 100);
        *p++ = char('0' + (a / 10) % 10);
        *p++ = char('0' + a % 10);
    } else if (e >= 0) {
        for (int i = 0; i <= e; ++i)
            *p++ = i < count ? digits[i] : '0';
        if (count > e + 1) {
            *p++ = '.';
            for (int i = e + 1; i < count; ++i)
                *p++ = digits[i];
        }
    } else {
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -e - 1; ++i)
            *p++ = '0';
        for (int i = 0; i < count; ++i)
            *p++ = digits[i];
    }
    return p;
}

float asWritten(float value)
{
    char text[32];
    char* end = formatFloat6(text, value);
    // As a VRML reader converts it: the decimal to the nearest double, that to the nearest float.
    double parsed = 0.0;
    if (std::from_chars(text, end, parsed).ec != std::errc())
        return value;  // inf or nan: written as they are
    return float(parsed);
}

}  // namespace fdp::facegen::detail
