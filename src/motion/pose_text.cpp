#include "pose_text.h"

#include "fap_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

namespace fdp::motion {

namespace {

// One comma-separated item: its text without surrounding blanks and its 1-based position in the whole text.
struct Item {
    std::string_view text;
    std::size_t position = 1;
};

std::vector<Item> splitItems(std::string_view text)
{
    std::vector<Item> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        std::size_t b = start, e = comma;
        while (b < e && (text[b] == ' ' || text[b] == '\t'))
            ++b;
        while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t'))
            --e;
        items.push_back({text.substr(b, e - b), b + 1});
        if (comma == text.size())
            break;
        start = comma + 1;
    }
    return items;
}

std::string lower(std::string_view s)
{
    std::string out(s);
    for (char& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::optional<int> parseInt(std::string_view s)
{
    int value = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        return std::nullopt;
    return value;
}

// A FAP by number or name; nullopt with `why` set otherwise.
std::optional<int> fapOf(std::string_view s, std::string& why)
{
    if (s.empty()) {
        why = "no FAP given";
        return std::nullopt;
    }
    if (std::optional<int> number = parseInt(s)) {
        if (findFap(*number))
            return number;
        why = "no low-level FAP " + std::string(s) + " (they are 3 to 68)";
        return std::nullopt;
    }
    if (const FapInfo* info = findFap(std::string_view(lower(s))))
        return info->number;
    why = "unknown FAP '" + std::string(s) + "' (a number 3..68 or a name such as open_jaw)";
    return std::nullopt;
}

std::string where(const Item& item)
{
    return "at character " + std::to_string(item.position) + " ('" + std::string(item.text) + "'): ";
}

}  // namespace

PoseText parsePose(std::string_view text)
{
    PoseText out;
    if (text.find_first_not_of(" \t") == std::string_view::npos) {
        out.error = "no FAP values given (FAP=VALUE,...)";
        return out;
    }
    std::vector<bool> given(out.pose.values.size(), false);
    for (const Item& item : splitItems(text)) {
        const std::size_t eq = item.text.find('=');
        if (eq == std::string_view::npos) {
            out.error = where(item) + "expected FAP=VALUE";
            return out;
        }
        std::string why;
        std::string_view name = item.text.substr(0, eq), valueText = item.text.substr(eq + 1);
        while (!name.empty() && (name.back() == ' ' || name.back() == '\t'))
            name.remove_suffix(1);
        while (!valueText.empty() && (valueText.front() == ' ' || valueText.front() == '\t'))
            valueText.remove_prefix(1);
        const std::optional<int> fap = fapOf(name, why);
        if (!fap) {
            out.error = where(item) + why;
            return out;
        }
        if (!valueText.empty() && valueText.front() == '+')
            valueText.remove_prefix(1);
        float value = 0.0f;
        const auto r = std::from_chars(valueText.data(), valueText.data() + valueText.size(), value);
        if (valueText.empty() || r.ec != std::errc() || r.ptr != valueText.data() + valueText.size() ||
            !std::isfinite(value)) {
            out.error = where(item) + "the value '" + std::string(valueText) + "' is not a number";
            return out;
        }
        if (given[std::size_t(*fap)]) {
            out.error = where(item) + "FAP " + std::to_string(*fap) + " is given twice";
            return out;
        }
        given[std::size_t(*fap)] = true;
        out.pose[*fap] = value;
    }
    out.ok = true;
    return out;
}

FapListText parseFapList(std::string_view text)
{
    FapListText out;
    if (text.find_first_not_of(" \t") == std::string_view::npos) {
        out.error = "no FAPs given";
        return out;
    }
    for (const Item& item : splitItems(text)) {
        std::string why;
        const std::size_t dash = item.text.find('-', 1);
        if (dash != std::string_view::npos) {
            const std::optional<int> from = fapOf(item.text.substr(0, dash), why);
            const std::optional<int> to = from ? fapOf(item.text.substr(dash + 1), why) : std::nullopt;
            if (!to || *to < *from) {
                out.error = where(item) + (why.empty() ? "the range runs backwards" : why);
                return out;
            }
            for (int f = *from; f <= *to; ++f)
                out.faps.push_back(f);
            continue;
        }
        bool group = false;
        for (const FapInfo& f : lowLevelFaps())
            if (lower(groupName(f.group)) == lower(item.text)) {
                out.faps.push_back(f.number);
                group = true;
            }
        if (group)
            continue;
        const std::optional<int> fap = fapOf(item.text, why);
        if (!fap) {
            out.error = where(item) + why;
            return out;
        }
        out.faps.push_back(*fap);
    }
    std::sort(out.faps.begin(), out.faps.end());
    out.faps.erase(std::unique(out.faps.begin(), out.faps.end()), out.faps.end());
    out.ok = true;
    return out;
}

}  // namespace fdp::motion
