#include "fdp_tokens.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace fdp::tokens {
namespace {

bool allDigits(std::string_view s)
{
    return !s.empty() && s.size() <= 9 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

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

// Bytes no text editor writes into a line: what a binary file (an image, a program, a disk block of zeros) is
// made of. Blanks (tab, CR, form feed, vertical tab) are text.
std::size_t firstControlByte(std::string_view s)
{
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if ((c < 0x20 && !isBlank(static_cast<char>(c))) || c == 0x7F)
            return i;
    }
    return std::string_view::npos;
}

std::string hexByte(char c)
{
    static const char digits[] = "0123456789ABCDEF";
    const auto b = static_cast<unsigned char>(c);
    return std::string("0x") + digits[b >> 4] + digits[b & 0xF];
}

std::optional<int> parseCount(std::string_view s)
{
    if (!allDigits(s))
        return std::nullopt;
    int n = 0;
    std::from_chars(s.data(), s.data() + s.size(), n);
    return n;
}

std::optional<VertexRef> parseSurfaceVertex(std::string_view s)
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
    VertexRef sv{0, 0};  // what an out-of-range number leaves
    std::from_chars(surface.data(), surface.data() + surface.size(), sv.surface);
    std::from_chars(vertex.data(), vertex.data() + vertex.size(), sv.vertex);
    if (negative)
        sv.surface = -sv.surface - (sv.surface == 0 ? 1 : 0);
    return sv;
}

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

std::optional<FdpFile::SurfaceRecord> parseSurfaceRecord(std::string_view comment)
{
    if (comment.substr(0, kSurfaceRecordPrefix.size()) != kSurfaceRecordPrefix)
        return std::nullopt;
    std::string_view rest = comment.substr(kSurfaceRecordPrefix.size());
    const auto takeCount = [&rest]() -> std::optional<int> {
        const std::size_t end = std::min(rest.find(' '), rest.size());
        const auto n = parseCount(rest.substr(0, end));
        rest.remove_prefix(end);
        return n;
    };
    const auto index = takeCount();
    if (!index || rest.empty())
        return std::nullopt;
    rest.remove_prefix(1);
    const auto count = takeCount();
    if (!count || (!rest.empty() && rest.front() != ' '))
        return std::nullopt;
    if (!rest.empty())
        rest.remove_prefix(1);
    return FdpFile::SurfaceRecord{*index, *count, std::string(rest)};
}

std::string formatFloat(float value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, result.ptr);
    if (!std::isfinite(value))
        return text;
    // visage tells the two UL/LL forms apart by counting '.', so a coordinate must never be written without one.
    if (text.find('.') == std::string::npos) {
        const std::size_t e = text.find('e');
        text.insert(e == std::string::npos ? text.size() : e, ".0");
    }
    return text;
}

}  // namespace fdp::tokens
