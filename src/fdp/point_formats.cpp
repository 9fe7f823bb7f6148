#include "fdp/point_formats.h"

#include "fdp/point_format_parts.h"
#include "fdp/vertex_ref.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace fdp {

namespace {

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
    PointImportReader reader{text, path, result};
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
