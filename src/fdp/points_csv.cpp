// CSV: one header line naming the columns, then one point per line.
#include "fdp/point_export_text.h"
#include "fdp/point_format_parts.h"

#include <map>

namespace fdp {

namespace {

std::string csvCell(std::string_view s)
{
    if (s.find_first_of(",\"\n\r") == std::string_view::npos)
        return std::string(s);
    std::string out = "\"";
    for (const char c : s)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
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

using CsvColumns = std::map<std::string, std::size_t>;

// The columns the header line names; false (after an Error) when id, x, y or z is missing.
bool readHeader(PointImportReader& reader, const std::vector<CsvCell>& cells, std::size_t start, CsvColumns& columns)
{
    for (std::size_t i = 0; i < cells.size(); ++i)
        columns[cells[i].text] = i;
    for (const char* required : {"id", "x", "y", "z"})
        if (!columns.count(required)) {
            reader.error(start, std::string("the header line has no '") + required +
                                    "' column (expected id,x,y,z[,surface,surface_name,vertex])");
            return false;
        }
    return true;
}

// One point line: the point is added, or an Error says which cell is wrong.
void readPointRecord(PointImportReader& reader, const std::vector<CsvCell>& cells, std::size_t start,
                     const CsvColumns& columns)
{
    const auto cell = [&](const char* name) -> const CsvCell* {
        const auto it = columns.find(name);
        return it != columns.end() && it->second < cells.size() ? &cells[it->second] : nullptr;
    };
    ImportedPoint point;
    float* coordinates[3] = {&point.position.x, &point.position.y, &point.position.z};
    const char* names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const CsvCell* c = cell(names[k]);
        const std::optional<float> v = c ? parseFloat(c->text) : std::nullopt;
        if (!v) {
            reader.error(c ? c->offset : start, std::string("expected a number for ") + names[k] +
                                                    (c ? ", found '" + c->text + "'" : std::string(", found none")));
            return;
        }
        *coordinates[k] = *v;
    }
    for (const auto& [name, target] : {std::pair{"surface", &point.surface}, std::pair{"vertex", &point.vertex}}) {
        const CsvCell* c = cell(name);
        if (!c || c->text.empty())
            continue;
        const std::optional<int> v = parseIndex(c->text);
        if (!v) {
            reader.error(c->offset,
                         std::string("expected a vertex or surface index for ") + name + ", found '" + c->text + "'");
            return;
        }
        *target = *v;
    }
    if (const CsvCell* c = cell("surface_name"))
        point.surfaceName = c->text;
    reader.add(std::move(point), cell("id") ? cell("id")->text : "", cell("id") ? cell("id")->offset : start);
}

}  // namespace

std::string exportCsv(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces)
{
    std::string out = "id,x,y,z,surface,surface_name,vertex\n";
    for (const FeaturePoint& p : inCatalogueOrder(file)) {
        out += formatFeaturePointId(p.id()) + ',' + shortestNumber(p.position.x) + ',' + shortestNumber(p.position.y) +
               ',' + shortestNumber(p.position.z) + ',';
        if (!p.positionOnly())
            out += std::to_string(p.surface) + ',' + csvCell(surfaceNameOf(surfaces, p.surface)) + ',' +
                   std::to_string(p.vertex);
        else
            out += ",,";
        out += '\n';
    }
    return out;
}

void importCsv(PointImportReader& reader)
{
    std::size_t pos = 0;
    CsvColumns columns;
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
        if (haveHeader)
            readPointRecord(reader, cells, start, columns);
        else if (!(haveHeader = readHeader(reader, cells, start, columns)))
            return;
    }
    if (!haveHeader)
        reader.error(0, "empty file: expected the header line id,x,y,z[,surface,surface_name,vertex]");
}

}  // namespace fdp
