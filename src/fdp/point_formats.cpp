#include "fdp/point_formats.h"

#include "fdp/json_text.h"
#include "fdp/vertex_ref.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

namespace fdp {

namespace {

// Shortest text that reads back to the same float ("2.5", "-6", "0.1").
std::string number(float value)
{
    if (!std::isfinite(value))
        return "0";
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string xmlAttribute(std::string_view s)
{
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\n': out += "&#10;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csvCell(std::string_view s)
{
    if (s.find_first_of(",\"\n\r") == std::string_view::npos)
        return std::string(s);
    std::string out = "\"";
    for (const char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::vector<FeaturePoint> sortedPoints(const FdpFile& file)
{
    std::vector<FeaturePoint> points = file.points;
    std::stable_sort(points.begin(), points.end(), [](const FeaturePoint& a, const FeaturePoint& b) {
        const int ia = catalogueIndex(a.id()), ib = catalogueIndex(b.id());
        if (ia != ib)
            return (ia < 0 ? std::numeric_limits<int>::max() : ia) < (ib < 0 ? std::numeric_limits<int>::max() : ib);
        return a.id() < b.id();
    });
    return points;
}

std::string surfaceName(std::span<const FdpFile::SurfaceRecord> surfaces, int index)
{
    for (const FdpFile::SurfaceRecord& r : surfaces)
        if (r.index == index)
            return r.name;
    return {};
}

std::string exportJson(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                       std::string_view modelName)
{
    std::string out = "{\n  \"format\": \"fdpedit-points\",\n  \"version\": 1,\n  \"model\": " + jsonString(modelName) +
                      ",\n  \"surfaces\": [";
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        out += i ? ",\n    " : "\n    ";
        out += "{\"index\": " + std::to_string(surfaces[i].index) + ", \"name\": " + jsonString(surfaces[i].name) +
               ", \"vertexCount\": " + std::to_string(surfaces[i].vertexCount) + "}";
    }
    out += surfaces.empty() ? "],\n  \"points\": [" : "\n  ],\n  \"points\": [";
    const std::vector<FeaturePoint> points = sortedPoints(file);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const FeaturePoint& p = points[i];
        out += i ? ",\n    " : "\n    ";
        out += "{\"id\": " + jsonString(formatFeaturePointId(p.id())) + ", \"position\": [" + number(p.position.x) +
               ", " + number(p.position.y) + ", " + number(p.position.z) + "]";
        if (!p.positionOnly())
            out += ", \"surface\": " + std::to_string(p.surface) +
                   ", \"surfaceName\": " + jsonString(surfaceName(surfaces, p.surface)) +
                   ", \"vertex\": " + std::to_string(p.vertex);
        out += "}";
    }
    out += points.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

std::string exportCsv(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces)
{
    std::string out = "id,x,y,z,surface,surface_name,vertex\n";
    for (const FeaturePoint& p : sortedPoints(file)) {
        out += formatFeaturePointId(p.id()) + ',' + number(p.position.x) + ',' + number(p.position.y) + ',' +
               number(p.position.z) + ',';
        if (!p.positionOnly())
            out += std::to_string(p.surface) + ',' + csvCell(surfaceName(surfaces, p.surface)) + ',' +
                   std::to_string(p.vertex);
        else
            out += ",,";
        out += '\n';
    }
    return out;
}

std::string exportPp(const FdpFile& file, std::string_view modelName)
{
    std::string out = "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n  <DataFileName name=\"" +
                      xmlAttribute(modelName) + "\"/>\n  <templateName name=\"MPEG-4 FDP\"/>\n </DocumentData>\n";
    for (const FeaturePoint& p : sortedPoints(file))
        out += " <point x=\"" + number(p.position.x) + "\" y=\"" + number(p.position.y) + "\" z=\"" +
               number(p.position.z) + "\" active=\"1\" name=\"" + formatFeaturePointId(p.id()) + "\"/>\n";
    return out + "</PickedPoints>\n";
}

std::string exportLjson(const FdpFile& file)
{
    // Every standard point in catalogue order (undefined ones null), then the defined group-12 points, so a
    // point's place in "points" says which feature point it is.
    std::vector<FeaturePointId> ids;
    for (const FeaturePointInfo& info : standardFeaturePoints())
        ids.push_back(info.id);
    for (const FeaturePoint& p : sortedPoints(file))
        if (!findFeaturePoint(p.id()) || !findFeaturePoint(p.id())->standard)
            ids.push_back(p.id());
    std::string points, labels;
    std::map<int, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const FeaturePoint* p = file.find(ids[i]);
        points += i ? ",\n      " : "\n      ";
        points += p ? "[" + number(p->position.x) + ", " + number(p->position.y) + ", " + number(p->position.z) + "]"
                    : std::string("[null, null, null]");
        groups[ids[i].group].push_back(i);
    }
    bool first = true;
    for (const auto& [group, mask] : groups) {
        labels += first ? "\n    " : ",\n    ";
        first = false;
        labels += "{\"label\": \"group " + std::to_string(group) + "\", \"mask\": [";
        for (std::size_t k = 0; k < mask.size(); ++k)
            labels += (k ? ", " : "") + std::to_string(mask[k]);
        labels += "]}";
    }
    return "{\n  \"version\": 2,\n  \"labels\": [" + labels + "\n  ],\n  \"landmarks\": {\n    \"points\": [" + points +
           "\n    ],\n    \"connectivity\": []\n  }\n}\n";
}

std::string exportXface(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                        std::string_view modelName)
{
    std::string out =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<xfdp>\n  <head>\n    <file version=\"0.2\"/>\n"
        "  </head>\n  <source>\n    <entity alias=\"Rest\" category=\"Expression\">\n      <mesh file=\"" +
        xmlAttribute(modelName) + "\" format=\"wrl\"/>\n    </entity>\n  </source>\n";
    for (const FeaturePoint& p : sortedPoints(file)) {
        if (p.positionOnly())
            continue;  // Xface names a control vertex, never a bare position
        out += "  <fdp name=\"" + formatFeaturePointId(p.id()) + "\" index=\"" + std::to_string(p.vertex) +
               "\" affects=\"" + xmlAttribute(surfaceName(surfaces, p.surface)) + "\">\n    <indices>" +
               std::to_string(p.vertex) + "</indices>\n  </fdp>\n";
    }
    return out + "</xfdp>\n";
}

// --- import -------------------------------------------------------------------------------------------------

struct Reader {
    std::string_view text;
    const std::string& path;
    PointImportResult& result;

    std::pair<int, int> lineColumn(std::size_t offset) const
    {
        int line = 1, column = 1;
        for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        return {line, column};
    }
    void error(std::size_t offset, std::string message,
               FdpDiagnostic::Severity severity = FdpDiagnostic::Severity::Error)
    {
        const auto [line, column] = lineColumn(offset);
        result.diagnostics.push_back({severity, path, line, column, std::move(message)});
    }
    // Checks the id and duplicates; adds the point when both are fine.
    void add(ImportedPoint point, std::string_view idText, std::size_t offset)
    {
        const auto [line, column] = lineColumn(offset);
        point.line = line;
        point.column = column;
        const std::optional<FeaturePointId> id = parseFeaturePointId(idText);
        if (!id || !findFeaturePoint(*id)) {
            error(offset, "unknown feature point '" + std::string(idText) + "'");
            return;
        }
        point.id = *id;
        for (const ImportedPoint& other : result.points)
            if (other.id == *id) {
                error(offset,
                      "feature point " + std::string(idText) + " again (first at line " + std::to_string(other.line) +
                          "); this one is ignored",
                      FdpDiagnostic::Severity::Warning);
                return;
            }
        result.points.push_back(std::move(point));
    }
};

std::optional<float> parseFloat(std::string_view s)
{
    float value = 0.0f;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<int> parseIndex(std::string_view s)
{
    int value = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty() || value < 0)
        return std::nullopt;
    return value;
}

// A small JSON value tree, enough for the documented schema; offsets are kept for messages.
struct JsonValue {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    std::size_t offset = 0;
    double number = 0.0;
    bool boolean = false;
    std::string string;
    std::vector<JsonValue> items;
    // An object's members as two parallel lists: a std::pair holding the type being defined does not compile
    // with clang and libstdc++ 12 (the fuzz build).
    std::vector<std::string> memberNames;
    std::vector<JsonValue> memberValues;

    const JsonValue* member(std::string_view name) const
    {
        for (std::size_t i = 0; i < memberNames.size(); ++i)
            if (memberNames[i] == name)
                return &memberValues[i];
        return nullptr;
    }
};

class JsonParser {
public:
    explicit JsonParser(std::string_view text) : m_text(text) {}

    // On a syntax error returns nullopt with errorOffset/errorMessage set.
    std::optional<JsonValue> parseDocument()
    {
        JsonValue value;
        if (!parseValue(value, 0))
            return std::nullopt;
        skipSpace();
        if (m_pos != m_text.size()) {
            fail("unexpected text after the JSON value");
            return std::nullopt;
        }
        return value;
    }

    std::size_t errorOffset = 0;
    std::string errorMessage;

private:
    // Always false, so a parse step can `return fail(...)`.
    bool fail(std::string message)
    {
        errorOffset = m_pos;
        errorMessage = std::move(message);
        return false;
    }
    void skipSpace()
    {
        while (m_pos < m_text.size() &&
               (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\n' || m_text[m_pos] == '\r'))
            ++m_pos;
    }
    bool literal(std::string_view word)
    {
        if (m_text.substr(m_pos, word.size()) != word)
            return false;
        m_pos += word.size();
        return true;
    }
    bool parseString(std::string& out)
    {
        ++m_pos;  // the opening quote
        while (m_pos < m_text.size() && m_text[m_pos] != '"') {
            char c = m_text[m_pos];
            if (static_cast<unsigned char>(c) < 0x20)
                return fail("control character in a string");
            if (c == '\\') {
                if (++m_pos >= m_text.size())
                    break;
                switch (m_text[m_pos]) {
                    case '"': c = '"'; break;
                    case '\\': c = '\\'; break;
                    case '/': c = '/'; break;
                    case 'b': c = '\b'; break;
                    case 'f': c = '\f'; break;
                    case 'n': c = '\n'; break;
                    case 'r': c = '\r'; break;
                    case 't': c = '\t'; break;
                    case 'u': {
                        unsigned code = 0;
                        const std::string_view hex = m_text.substr(m_pos + 1, 4);
                        const auto [ptr, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), code, 16);
                        if (hex.size() != 4 || ec != std::errc() || ptr != hex.data() + 4)
                            return fail("bad \\u escape");
                        m_pos += 4;
                        // UTF-8 for the basic plane; surrogate pairs are kept as two 3-byte sequences.
                        if (code < 0x80) {
                            out += static_cast<char>(code);
                        } else if (code < 0x800) {
                            out += static_cast<char>(0xC0 | (code >> 6));
                            out += static_cast<char>(0x80 | (code & 0x3F));
                        } else {
                            out += static_cast<char>(0xE0 | (code >> 12));
                            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
                            out += static_cast<char>(0x80 | (code & 0x3F));
                        }
                        ++m_pos;
                        continue;
                    }
                    default: return fail("bad escape in a string");
                }
            }
            out += c;
            ++m_pos;
        }
        if (m_pos >= m_text.size())
            return fail("unterminated string");
        ++m_pos;
        return true;
    }
    bool parseValue(JsonValue& value, int depth)
    {
        skipSpace();
        value.offset = m_pos;
        if (depth > 64)
            return fail("nested too deeply");
        if (m_pos >= m_text.size())
            return fail("expected a value, found the end of the file");
        const char c = m_text[m_pos];
        if (c == '{') {
            value.type = JsonValue::Type::Object;
            ++m_pos;
            skipSpace();
            if (m_pos < m_text.size() && m_text[m_pos] == '}') {
                ++m_pos;
                return true;
            }
            while (true) {
                skipSpace();
                if (m_pos >= m_text.size() || m_text[m_pos] != '"')
                    return fail("expected a member name in quotes");
                std::string key;
                if (!parseString(key))
                    return false;
                skipSpace();
                if (m_pos >= m_text.size() || m_text[m_pos] != ':')
                    return fail("expected ':' after the member name");
                ++m_pos;
                JsonValue member;
                if (!parseValue(member, depth + 1))
                    return false;
                value.memberNames.push_back(std::move(key));
                value.memberValues.push_back(std::move(member));
                skipSpace();
                if (m_pos < m_text.size() && m_text[m_pos] == ',') {
                    ++m_pos;
                    continue;
                }
                if (m_pos < m_text.size() && m_text[m_pos] == '}') {
                    ++m_pos;
                    return true;
                }
                return fail("expected ',' or '}' in an object");
            }
        }
        if (c == '[') {
            value.type = JsonValue::Type::Array;
            ++m_pos;
            skipSpace();
            if (m_pos < m_text.size() && m_text[m_pos] == ']') {
                ++m_pos;
                return true;
            }
            while (true) {
                JsonValue item;
                if (!parseValue(item, depth + 1))
                    return false;
                value.items.push_back(std::move(item));
                skipSpace();
                if (m_pos < m_text.size() && m_text[m_pos] == ',') {
                    ++m_pos;
                    continue;
                }
                if (m_pos < m_text.size() && m_text[m_pos] == ']') {
                    ++m_pos;
                    return true;
                }
                return fail("expected ',' or ']' in an array");
            }
        }
        if (c == '"') {
            value.type = JsonValue::Type::String;
            return parseString(value.string);
        }
        if (literal("true") || literal("false")) {
            value.type = JsonValue::Type::Bool;
            value.boolean = m_text[value.offset] == 't';
            return true;
        }
        if (literal("null"))
            return true;
        std::size_t end = m_pos;
        while (end < m_text.size() && std::string_view("+-0123456789.eE").find(m_text[end]) != std::string_view::npos)
            ++end;
        const std::string_view digits = m_text.substr(m_pos, end - m_pos);
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value.number);
        if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size())
            return fail("expected a value");
        value.type = JsonValue::Type::Number;
        m_pos = end;
        return true;
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
};

void importJson(Reader& reader)
{
    JsonParser parser(reader.text);
    const std::optional<JsonValue> document = parser.parseDocument();
    if (!document) {
        reader.error(parser.errorOffset, parser.errorMessage);
        return;
    }
    const JsonValue* points = document->type == JsonValue::Type::Object ? document->member("points") : nullptr;
    if (!points || points->type != JsonValue::Type::Array) {
        reader.error(document->offset, "expected an object with a \"points\" array (docs/point-formats.md)");
        return;
    }
    for (const JsonValue& item : points->items) {
        const JsonValue* id = item.member("id");
        if (item.type != JsonValue::Type::Object || !id || id->type != JsonValue::Type::String) {
            reader.error(item.offset, "a point needs an \"id\" string such as \"8.3\"");
            continue;
        }
        const JsonValue* position = item.member("position");
        if (!position || position->type != JsonValue::Type::Array || position->items.size() != 3 ||
            std::any_of(position->items.begin(), position->items.end(),
                        [](const JsonValue& v) { return v.type != JsonValue::Type::Number; })) {
            reader.error(position ? position->offset : item.offset,
                         "point " + id->string + " needs a \"position\" of three numbers");
            continue;
        }
        ImportedPoint point;
        point.position = {float(position->items[0].number), float(position->items[1].number),
                          float(position->items[2].number)};
        bool ok = true;
        for (const auto& [name, target] : {std::pair{"surface", &point.surface}, std::pair{"vertex", &point.vertex}}) {
            const JsonValue* v = item.member(name);
            if (!v || v->type == JsonValue::Type::Null)
                continue;
            if (v->type != JsonValue::Type::Number || v->number < 0 || v->number != std::floor(v->number) ||
                v->number > std::numeric_limits<int>::max()) {
                reader.error(v->offset, std::string("\"") + name + "\" must be a non-negative integer");
                ok = false;
            } else {
                *target = int(v->number);
            }
        }
        if (const JsonValue* name = item.member("surfaceName"); name && name->type == JsonValue::Type::String)
            point.surfaceName = name->string;
        if (ok)
            reader.add(std::move(point), id->string, id->offset);
    }
}

struct CsvCell {
    std::string text;
    std::size_t offset = 0;
};

// Splits one record starting at `pos`; advances `pos` past its line end. Quoted cells may hold commas and "".
std::vector<CsvCell> csvRecord(std::string_view text, std::size_t& pos, bool& unterminated)
{
    std::vector<CsvCell> cells;
    CsvCell cell{{}, pos};
    bool quoted = false;
    while (pos < text.size()) {
        const char c = text[pos];
        if (quoted) {
            if (c == '"' && pos + 1 < text.size() && text[pos + 1] == '"') {
                cell.text += '"';
                pos += 2;
                continue;
            }
            if (c == '"')
                quoted = false;
            else
                cell.text += c;
            ++pos;
            continue;
        }
        if (c == '"' && cell.text.empty()) {
            quoted = true;
        } else if (c == ',') {
            cells.push_back(std::move(cell));
            cell = {{}, pos + 1};
        } else if (c == '\n') {
            ++pos;
            break;
        } else if (c != '\r') {
            cell.text += c;
        }
        ++pos;
    }
    unterminated = quoted;
    cells.push_back(std::move(cell));
    for (CsvCell& c : cells) {
        c.text.erase(0, c.text.find_first_not_of(" \t"));
        c.text.erase(c.text.find_last_not_of(" \t") + 1);
    }
    return cells;
}

void importCsv(Reader& reader)
{
    std::size_t pos = 0;
    std::map<std::string, std::size_t> columns;
    bool haveHeader = false;
    while (pos < reader.text.size()) {
        const std::size_t start = pos;
        bool unterminated = false;
        const std::vector<CsvCell> cells = csvRecord(reader.text, pos, unterminated);
        if (unterminated) {
            reader.error(start, "a quoted cell is not closed");
            return;
        }
        if ((cells.size() == 1 && cells[0].text.empty()) || reader.text[start] == '#')
            continue;
        if (!haveHeader) {
            for (std::size_t i = 0; i < cells.size(); ++i)
                columns[cells[i].text] = i;
            for (const char* required : {"id", "x", "y", "z"})
                if (!columns.count(required)) {
                    reader.error(start, std::string("the header line has no '") + required +
                                            "' column (expected id,x,y,z[,surface,surface_name,vertex])");
                    return;
                }
            haveHeader = true;
            continue;
        }
        const auto cell = [&](const char* name) -> const CsvCell* {
            const auto it = columns.find(name);
            return it != columns.end() && it->second < cells.size() ? &cells[it->second] : nullptr;
        };
        ImportedPoint point;
        bool ok = true;
        float* coordinates[3] = {&point.position.x, &point.position.y, &point.position.z};
        const char* names[3] = {"x", "y", "z"};
        for (int k = 0; k < 3 && ok; ++k) {
            const CsvCell* c = cell(names[k]);
            const std::optional<float> v = c ? parseFloat(c->text) : std::nullopt;
            if (!v) {
                reader.error(c ? c->offset : start,
                             std::string("expected a number for ") + names[k] +
                                 (c ? ", found '" + c->text + "'" : std::string(", found none")));
                ok = false;
            } else {
                *coordinates[k] = *v;
            }
        }
        for (const auto& [name, target] : {std::pair{"surface", &point.surface}, std::pair{"vertex", &point.vertex}}) {
            const CsvCell* c = cell(name);
            if (!ok || !c || c->text.empty())
                continue;
            if (const std::optional<int> v = parseIndex(c->text)) {
                *target = *v;
            } else {
                reader.error(c->offset, std::string("expected a vertex or surface index for ") + name + ", found '" +
                                            c->text + "'");
                ok = false;
            }
        }
        if (const CsvCell* c = cell("surface_name"))
            point.surfaceName = c->text;
        if (ok)
            reader.add(std::move(point), cell("id") ? cell("id")->text : "", cell("id") ? cell("id")->offset : start);
    }
    if (!haveHeader)
        reader.error(0, "empty file: expected the header line id,x,y,z[,surface,surface_name,vertex]");
}

// MeshLab's .pp is XML with one <point x= y= z= active= name=/> per pick; only those elements are read.
void importPp(Reader& reader)
{
    const std::string_view text = reader.text;
    if (text.find("<PickedPoints") == std::string_view::npos) {
        reader.error(0, "not a MeshLab PickPoints file: no <PickedPoints> element");
        return;
    }
    std::size_t pos = 0;
    while ((pos = text.find("<point", pos)) != std::string_view::npos) {
        const std::size_t start = pos;
        pos += 6;
        if (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos])) && text[pos] != '/' &&
            text[pos] != '>')
            continue;  // <pointSomething>
        std::map<std::string, std::pair<std::string, std::size_t>> attributes;
        bool closed = false;
        while (pos < text.size()) {
            while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
                ++pos;
            if (pos < text.size() && (text[pos] == '/' || text[pos] == '>')) {
                closed = true;
                break;
            }
            const std::size_t nameStart = pos;
            while (pos < text.size() && (std::isalnum(static_cast<unsigned char>(text[pos])) || text[pos] == '_'))
                ++pos;
            const std::string name(text.substr(nameStart, pos - nameStart));
            if (name.empty() || pos + 1 >= text.size() || text[pos] != '=' ||
                (text[pos + 1] != '"' && text[pos + 1] != '\''))
                break;
            const char quote = text[pos + 1];
            const std::size_t valueStart = pos + 2;
            const std::size_t valueEnd = text.find(quote, valueStart);
            if (valueEnd == std::string_view::npos)
                break;
            attributes[name] = {std::string(text.substr(valueStart, valueEnd - valueStart)), valueStart};
            pos = valueEnd + 1;
        }
        if (!closed) {
            reader.error(pos < text.size() ? pos : start, "malformed <point> element: expected name=\"value\" or '/>'");
            continue;
        }
        const auto found = attributes.find("name");
        if (found == attributes.end()) {
            reader.error(start, "<point> has no name attribute (the feature point id, e.g. \"8.3\")");
            continue;
        }
        if (const auto active = attributes.find("active"); active != attributes.end() && active->second.first == "0") {
            reader.error(start, "point " + found->second.first + " is not active in MeshLab; ignored",
                         FdpDiagnostic::Severity::Warning);
            continue;
        }
        ImportedPoint point;
        bool ok = true;
        float* coordinates[3] = {&point.position.x, &point.position.y, &point.position.z};
        const char* names[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            const auto a = attributes.find(names[k]);
            const std::optional<float> v = a != attributes.end() ? parseFloat(a->second.first) : std::nullopt;
            if (!v) {
                reader.error(a != attributes.end() ? a->second.second : start,
                             std::string("<point> needs a number in ") + names[k]);
                ok = false;
                break;
            }
            *coordinates[k] = *v;
        }
        if (ok)
            reader.add(std::move(point), found->second.first, found->second.second);
    }
}

float distanceSquared(const glm::vec3& a, const Position& b)
{
    const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return dx * dx + dy * dy + dz * dz;
}

}  // namespace

std::optional<PointFormat> parsePointFormat(std::string_view name)
{
    for (const PointFormat f :
         {PointFormat::Json, PointFormat::Csv, PointFormat::Pp, PointFormat::Ljson, PointFormat::Xface})
        if (pointFormatName(f) == name)
            return f;
    return std::nullopt;
}

std::string_view pointFormatName(PointFormat format)
{
    switch (format) {
        case PointFormat::Json: return "json";
        case PointFormat::Csv: return "csv";
        case PointFormat::Pp: return "pp";
        case PointFormat::Ljson: return "ljson";
        case PointFormat::Xface: return "xface";
    }
    return "";
}

bool canImport(PointFormat format)
{
    return format == PointFormat::Json || format == PointFormat::Csv || format == PointFormat::Pp;
}

std::string exportPoints(const FdpFile& file, PointFormat format, std::span<const FdpFile::SurfaceRecord> surfaces,
                         std::string_view modelName)
{
    switch (format) {
        case PointFormat::Json: return exportJson(file, surfaces, modelName);
        case PointFormat::Csv: return exportCsv(file, surfaces);
        case PointFormat::Pp: return exportPp(file, modelName);
        case PointFormat::Ljson: return exportLjson(file);
        case PointFormat::Xface: return exportXface(file, surfaces, modelName);
    }
    return {};
}

bool PointImportResult::hasErrors() const
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const FdpDiagnostic& d) { return d.severity == FdpDiagnostic::Severity::Error; });
}

PointImportResult importPoints(std::string_view text, PointFormat format, const std::string& path)
{
    PointImportResult result;
    Reader reader{text, path, result};
    switch (format) {
        case PointFormat::Json: importJson(reader); break;
        case PointFormat::Csv: importCsv(reader); break;
        case PointFormat::Pp: importPp(reader); break;
        default:
            result.diagnostics.push_back(
                {FdpDiagnostic::Severity::Error, path, 0, 0,
                 std::string(pointFormatName(format)) + " files can be exported, not imported"});
    }
    return result;
}

SnapResult snapToModel(std::span<const ImportedPoint> points, const ModelGeometry& model)
{
    SnapResult result;
    result.file.surfaces = surfaceRecords(model);
    std::set<VertexRef> used;
    for (const ImportedPoint& in : points) {
        const std::string id = formatFeaturePointId(in.id);
        FeaturePoint out{in.id.group, in.id.index, in.position, -1, -1};
        if (in.surface >= 0 && in.vertex >= 0 && std::size_t(in.surface) < model.size() &&
            std::size_t(in.vertex) < model[in.surface].positions.size()) {
            out.surface = in.surface;
            out.vertex = in.vertex;
            result.notes.push_back(id + ": on its vertex " + std::to_string(in.surface) + "." +
                                   std::to_string(in.vertex) + " as given");
        } else {
            // Search the surface the point names (by name first, the names being what survives re-exports),
            // else every surface.
            int only = -1;
            for (std::size_t s = 0; s < model.size() && !in.surfaceName.empty(); ++s)
                if (model[s].name == in.surfaceName) {
                    only = int(s);
                    break;
                }
            if (only < 0 && in.surface >= 0 && std::size_t(in.surface) < model.size())
                only = in.surface;
            float best = std::numeric_limits<float>::max();
            for (std::size_t s = 0; s < model.size(); ++s) {
                if (only >= 0 && int(s) != only)
                    continue;
                for (std::size_t v = 0; v < model[s].positions.size(); ++v) {
                    const float d = distanceSquared(model[s].positions[v], in.position);
                    if (d < best) {
                        best = d;
                        out.surface = int(s);
                        out.vertex = int(v);
                    }
                }
            }
            if (out.vertex < 0) {
                result.notes.push_back(id + ": the model has no vertex; kept as a position only");
            } else {
                char distance[32];
                std::snprintf(distance, sizeof distance, "%g", std::sqrt(best));
                std::string why = in.vertex >= 0 ? "its vertex " + std::to_string(in.surface) + "." +
                                                       std::to_string(in.vertex) + " is not in the model; "
                                                 : std::string();
                result.notes.push_back(id + ": " + why + "snapped to the nearest vertex " +
                                       std::to_string(out.surface) + "." + std::to_string(out.vertex) + " (" +
                                       std::string(model[out.surface].name) + ", distance " + distance + ")");
            }
        }
        if (out.vertex >= 0) {
            const glm::vec3& p = model[out.surface].positions[out.vertex];
            out.position = {p.x, p.y, p.z};
            if (!used.insert({out.surface, out.vertex}).second)
                result.notes.push_back(id + ": vertex " + std::to_string(out.surface) + "." +
                                       std::to_string(out.vertex) + " is used by another point too");
        }
        result.file.points.push_back(out);
    }
    return result;
}

}  // namespace fdp
