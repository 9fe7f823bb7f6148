#include "fdp_file.h"
#include "fdp_tokens.h"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fdp {
namespace {

using namespace tokens;
using Severity = FdpDiagnostic::Severity;

// visage treats a point whose three coordinates are all below this as "not defined".
constexpr float kUndefinedBelow = -9999.0f;

const char* const kAxisNames[3] = {"x", "y", "z"};

struct LipListState {
    const char* countKeyword;  // "NUL"
    const char* entryKeyword;  // "UL"
    bool started = false;
    int declared = 0;
    int line = 0;
    int column = 0;
};

class Reader {
public:
    Reader(std::string_view text, const std::string& path) : m_text(text), m_path(path) {}

    ReadResult run();

private:
    void readLine(std::string_view raw);
    void readHeader(std::string_view content, const std::vector<Token>& tokens);
    void readPoint(std::string_view content, const std::vector<Token>& tokens);
    void readKeyword(std::string_view content, const std::vector<Token>& tokens);
    void readLipCount(std::string_view content, const std::vector<Token>& tokens, LipListState& state,
                      std::vector<LipVertex>& list);
    void readLipEntry(std::string_view content, const std::vector<Token>& tokens, const LipListState& state,
                      std::vector<LipVertex>& list);
    bool readCoordinates(std::string_view content, const std::vector<Token>& tokens, std::size_t first, Position& out);
    void checkLipCount(const LipListState& state, const std::vector<LipVertex>& list);

    void warn(int column, std::string message) { add(Severity::Warning, column, std::move(message)); }
    // Reports an error about the current line and drops it.
    void fail(int column, std::string message)
    {
        add(Severity::Error, column, std::move(message));
        drop();
    }
    void drop() { m_result.dropped.push_back({m_line, std::string(m_raw)}); }
    void add(Severity severity, int column, std::string message)
    {
        m_result.diagnostics.push_back({severity, m_path, m_line, column, std::move(message)});
    }
    static int endColumn(std::string_view content) { return static_cast<int>(trimRight(content).size()) + 1; }

    std::string_view m_text;
    const std::string& m_path;
    ReadResult m_result;
    int m_line = 0;
    std::string_view m_raw;
    bool m_headerSeen = false;
    bool m_notFdp = false;  // binary data before the header: nothing more is read
    bool m_oldFormatReported = false;
    std::vector<int> m_pointLine;  // line of each entry of m_result.file.points
    LipListState m_upper{"NUL", "UL"};
    LipListState m_lower{"NLL", "LL"};
};

ReadResult Reader::run()
{
    std::string_view rest = m_text;
    if (rest.substr(0, 3) == "\xEF\xBB\xBF")
        rest.remove_prefix(3);
    if (rest.substr(0, 2) == "\xFF\xFE" || rest.substr(0, 2) == "\xFE\xFF") {
        m_line = 1;
        add(Severity::Error, 1, "the file is UTF-16 text; an .fdp file is plain text: save it as UTF-8 or ASCII");
        m_result.loaded = false;
        return std::move(m_result);
    }
    while (!rest.empty() && !m_notFdp) {
        const std::size_t nl = rest.find('\n');
        std::string_view raw = rest.substr(0, nl);
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        if (!raw.empty() && raw.back() == '\r')
            raw.remove_suffix(1);
        ++m_line;
        m_raw = raw;
        readLine(raw);
    }
    checkLipCount(m_upper, m_result.file.upperLip);
    checkLipCount(m_lower, m_result.file.lowerLip);
    // The count checks run at the end; report in line order all the same.
    std::stable_sort(m_result.diagnostics.begin(), m_result.diagnostics.end(),
                     [](const FdpDiagnostic& a, const FdpDiagnostic& b) { return a.line < b.line; });
    if (!m_headerSeen && !m_notFdp) {
        m_line = 0;
        add(Severity::Error, 0, "no header line: this is not an .fdp file (expected \"1.0 <name> 0 0 0 0 0 0\")");
        m_result.loaded = false;
    }
    return std::move(m_result);
}

void Reader::readLine(std::string_view raw)
{
    if (const std::size_t bad = firstControlByte(raw); bad != std::string_view::npos) {
        const int column = static_cast<int>(bad) + 1;
        if (!m_headerSeen) {
            add(Severity::Error, column,
                "binary data (byte " + hexByte(raw[bad]) +
                    ") where the header line \"1.0 <name> 0 0 0 0 0 0\" was expected: this is not an .fdp file");
            m_result.loaded = false;
            m_notFdp = true;
            return;
        }
        fail(column, "binary data (byte " + hexByte(raw[bad]) +
                         ") in the line; expected a point \"<group>.<index> x y z <surface>.<vertex>\" or NUL, UL, "
                         "NLL, LL");
        return;
    }
    const std::string_view trimmed = trimRight(raw);
    std::size_t first = 0;
    while (first < trimmed.size() && isBlank(trimmed[first]))
        ++first;
    if (first == trimmed.size())
        return;
    if (trimmed[first] == '#') {
        const std::string_view comment = trimmed.substr(first);
        if (auto record = parseSurfaceRecord(comment))
            m_result.file.surfaces.push_back(std::move(*record));
        else
            m_result.file.comments.emplace_back(comment);
        return;
    }
    std::string_view content = trimmed;
    const std::size_t hash = content.find('#');
    if (hash != std::string_view::npos) {
        warn(static_cast<int>(hash) + 1, "text after '#' is ignored; visage skips the whole line");
        content = trimRight(content.substr(0, hash));
    }
    const std::vector<Token> tokens = tokenize(content);
    if (!m_headerSeen) {
        readHeader(content, tokens);
        return;
    }
    const char lead = tokens.front().text.front();
    if ((lead >= 'A' && lead <= 'Z') || (lead >= 'a' && lead <= 'z'))
        readKeyword(content, tokens);
    else
        readPoint(content, tokens);
}

void Reader::readHeader(std::string_view content, const std::vector<Token>& tokens)
{
    m_headerSeen = true;
    // A file that starts with a point line has lost its header; keep its points rather than its first line.
    if (tokens.size() >= 4 && tokens.size() <= 5) {
        const auto id = parseFeaturePointId(tokens[0].text);
        float ignored = 0.0f;
        if (id && findFeaturePoint(*id) && parseFloat(tokens[1].text, ignored) == NumberStatus::Ok) {
            add(Severity::Error, 1, "missing header line (expected \"1.0 <name> 0 0 0 0 0 0\" before the points)");
            readPoint(content, tokens);
            return;
        }
    }
    FdpFile& file = m_result.file;
    file.version = std::string(tokens[0].text);
    file.headerRest =
        tokens.size() > 1 ? std::string(content.substr(static_cast<std::size_t>(tokens[1].column - 1))) : std::string();
    float version = 0.0f;
    if (parseFloat(tokens[0].text, version) != NumberStatus::Ok || version != 1.0f)
        warn(tokens[0].column, "version '" + file.version + "' is not 1.0; visage refuses such a file");
}

bool Reader::readCoordinates(std::string_view content, const std::vector<Token>& tokens, std::size_t first,
                             Position& out)
{
    float* axes[3] = {&out.x, &out.y, &out.z};
    for (std::size_t k = 0; k < 3; ++k) {
        const std::size_t t = first + k;
        const std::string axis = kAxisNames[k];
        if (t >= tokens.size()) {
            fail(endColumn(content), "expected the " + axis + " coordinate, found the end of the line");
            return false;
        }
        switch (parseFloat(tokens[t].text, *axes[k])) {
            case NumberStatus::Ok: break;
            case NumberStatus::NotANumber:
                fail(tokens[t].column,
                     "expected a number for the " + axis + " coordinate, found '" + std::string(tokens[t].text) + "'");
                return false;
            case NumberStatus::OutOfRange:
                fail(tokens[t].column,
                     "the " + axis + " coordinate '" + std::string(tokens[t].text) + "' is out of range for a float");
                return false;
            case NumberStatus::NotFinite:
                fail(tokens[t].column,
                     "the " + axis + " coordinate '" + std::string(tokens[t].text) + "' is not a finite number");
                return false;
        }
    }
    return true;
}

void Reader::readPoint(std::string_view content, const std::vector<Token>& tokens)
{
    const auto id = parseFeaturePointId(tokens[0].text);
    if (!id) {
        fail(tokens[0].column,
             "expected a feature point id <group>.<index> such as 8.10, found '" + std::string(tokens[0].text) + "'");
        return;
    }
    FeaturePoint point;
    point.group = id->group;
    point.index = id->index;
    if (!readCoordinates(content, tokens, 1, point.position))
        return;
    bool positionOnly = tokens.size() == 4;
    if (!positionOnly) {
        const auto sv = parseSurfaceVertex(tokens[4].text);
        if (!sv) {
            fail(tokens[4].column,
                 "expected <surface>.<vertex>, two integers such as 0.21, found '" + std::string(tokens[4].text) + "'");
            return;
        }
        if (tokens.size() > 5) {
            fail(tokens[5].column, "unexpected '" + std::string(tokens[5].text) +
                                       "' after the surface.vertex; expected the end of the line");
            return;
        }
        if (sv->surface >= 0) {
            point.surface = sv->surface;
            point.vertex = sv->vertex;
        }
    }
    const std::string name = formatFeaturePointId(*id);
    if (!findFeaturePoint(*id)) {
        warn(tokens[0].column, "unknown feature point " + name + " (groups 2 to 12 only); the line is ignored");
        drop();
        return;
    }
    const Position& p = point.position;
    if (p.x < kUndefinedBelow && p.y < kUndefinedBelow && p.z < kUndefinedBelow)
        return;
    if (positionOnly) {
        m_result.file.oldFormat = true;
        if (!m_oldFormatReported) {
            m_oldFormatReported = true;
            warn(endColumn(content),
                 "old format: " + name + " has a position but no <surface>.<vertex>; the points need re-indexing");
        }
    }
    auto& points = m_result.file.points;
    const auto it = std::find_if(points.begin(), points.end(), [&](const FeaturePoint& q) { return q.id() == *id; });
    if (it != points.end()) {
        const auto i = static_cast<std::size_t>(it - points.begin());
        warn(tokens[0].column,
             "feature point " + name + " is defined again; this line replaces line " + std::to_string(m_pointLine[i]));
        points.erase(it);
        m_pointLine.erase(m_pointLine.begin() + static_cast<std::ptrdiff_t>(i));
    }
    points.push_back(point);
    m_pointLine.push_back(m_line);
}

void Reader::readKeyword(std::string_view content, const std::vector<Token>& tokens)
{
    const std::string_view keyword = tokens[0].text;
    FdpFile& file = m_result.file;
    if (keyword == "NUL")
        readLipCount(content, tokens, m_upper, file.upperLip);
    else if (keyword == "NLL")
        readLipCount(content, tokens, m_lower, file.lowerLip);
    else if (keyword == "UL")
        readLipEntry(content, tokens, m_upper, file.upperLip);
    else if (keyword == "LL")
        readLipEntry(content, tokens, m_lower, file.lowerLip);
    else
        fail(tokens[0].column, "unknown keyword '" + std::string(keyword) + "'; expected NUL, UL, NLL or LL");
}

void Reader::readLipCount(std::string_view content, const std::vector<Token>& tokens, LipListState& state,
                          std::vector<LipVertex>& list)
{
    const std::string keyword = state.countKeyword;
    if (tokens.size() < 2) {
        fail(endColumn(content), "expected the number of vertices after " + keyword + ", found the end of the line");
        return;
    }
    const auto count = parseCount(tokens[1].text);
    if (!count) {
        fail(tokens[1].column,
             "expected the number of vertices after " + keyword + ", found '" + std::string(tokens[1].text) + "'");
        return;
    }
    if (tokens.size() > 2) {
        fail(tokens[2].column, "unexpected '" + std::string(tokens[2].text) + "' after the count");
        return;
    }
    if (state.started) {
        checkLipCount(state, list);
        warn(tokens[0].column, "second " + keyword + "; it replaces the list of line " + std::to_string(state.line));
        list.clear();
    }
    state.started = true;
    state.declared = *count;
    state.line = m_line;
    state.column = tokens[1].column;
}

void Reader::readLipEntry(std::string_view content, const std::vector<Token>& tokens, const LipListState& state,
                          std::vector<LipVertex>& list)
{
    const std::string keyword = state.entryKeyword;
    if (!state.started) {
        fail(tokens[0].column,
             keyword + " before " + state.countKeyword + "; expected \"" + state.countKeyword + " <count>\" first");
        return;
    }
    LipVertex lip;
    std::size_t svToken = 1;
    if (tokens.size() == 2) {
        lip.hasPosition = false;  // the old form "UL s.v"
    } else {
        if (!readCoordinates(content, tokens, 1, lip.position))
            return;
        svToken = 4;
        if (tokens.size() <= svToken) {
            fail(endColumn(content), "expected <surface>.<vertex> after the z coordinate, found the end of the line");
            return;
        }
    }
    const auto sv = parseSurfaceVertex(tokens[svToken].text);
    if (!sv) {
        fail(tokens[svToken].column, "expected <surface>.<vertex>, two integers such as 0.21, found '" +
                                         std::string(tokens[svToken].text) + "'");
        return;
    }
    if (tokens.size() > svToken + 1) {
        fail(tokens[svToken + 1].column, "unexpected '" + std::string(tokens[svToken + 1].text) +
                                             "' after the surface.vertex; expected the end of the line");
        return;
    }
    if (sv->surface < 0) {
        warn(tokens[svToken].column, keyword + " with a negative surface is ignored");
        drop();
        return;
    }
    lip.surface = sv->surface;
    lip.vertex = sv->vertex;
    list.push_back(lip);
}

void Reader::checkLipCount(const LipListState& state, const std::vector<LipVertex>& list)
{
    if (!state.started || static_cast<std::size_t>(state.declared) == list.size())
        return;
    m_result.diagnostics.push_back({Severity::Warning, m_path, state.line, state.column,
                                    std::string(state.countKeyword) + " says " + std::to_string(state.declared) +
                                        " but " + std::to_string(list.size()) + " " + state.entryKeyword +
                                        " lines were read"});
}

std::string errnoText(int error) { return std::generic_category().message(error); }

}  // namespace

ReadResult readFdp(std::string_view text, const std::string& path) { return Reader(text, path).run(); }

ReadResult readFdpFile(const std::string& path)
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
                return readFdp(text.str(), path);
        }
        failure = errno != 0 ? errnoText(errno) : std::string("read failed");
    }
    ReadResult result;
    result.loaded = false;
    result.diagnostics.push_back({Severity::Error, path, 0, 0, "cannot read the file: " + failure});
    return result;
}

}  // namespace fdp
