#include "surface_kind.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace fdp {
namespace {

std::vector<std::string> words(std::string_view name)
{
    std::vector<std::string> out;
    std::string word;
    const auto flush = [&] {
        if (!word.empty())
            out.push_back(std::move(word));
        word.clear();
    };
    for (std::size_t i = 0; i < name.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(name[i]);
        if (!std::isalpha(c)) {
            flush();
            continue;
        }
        if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])))
            flush();
        word += static_cast<char>(std::tolower(c));
    }
    flush();
    return out;
}

bool anyOf(const std::vector<std::string>& ws, std::initializer_list<std::string_view> list)
{
    return std::any_of(ws.begin(), ws.end(),
                       [&](const std::string& w) { return std::find(list.begin(), list.end(), w) != list.end(); });
}

bool contains(const std::string& text, std::initializer_list<std::string_view> list)
{
    return std::any_of(list.begin(), list.end(), [&](std::string_view s) { return text.find(s) != std::string::npos; });
}

}  // namespace

SurfaceKind classifySurfaceName(std::string_view name)
{
    const std::vector<std::string> ws = words(name);
    std::string joined;
    for (const std::string& w : ws)
        joined += w;
    // "EyeBrow", "eyelashes", "Eyelid_L" are not eyeballs; what they are (skin, hair, cards) the name leaves open.
    if (anyOf(ws, {"brow", "brows", "lash", "lashes", "lid", "lids"}) ||
        contains(joined, {"eyebrow", "eyelash", "eyelid"}))
        return SurfaceKind::Unknown;
    if (contains(joined, {"tongue"}))
        return SurfaceKind::Tongue;
    if (contains(joined, {"teeth", "tooth", "denture"}) || anyOf(ws, {"gum", "gums", "gingiva"}))
        return SurfaceKind::Teeth;
    if (contains(joined, {"eyeball", "iris", "pupil", "cornea", "sclera"}) || anyOf(ws, {"eye", "eyes"}))
        return SurfaceKind::Eye;
    if (contains(joined, {"skin"}) || anyOf(ws, {"face", "head", "body"}))
        return SurfaceKind::Skin;
    return SurfaceKind::Unknown;
}

std::string_view surfaceKindName(SurfaceKind kind)
{
    switch (kind) {
        case SurfaceKind::Skin: return "skin";
        case SurfaceKind::Eye: return "eyeball";
        case SurfaceKind::Tongue: return "tongue";
        case SurfaceKind::Teeth: return "teeth";
        case SurfaceKind::Unknown: return "unknown";
    }
    return "unknown";
}

}  // namespace fdp
