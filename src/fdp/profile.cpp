#include "profile.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

namespace fdp {
namespace {

using Severity = FdpDiagnostic::Severity;

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == ','; }

struct Token {
    std::string_view text;
    int column = 0;  // from 1
};

std::vector<Token> tokenize(std::string_view line)
{
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSeparator(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSeparator(line[i]))
            ++i;
        if (i > start)
            tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return tokens;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

class ProfileReader {
public:
    ProfileReader(std::string_view text, const std::string& path) : m_text(text), m_path(path) {}

    ProfileReadResult run()
    {
        std::string_view rest = m_text;
        if (rest.substr(0, 3) == "\xEF\xBB\xBF")
            rest.remove_prefix(3);
        while (!rest.empty()) {
            const std::size_t nl = rest.find('\n');
            std::string_view line = rest.substr(0, nl);
            rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
            ++m_line;
            readLine(line.substr(0, line.find('#')));
        }
        m_line = 0;
        if (!m_nameSeen)
            error(0, "no 'name: ...' line; a profile needs a name");
        if (m_ids.empty())
            error(0, "the profile lists no feature points");
        m_result.profile.required.assign(m_ids.begin(), m_ids.end());
        m_result.ok = std::none_of(m_result.diagnostics.begin(), m_result.diagnostics.end(),
                                   [](const FdpDiagnostic& d) { return d.severity == Severity::Error; });
        return std::move(m_result);
    }

private:
    void readLine(std::string_view line)
    {
        const std::size_t colon = line.find(':');
        const std::vector<Token> tokens = tokenize(line);
        if (tokens.empty())
            return;
        if (colon != std::string_view::npos) {
            readKey(line, colon, tokens.front());
            return;
        }
        for (std::size_t i = 0; i < tokens.size(); ++i) {
            if (tokens[i].text == "group") {
                if (i + 1 == tokens.size()) {
                    error(static_cast<int>(line.size()) + 1, "expected a group number after 'group'");
                    return;
                }
                readGroup(tokens[++i]);
            } else {
                readIds(tokens[i]);
            }
        }
    }

    void readKey(std::string_view line, std::size_t colon, const Token& first)
    {
        const std::string_view key = trim(line.substr(0, colon));
        const std::string_view value = trim(line.substr(colon + 1));
        if (key == "name") {
            if (m_nameSeen)
                return error(first.column, "a second 'name:' line; a profile has one name");
            if (value.empty())
                return error(static_cast<int>(colon) + 2, "expected the profile's name after 'name:'");
            m_nameSeen = true;
            m_result.profile.name = std::string(value);
        } else if (key == "description") {
            if (m_descriptionSeen)
                return error(first.column, "a second 'description:' line; a profile has one description");
            m_descriptionSeen = true;
            m_result.profile.description = std::string(value);
        } else {
            error(first.column, "unknown key '" + std::string(key) + "'; expected 'name:' or 'description:'");
        }
    }

    void readGroup(const Token& token)
    {
        int group = 0;
        const auto r = std::from_chars(token.text.data(), token.text.data() + token.text.size(), group);
        if (r.ec != std::errc() || r.ptr != token.text.data() + token.text.size() || groupSize(group) == 0)
            return error(token.column, "expected a group number from " + std::to_string(kFirstGroup) + " to " +
                                           std::to_string(kVisageGroup) + " after 'group', found '" +
                                           std::string(token.text) + "'");
        for (const FeaturePointInfo& info : allFeaturePoints())
            if (info.id.group == group)
                add(info.id, token);
    }

    void readIds(const Token& token)
    {
        const std::size_t dash = token.text.find('-');
        const auto first = parseId(token.text.substr(0, dash), token.column);
        if (!first)
            return;
        if (dash == std::string_view::npos)
            return add(*first, token);
        const int lastColumn = token.column + static_cast<int>(dash) + 1;
        const auto last = parseId(token.text.substr(dash + 1), lastColumn);
        if (!last)
            return;
        if (last->group != first->group)
            return error(lastColumn, "a range stays inside one group: '" + std::string(token.text) +
                                         "' goes from group " + std::to_string(first->group) + " to group " +
                                         std::to_string(last->group));
        if (last->index < first->index)
            return error(lastColumn, "the range '" + std::string(token.text) + "' ends before it starts");
        for (int index = first->index; index <= last->index; ++index)
            add({first->group, index}, token);
    }

    std::optional<FeaturePointId> parseId(std::string_view text, int column)
    {
        const auto id = parseFeaturePointId(text);
        if (!id) {
            error(column, "expected a feature point id such as 8.3, a range such as 2.1-2.14 or 'group N', found '" +
                              std::string(text) + "'");
            return std::nullopt;
        }
        if (!findFeaturePoint(*id)) {
            error(column, "unknown feature point " + std::string(text) + " (groups 2 to 11, and visage's 12)");
            return std::nullopt;
        }
        return id;
    }

    void add(FeaturePointId id, const Token& token)
    {
        if (!m_ids.insert(id).second)
            warning(token.column, formatFeaturePointId(id) + " is listed twice");
    }

    void error(int column, std::string message) { report(Severity::Error, column, std::move(message)); }
    void warning(int column, std::string message) { report(Severity::Warning, column, std::move(message)); }
    void report(Severity severity, int column, std::string message)
    {
        m_result.diagnostics.push_back({severity, m_path, m_line, m_line > 0 ? column : 0, std::move(message)});
    }

    std::string_view m_text;
    const std::string& m_path;
    ProfileReadResult m_result;
    std::set<FeaturePointId> m_ids;
    int m_line = 0;
    bool m_nameSeen = false;
    bool m_descriptionSeen = false;
};

std::vector<FeaturePointId> idsOf(std::initializer_list<std::pair<int, std::pair<int, int>>> ranges)
{
    std::set<FeaturePointId> ids;
    for (const auto& [group, range] : ranges)
        for (int index = range.first; index <= range.second; ++index)
            ids.insert({group, index});
    return {ids.begin(), ids.end()};
}

}  // namespace

bool PointProfile::isRequired(FeaturePointId id) const
{
    return std::binary_search(required.begin(), required.end(), id);
}

PointProfile PointProfile::allStandard()
{
    PointProfile profile;
    profile.name = "All 84 MPEG-4 points";
    profile.description = "Every standard feature point, groups 2 to 11";
    for (const FeaturePointInfo& info : standardFeaturePoints())
        profile.required.push_back(info.id);
    return profile;
}

const std::vector<FeaturePointId>& fmcCorrespondencePoints()
{
    // Facts file 4.3: visage's setNormFactors, "normalizing = 1" standard points, plus the primary FAPU inputs
    // (3.5, 3.6). The FAPU fallbacks 3.13 and 3.14 are read only when a primary is missing, so they are left out.
    static const std::vector<FeaturePointId> points = idsOf({
        {2, {1, 14}},
        {3, {1, 8}},
        {3, {11, 12}},
        {4, {1, 6}},
        {5, {1, 4}},
        {8, {1, 8}},
        {9, {1, 3}},
        {9, {6, 7}},
        {9, {15, 15}},
        {10, {7, 10}},
        {11, {1, 3}},
    });
    return points;
}

bool fmcUses(FeaturePointId id)
{
    const auto& points = fmcCorrespondencePoints();
    return std::binary_search(points.begin(), points.end(), id);
}

ProfileReadResult readProfile(std::string_view text, const std::string& path)
{
    return ProfileReader(text, path).run();
}

ProfileReadResult readProfileFile(const std::string& path)
{
    std::error_code ec;
    std::string failure;
    if (std::filesystem::is_directory(path, ec)) {
        failure = "is a folder, not a file";
    } else {
        std::ifstream in(path, std::ios::binary);
        if (in) {
            std::ostringstream text;
            text << in.rdbuf();
            if (!in.bad())
                return readProfile(text.str(), path);
        }
        failure = errno != 0 ? std::generic_category().message(errno) : std::string("read failed");
    }
    ProfileReadResult result;
    result.diagnostics.push_back({Severity::Error, path, 0, 0, "cannot read the profile: " + failure});
    return result;
}

}  // namespace fdp
