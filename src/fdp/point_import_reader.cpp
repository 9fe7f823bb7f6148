#include "fdp/point_import_reader.h"

#include <charconv>
#include <cmath>

namespace fdp {

std::pair<int, int> PointImportReader::lineColumn(std::size_t offset) const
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

void PointImportReader::error(std::size_t offset, std::string message, FdpDiagnostic::Severity severity)
{
    const auto [line, column] = lineColumn(offset);
    result.diagnostics.push_back({severity, path, line, column, std::move(message)});
}

void PointImportReader::add(ImportedPoint point, std::string_view idText, std::size_t offset)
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

}  // namespace fdp
