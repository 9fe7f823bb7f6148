#include "url.h"

#include <filesystem>
#include <system_error>

namespace fdp::vrml {

namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

std::string percentDecode(std::string_view s)
{
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size()) {
            const int hi = hexValue(s[i + 1]);
            const int lo = hexValue(s[i + 2]);
            if (hi >= 0 && lo >= 0) {
                out += char(hi * 16 + lo);
                i += 2;
                continue;
            }
        }
        out += s[i];
    }
    return out;
}

// "http:", "file:" ...; a single letter before ':' is a Windows drive, not a scheme.
std::string schemeOf(std::string_view url)
{
    const std::size_t colon = url.find(':');
    if (colon == std::string_view::npos || colon < 2)
        return {};
    for (std::size_t i = 0; i < colon; ++i) {
        const char c = url[i];
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (i > 0 && ((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.'));
        if (!ok)
            return {};
    }
    std::string scheme(url.substr(0, colon));
    for (char& c : scheme)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return scheme;
}

bool isFile(const fs::path& p)
{
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

}  // namespace

ResolvedUrl resolveUrl(std::string_view rawUrl, const std::string& baseFile)
{
    ResolvedUrl result;
    std::string_view url = trim(rawUrl);
    result.scheme = schemeOf(url);
    if (!result.scheme.empty() && result.scheme != "file") {
        result.remote = true;
        return result;
    }
    if (result.scheme == "file") {
        url.remove_prefix(5);
        if (url.starts_with("//localhost/"))
            url.remove_prefix(11);
        else if (url.starts_with("///"))
            url.remove_prefix(2);
        else if (url.starts_with("//"))
            url.remove_prefix(1);  // file://C:/x or file://server/share: keep one slash, fall back below
        if (url.size() >= 3 && url[0] == '/' && url[2] == ':')
            url.remove_prefix(1);  // file:///C:/maps -> C:/maps
    }
    std::string text = percentDecode(url);
    if (const std::size_t hash = text.find('#'); hash != std::string::npos)
        text.resize(hash);
    for (char& c : text)
        if (c == '\\')
            c = '/';
    if (text.empty())
        return result;
    const fs::path baseDir = fs::path(baseFile).parent_path();
    const bool windowsAbsolute = text.size() >= 2 && text[1] == ':';
    const fs::path given(text);
    if (!windowsAbsolute) {
        const fs::path candidate = given.is_absolute() ? given : baseDir / given;
        if (isFile(candidate)) {
            result.path = candidate.lexically_normal().string();
            return result;
        }
    }
    const fs::path besideModel = baseDir / given.filename();
    if (!given.filename().empty() && isFile(besideModel))
        result.path = besideModel.lexically_normal().string();
    return result;
}

}  // namespace fdp::vrml
