#include "fdp_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdp {
namespace {

using Severity = FdpDiagnostic::Severity;

// visage treats a point whose three coordinates are all below this as "not defined".
constexpr float kUndefinedBelow = -9999.0f;

struct Token {
    std::string_view text;
    int column = 0;  // from 1
};

bool isBlank(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\f' || ch == '\v';
}

std::string_view trimRight(std::string_view s)
{
    while (!s.empty() && isBlank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::vector<Token> tokenize(std::string_view content)
{
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < content.size()) {
        while (i < content.size() && isBlank(content[i]))
            ++i;
        const std::size_t start = i;
        while (i < content.size() && !isBlank(content[i]))
            ++i;
        if (i > start)
            tokens.push_back({content.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return tokens;
}

bool allDigits(std::string_view s)
{
    return !s.empty() && s.size() <= 9 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::optional<int> parseCount(std::string_view s)
{
    if (!allDigits(s))
        return std::nullopt;
    int n = 0;
    std::from_chars(s.data(), s.data() + s.size(), n);
    return n;
}

// "<surface>.<vertex>", two integers: "0.5" is vertex 5 and "0.50" vertex 50. A negative surface is visage's
// "no vertex" mark.
struct SurfaceVertex {
    int surface = 0;
    int vertex = 0;
};

std::optional<SurfaceVertex> parseSurfaceVertex(std::string_view s)
{
    bool negative = false;
    if (!s.empty() && s.front() == '-') {
        negative = true;
        s.remove_prefix(1);
    }
    const std::size_t dot = s.find('.');
    if (dot == std::string_view::npos)
        return std::nullopt;
    const std::string_view surface = s.substr(0, dot);
    const std::string_view vertex = s.substr(dot + 1);
    if (!allDigits(surface) || !allDigits(vertex))
        return std::nullopt;
    SurfaceVertex sv;
    std::from_chars(surface.data(), surface.data() + surface.size(), sv.surface);
    std::from_chars(vertex.data(), vertex.data() + vertex.size(), sv.vertex);
    if (negative)
        sv.surface = -sv.surface - (sv.surface == 0 ? 1 : 0);
    return sv;
}

enum class NumberStatus { Ok, NotANumber, OutOfRange, NotFinite };

NumberStatus parseFloat(std::string_view s, float& out)
{
    if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+')
        s.remove_prefix(1);
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, out);
    if (ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return NumberStatus::NotANumber;
    if (ec == std::errc::result_out_of_range) {
        // Underflow (1e-50 from a tool that writes doubles) rounds to a denormal or zero; only overflow fails.
        double d = 0.0;
        auto r = std::from_chars(s.data(), end, d);
        if (r.ec != std::errc() || r.ptr != end)
            return NumberStatus::OutOfRange;
        out = static_cast<float>(d);
        return std::isfinite(out) ? NumberStatus::Ok : NumberStatus::OutOfRange;
    }
    return std::isfinite(out) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

