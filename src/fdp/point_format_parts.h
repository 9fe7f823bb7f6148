#pragma once

// The writer and reader of each point format (point_formats.h), one .cpp per format: points_json.cpp,
// points_csv.cpp, points_pp.cpp, points_ljson.cpp, points_xface.cpp. point_formats.cpp picks one by
// PointFormat. Internal to src/fdp.

#include "fdp/fdp_file.h"
#include "fdp/point_import_reader.h"

#include <span>
#include <string>
#include <string_view>

namespace fdp {

std::string exportJson(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                       std::string_view modelName);
std::string exportCsv(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces);
std::string exportPp(const FdpFile& file, std::string_view modelName);
std::string exportLjson(const FdpFile& file);
std::string exportXface(const FdpFile& file, std::span<const FdpFile::SurfaceRecord> surfaces,
                        std::string_view modelName);

// Each reads reader.text and reports through `reader` (point_import_reader.h).
void importJson(PointImportReader& reader);
void importCsv(PointImportReader& reader);
void importPp(PointImportReader& reader);

}  // namespace fdp
