#pragma once

// The feature points in the formats other tools read (docs/point-formats.md): fdpedit's JSON, CSV, MeshLab
// PickPoints (.pp), landmarker.io LJSON and Xface's XML FDP. Export writes all five; JSON, CSV and .pp import.
// Plain C++, no Qt; one .cpp per format (point_format_parts.h), JSON read with nlohmann-json. Nothing here throws
// on bad input: import returns the points it could read with an Error diagnostic ("file:line:column") for each
// record it had to drop.

#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp {

enum class PointFormat { Json, Csv, Pp, Ljson, Xface };

// "json", "csv", "pp", "ljson", "xface"; empty for any other name.
std::optional<PointFormat> parsePointFormat(std::string_view name);
std::string_view pointFormatName(PointFormat format);
// True for the formats importPoints() reads: json, csv, pp.
bool canImport(PointFormat format);

// The points of `file` in `format`. `surfaces` names the model's surfaces (surfaceRecords(), or file.surfaces);
// a point whose surface has no record gets an empty name. `modelName` is the model file named in the output
// (JSON "model", .pp DataFileName, Xface mesh file). Points are written in catalogue order. Lip lists are not
// written by any format (see the docs).
std::string exportPoints(const FdpFile& file, PointFormat format, std::span<const FdpFile::SurfaceRecord> surfaces,
                         std::string_view modelName);

// One point as a foreign file gave it. surface/vertex are -1 when the file did not say; surfaceName is empty
// when it did not say.
struct ImportedPoint {
    FeaturePointId id;
    Position position;
    int surface = -1;
    int vertex = -1;
    std::string surfaceName;
    int line = 0;  // where the record starts, for later messages
    int column = 0;
};

struct PointImportResult {
    std::vector<ImportedPoint> points;
    std::vector<FdpDiagnostic> diagnostics;

    bool hasErrors() const;
};

// Reads json, csv or pp text (`format` must satisfy canImport(); otherwise one Error). `path` is used only in
// diagnostics. Malformed records, unknown ids and missing coordinates are Errors naming line and column; the
// record is dropped and the rest is read. A second record for the same id is a Warning and is dropped.
PointImportResult importPoints(std::string_view text, PointFormat format, const std::string& path);

struct SnapResult {
    FdpFile file;                    // the points on the model's vertices, with the model's surface records
    std::vector<std::string> notes;  // one line per point: which vertex it went to and why
};

// Puts each imported point on a vertex of `model`: the given surface.vertex when it exists in the model, else the
// vertex nearest to the given position (on the surface named, or numbered, by the point when the model has it,
// else on any surface). The position becomes the vertex's. An empty model leaves every point position-only.
SnapResult snapToModel(std::span<const ImportedPoint> points, const ModelGeometry& model);

}  // namespace fdp
