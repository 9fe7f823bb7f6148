// fdpedit's own JSON (docs/point-formats.md). The writer lays the text out by hand, one point per line; strings are
// quoted by nlohmann-json. The reader is json_reader.h.
#include "fdp/json_reader.h"
#include "fdp/point_export_text.h"
#include "fdp/point_format_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdp {

namespace {

using nlohmann::json;

// `s` as a JSON string, quotes included; bytes that are not UTF-8 become U+FFFD.
std::string jsonQuoted(std::string_view s)
{
    return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string surfaceLine(const FdpFile::SurfaceRecord& surface)
{
    return "{\"index\": " + std::to_string(surface.index) + ", \"name\": " + jsonQuoted(surface.name) +
           ", \"vertexCount\": " + std::to_string(surface.vertexCount) + "}";
}

std::string pointLine(const FeaturePoint& p, std::span<const FdpFile::SurfaceRecord> surfaces)
{
    std::string line = "{\"id\": " + jsonQuoted(formatFeaturePointId(p.id())) + ", \"position\": [" +
                       shortestNumber(p.position.x) + ", " + shortestNumber(p.position.y) + ", " +
                       shortestNumber(p.position.z) + "]";
    if (!p.positionOnly())
        line += ", \"surface\": " + std::to_string(p.surface) +
                ", \"surfaceName\": " + jsonQuoted(surfaceNameOf(surfaces, p.surface)) +
                ", \"vertex\": " + std::to_string(p.vertex);
    return line + "}";
}

// Reads surface/vertex into `target` when the point has it. False (after an Error) when it is not an index.
bool readIndex(PointImportReader& reader, const JsonDocument& document, const json& item, const std::string& itemAt,
               const char* name, int& target)
{
    const auto found = item.find(name);
    if (found == item.end() || found->is_null())
        return true;
    const double n = found->is_number() ? found->get<double>() : -1.0;
    if (!found->is_number() || n < 0 || n != std::floor(n) || n > std::numeric_limits<int>::max()) {
        reader.error(document.offsetOf(memberPointer(itemAt, name)),
                     std::string("\"") + name + "\" must be a non-negative integer");
        return false;
    }
    target = int(n);
    return true;
}

// One element of "points": the point is added, or an Error says what it lacks.
void readPoint(PointImportReader& reader, const JsonDocument& document, const json& item, const std::string& itemAt)
{
    const auto id = item.find("id");
    if (!item.is_object() || id == item.end() || !id->is_string()) {
        reader.error(document.offsetOf(itemAt), "a point needs an \"id\" string such as \"8.3\"");
        return;
    }
    const std::string& idText = id->get_ref<const std::string&>();
    const auto position = item.find("position");
    if (position == item.end() || !position->is_array() || position->size() != 3 ||
        std::any_of(position->begin(), position->end(), [](const json& v) { return !v.is_number(); })) {
        reader.error(document.offsetOf(position != item.end() ? memberPointer(itemAt, "position") : itemAt),
                     "point " + idText + " needs a \"position\" of three numbers");
        return;
    }
    ImportedPoint point;
    point.position = {float((*position)[0].get<double>()), float((*position)[1].get<double>()),
                      float((*position)[2].get<double>())};
    const bool surfaceOk = readIndex(reader, document, item, itemAt, "surface", point.surface);
    const bool vertexOk = readIndex(reader, document, item, itemAt, "vertex", point.vertex);
    if (const auto name = item.find("surfaceName"); name != item.end() && name->is_string())
        point.surfaceName = name->get<std::string>();
    if (surfaceOk && vertexOk)
        reader.add(std::move(point), idText, document.offsetOf(memberPointer(itemAt, "id")));
}

}  // namespace

std::string exportJson(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                       std::string_view modelName)
{
    std::string out = "{\n  \"format\": \"fdpedit-points\",\n  \"version\": 1,\n  \"model\": " + jsonQuoted(modelName) +
                      ",\n  \"surfaces\": [";
    for (std::size_t i = 0; i < surfaces.size(); ++i)
        out += (i ? ",\n    " : "\n    ") + surfaceLine(surfaces[i]);
    out += surfaces.empty() ? "],\n  \"points\": [" : "\n  ],\n  \"points\": [";
    const std::vector<FeaturePoint> points = inCatalogueOrder(file);
    for (std::size_t i = 0; i < points.size(); ++i)
        out += (i ? ",\n    " : "\n    ") + pointLine(points[i], surfaces);
    out += points.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

void importJson(PointImportReader& reader)
{
    const JsonReadResult read = readJson(reader.text);
    if (!read.document) {
        reader.error(read.error.offset, read.error.message);
        return;
    }
    const JsonDocument& document = *read.document;
    const auto points = document.root.find("points");
    if (points == document.root.end() || !points->is_array()) {
        reader.error(document.offsetOf(""), "expected an object with a \"points\" array (docs/point-formats.md)");
        return;
    }
    for (std::size_t i = 0; i < points->size(); ++i)
        readPoint(reader, document, (*points)[i], itemPointer("/points", i));
}

}  // namespace fdp
