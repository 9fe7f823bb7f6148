#pragma once

// What the three point readers share (point_formats.h): diagnostics at byte offsets reported as line and column,
// the id and duplicate checks every record goes through, and strict number parsing. Internal to src/fdp.

#include "fdp/point_formats.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace fdp {

struct PointImportReader {
    std::string_view text;
    const std::string& path;
    PointImportResult& result;

    // 1-based line and column (in bytes) of a byte offset; an offset past the end counts as the end.
    std::pair<int, int> lineColumn(std::size_t offset) const;
    void error(std::size_t offset, std::string message,
               FdpDiagnostic::Severity severity = FdpDiagnostic::Severity::Error);
    // Adds `point` under the id `idText`, read at `offset`. An id the catalogue does not have is an Error, a
    // second record for an id a Warning; neither is added.
    void add(ImportedPoint point, std::string_view idText, std::size_t offset);
};

// The whole of `s` as a finite float; nullopt for anything else.
std::optional<float> parseFloat(std::string_view s);
// The whole of `s` as a non-negative int; nullopt for anything else.
std::optional<int> parseIndex(std::string_view s);

}  // namespace fdp
