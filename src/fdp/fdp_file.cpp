#include "fdp_file.h"

#include "fdp/vertex_ref.h"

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

bool isBlank(char ch) { return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\f' || ch == '\v'; }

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

// "# surface <index> <vertexCount> <name>": two counts then the rest of the line (possibly empty) as the name.
constexpr std::string_view kSurfaceRecordPrefix = "# surface ";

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

void appendPosition(std::string& out, const Position& p)
{
    out += formatFloat(p.x);
    out += ' ';
    out += formatFloat(p.y);
    out += ' ';
    out += formatFloat(p.z);
}

void appendLipList(std::string& out, const char* countKeyword, const char* entryKeyword,
                   const std::vector<LipVertex>& list)
{
    std::vector<const LipVertex*> written;
    for (const LipVertex& lip : list)
        if (lip.surface >= 0 && lip.vertex >= 0)
            written.push_back(&lip);
    if (written.empty())
        return;
    out += countKeyword;
    out += "  " + std::to_string(written.size()) + '\n';
    for (const LipVertex* lip : written) {
        out += entryKeyword;
        out += "  ";
        if (lip->hasPosition) {
            appendPosition(out, lip->position);
            out += ' ';
        }
        out += std::to_string(lip->surface) + '.' + std::to_string(lip->vertex) + '\n';
    }
}

bool finite(const Position& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string errnoText(int error) { return std::generic_category().message(error); }

bool writeAll(int fd, std::string_view data)
{
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}

}  // namespace

const FeaturePoint* FdpFile::find(FeaturePointId id) const
{
    const auto it = std::find_if(points.begin(), points.end(), [&](const FeaturePoint& p) { return p.id() == id; });
    return it == points.end() ? nullptr : &*it;
}

bool FdpFile::samePoints(const FdpFile& other) const
{
    if (points.size() != other.points.size() || upperLip != other.upperLip || lowerLip != other.lowerLip)
        return false;
    return std::all_of(points.begin(), points.end(), [&other](const FeaturePoint& p) {
        const FeaturePoint* q = other.find(p.id());
        return q && *q == p;
    });
}

std::string FdpDiagnostic::format() const
{
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ':' + std::to_string(line);
        if (column > 0)
            out += ':' + std::to_string(column);
    }
    out += severity == Severity::Error ? ": error: " : ": warning: ";
    out += message;
    return out;
}

bool ReadResult::hasErrors() const
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const FdpDiagnostic& d) { return d.severity == Severity::Error; });
}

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

std::string writeFdp(const FdpFile& file, std::string_view defaultName)
{
    std::string out = "# FDP file, created by fdpedit.\n";
    for (const FdpFile::SurfaceRecord& record : file.surfaces) {
        std::string name = record.name;
        std::replace(name.begin(), name.end(), '\n', ' ');
        std::replace(name.begin(), name.end(), '\r', ' ');
        out +=
            std::string(kSurfaceRecordPrefix) + std::to_string(record.index) + ' ' + std::to_string(record.vertexCount);
        const std::string_view trimmed = trimRight(name);
        if (!trimmed.empty()) {
            out += ' ';
            out += trimmed;
        }
        out += '\n';
    }
    for (const std::string& comment : file.comments) {
        std::string line = comment;
        std::replace(line.begin(), line.end(), '\n', ' ');
        std::replace(line.begin(), line.end(), '\r', ' ');
        if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] != '#')
            line = "# " + line;
        if (line.compare(line.find('#'), 10, "# FDP file") == 0)
            continue;
        // Records come from `surfaces` alone; a stale copy among the comments would contradict them.
        if (parseSurfaceRecord(trimRight(std::string_view(line).substr(line.find('#')))))
            continue;
        out += line + '\n';
    }
    out += file.version.empty() ? std::string("1.0") : file.version;
    out += ' ';
    if (file.headerRest.empty()) {
        out += defaultName.empty() ? std::string_view("untitled") : defaultName;
        out += " 0 0 0 0 0 0";
    } else {
        out += file.headerRest;
    }
    out += '\n';

    std::vector<const FeaturePoint*> points;
    for (const FeaturePoint& p : file.points)
        points.push_back(&p);
    // Catalogue order; ids outside the catalogue (only possible in a model built by code) go last.
    std::stable_sort(points.begin(), points.end(), [](const FeaturePoint* a, const FeaturePoint* b) {
        const unsigned ia = static_cast<unsigned>(catalogueIndex(a->id()));
        const unsigned ib = static_cast<unsigned>(catalogueIndex(b->id()));
        return ia != ib ? ia < ib : a->id() < b->id();
    });
    for (const FeaturePoint* p : points) {
        out += "    " + formatFeaturePointId(p->id()) + ' ';
        appendPosition(out, p->position);
        if (p->surface >= 0 && p->vertex >= 0)
            out += ' ' + std::to_string(p->surface) + '.' + std::to_string(p->vertex);
        out += '\n';
    }
    appendLipList(out, "NUL", "UL", file.upperLip);
    appendLipList(out, "NLL", "LL", file.lowerLip);
    return out;
}

bool writeFdpFile(const FdpFile& file, const std::string& path, std::string* error)
{
    const auto setError = [&](std::string message) {
        if (error)
            *error = std::move(message);
        return false;
    };
    for (const FeaturePoint& p : file.points)
        if (!finite(p.position))
            return setError("feature point " + formatFeaturePointId(p.id()) + " has a coordinate that is not a number");
    for (const auto* list : {&file.upperLip, &file.lowerLip})
        for (const LipVertex& lip : *list)
            if (lip.hasPosition && !finite(lip.position))
                return setError("a lip vertex has a coordinate that is not a number");

    namespace fs = std::filesystem;
    const fs::path target(path);
    if (target.filename().empty())
        return setError("cannot save to '" + path + "': the path names no file");
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string text = writeFdp(file, target.stem().string());

    // The temporary sits next to the target so the rename stays inside one file system and is atomic.
    static std::atomic<unsigned> counter{0};
    fs::path temporary;
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temporary = folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + '-' +
                              std::to_string(counter++));
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0)
        return setError("cannot save '" + path + "': cannot create a file in '" + folder.string() +
                        "': " + errnoText(errno));

    struct stat existing {};
    if (::stat(target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
        ::fchmod(fd, existing.st_mode & 07777);

    std::string failure;
    if (!writeAll(fd, text))
        failure = "cannot write: " + errnoText(errno);
    else if (::fsync(fd) != 0)
        failure = "cannot flush to disk: " + errnoText(errno);
    if (::close(fd) != 0 && failure.empty())
        failure = "cannot close: " + errnoText(errno);
    if (failure.empty() && ::rename(temporary.c_str(), target.c_str()) != 0)
        failure = "cannot replace the file: " + errnoText(errno);
    if (!failure.empty()) {
        ::unlink(temporary.c_str());
        return setError("cannot save '" + path + "': " + failure);
    }
    // Make the rename itself durable; a failure here cannot undo the save, so it is not reported.
    const int dirFd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        ::fsync(dirFd);
        ::close(dirFd);
    }
    return true;
}

}  // namespace fdp
