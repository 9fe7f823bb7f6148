// MeshLab's PickPoints (.pp): XML with one <point x= y= z= active= name=/> per pick. The reader is written by
// hand rather than with an XML library so that every message can name the column of the attribute it is about,
// and so that files MeshLab itself accepts but an XML parser would refuse still read.
#include "fdp/point_export_text.h"
#include "fdp/point_format_parts.h"

#include <cctype>
#include <map>

namespace fdp {

namespace {

struct Attribute {
    std::string value;
    std::size_t offset = 0;  // of the value's first character
};

using Attributes = std::map<std::string, Attribute>;

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Reads name="value" pairs from `pos` (just after "<point") up to the '/' or '>' that ends the tag. Returns false,
// with `pos` where reading stopped, when something else comes first.
bool readAttributes(std::string_view text, std::size_t& pos, Attributes& attributes)
{
    while (pos < text.size()) {
        while (pos < text.size() && isSpace(text[pos]))
            ++pos;
        if (pos < text.size() && (text[pos] == '/' || text[pos] == '>'))
            return true;
        const std::size_t nameStart = pos;
        while (pos < text.size() && (std::isalnum(static_cast<unsigned char>(text[pos])) || text[pos] == '_'))
            ++pos;
        const std::string name(text.substr(nameStart, pos - nameStart));
        if (name.empty() || pos + 1 >= text.size() || text[pos] != '=' ||
            (text[pos + 1] != '"' && text[pos + 1] != '\''))
            return false;
        const char quote = text[pos + 1];
        const std::size_t valueStart = pos + 2;
        const std::size_t valueEnd = text.find(quote, valueStart);
        if (valueEnd == std::string_view::npos)
            return false;
        attributes[name] = {std::string(text.substr(valueStart, valueEnd - valueStart)), valueStart};
        pos = valueEnd + 1;
    }
    return false;
}

// One <point> element starting at `start`: the point is added, or a diagnostic says why not.
void readPointElement(PointImportReader& reader, std::size_t start, const Attributes& attributes)
{
    const auto found = attributes.find("name");
    if (found == attributes.end()) {
        reader.error(start, "<point> has no name attribute (the feature point id, e.g. \"8.3\")");
        return;
    }
    if (const auto active = attributes.find("active"); active != attributes.end() && active->second.value == "0") {
        reader.error(start, "point " + found->second.value + " is not active in MeshLab; ignored",
                     FdpDiagnostic::Severity::Warning);
        return;
    }
    ImportedPoint point;
    float* coordinates[3] = {&point.position.x, &point.position.y, &point.position.z};
    const char* names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const auto a = attributes.find(names[k]);
        const std::optional<float> v = a != attributes.end() ? parseFloat(a->second.value) : std::nullopt;
        if (!v) {
            reader.error(a != attributes.end() ? a->second.offset : start,
                         std::string("<point> needs a number in ") + names[k]);
            return;
        }
        *coordinates[k] = *v;
    }
    reader.add(std::move(point), found->second.value, found->second.offset);
}

}  // namespace

std::string exportPp(const FdpFile& file, std::string_view modelName)
{
    std::string out = "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n  <DataFileName name=\"" +
                      xmlAttribute(modelName) + "\"/>\n  <templateName name=\"MPEG-4 FDP\"/>\n </DocumentData>\n";
    for (const FeaturePoint& p : inCatalogueOrder(file))
        out += " <point x=\"" + shortestNumber(p.position.x) + "\" y=\"" + shortestNumber(p.position.y) + "\" z=\"" +
               shortestNumber(p.position.z) + "\" active=\"1\" name=\"" + formatFeaturePointId(p.id()) + "\"/>\n";
    return out + "</PickedPoints>\n";
}

// Only the <point> elements are read; everything else in the file is skipped.
void importPp(PointImportReader& reader)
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
        if (pos < text.size() && !isSpace(text[pos]) && text[pos] != '/' && text[pos] != '>')
            continue;  // <pointSomething>
        Attributes attributes;
        if (!readAttributes(text, pos, attributes)) {
            reader.error(pos < text.size() ? pos : start, "malformed <point> element: expected name=\"value\" or '/>'");
            continue;
        }
        readPointElement(reader, start, attributes);
    }
}

}  // namespace fdp
