#pragma once

// The .fdp file (visage|life / visage|SDK text format, thesis Appendix B): the feature points a 3D artist marked
// on a face model, each with its position and the (surface, vertex) it sits on, plus the upper- and lower-lip
// vertex lists. Reading never throws and never gives up on the whole file because of one bad line; writing
// keeps the file readable by visage's reader and our own, bit for bit.

#include "fdp/feature_points.h"

#include <string>
#include <string_view>
#include <vector>

namespace fdp {

struct Position {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;

    bool operator==(const Position&) const = default;
};

// A defined feature point. `surface` is the 0-based index of the mesh in the model's mesh list, `vertex` the
// vertex index inside that mesh; both are -1 for a position-only point (the old format).
struct FeaturePoint {
    int group = 0;
    int index = 0;
    Position position;
    int surface = -1;
    int vertex = -1;

    FeaturePointId id() const { return {group, index}; }
    bool positionOnly() const { return vertex < 0; }
    bool operator==(const FeaturePoint&) const = default;
};

// One vertex of the upper or lower lip region. `hasPosition` is false for the old `UL s.v` form.
struct LipVertex {
    Position position;
    int surface = 0;
    int vertex = 0;
    bool hasPosition = true;

    bool operator==(const LipVertex&) const = default;
};

struct FdpFile {
    // The header line: "1.0 C:\My Documents\test face\Kungen 0 0 0 0 0 0" is version "1.0" and headerRest
    // "C:\My Documents\test face\Kungen 0 0 0 0 0 0". The rest is kept verbatim (trailing blanks aside), since
    // visage ignores it and the meaning of its fields is unconfirmed. Empty headerRest: the writer makes one.
    std::string version = "1.0";
    std::string headerRest;
    // Whole comment lines, '#' included, in file order. The writer puts them after its own first line and
    // drops earlier "# FDP file..." signature lines so they do not pile up.
    std::vector<std::string> comments;
    // Defined points only (an undefined point is absent). The reader keeps one per id, in file order.
    std::vector<FeaturePoint> points;
    std::vector<LipVertex> upperLip;  // NUL / UL
    std::vector<LipVertex> lowerLip;  // NLL / LL
    // True when the reader found position-only point lines; visage then asks for re-indexing.
    bool oldFormat = false;

    // The model's surfaces when the file was written, so re-matching can tell "vertex moved, layout unchanged"
    // from "vertices added". Written as comment lines "# surface <index> <vertexCount> <name>" after the
    // signature, which visage's reader and older fdpedit versions skip; read back here, not into `comments`.
    // Empty for files without records (visage's, the thesis's). surfaceRecords() (model_geometry.h) fills it.
    struct SurfaceRecord {
        int index = 0;
        int vertexCount = 0;
        std::string name;  // may be empty; never holds a line break

        bool operator==(const SurfaceRecord&) const = default;
    };
    std::vector<SurfaceRecord> surfaces;

    // nullptr when `id` is not defined.
    const FeaturePoint* find(FeaturePointId id) const;
    // Whether `other` would write the same points and lip lists (point order, header and comments aside).
    bool samePoints(const FdpFile& other) const;
};

struct FdpDiagnostic {
    enum class Severity { Warning, Error };

    Severity severity = Severity::Error;
    std::string file;
    int line = 0;    // from 1; 0 when the message is about the whole file
    int column = 0;  // from 1, in bytes; 0 when unknown
    std::string message;

    // "file:line:column: error: message", the form compilers and editors understand.
    std::string format() const;
};

// A line the reader could not use. Its data is not in the file model; the diagnostics say why.
struct DroppedLine {
    int line = 0;
    std::string text;
};

struct ReadResult {
    FdpFile file;
    std::vector<FdpDiagnostic> diagnostics;
    std::vector<DroppedLine> dropped;
    // False only when nothing could be read: the file could not be opened, has no header line, is UTF-16, or
    // holds binary data (control bytes) before its header.
    bool loaded = true;

    bool hasErrors() const;
};

// Reads .fdp text. `path` is used only in diagnostics. Damaged lines (binary data among them) are dropped with an
// Error diagnostic naming their line, column and what was expected; the other lines are still read. Unknown ids,
// duplicates, position-only lines and a lip count that disagrees with its list are Warnings.
ReadResult readFdp(std::string_view text, const std::string& path);
// Reads the file at `path`; when it cannot be read, `loaded` is false with one Error diagnostic saying why.
ReadResult readFdpFile(const std::string& path);

// The whole file text: a signature comment, the surface records, the other comments, the header line, the defined
// points in catalogue order, then the NUL/UL and NLL/LL lists when they are not empty. Every coordinate is the shortest
// text that reads back to the same float and always carries a decimal point. Non-finite coordinates are written as
// "nan"/"inf", which no reader accepts: writeFdpFile refuses them. `defaultName` goes into the header when headerRest
// is empty.
std::string writeFdp(const FdpFile& file, std::string_view defaultName = "untitled");

// Writes atomically: a temporary file in the target's folder, flushed and fsynced, then renamed over `path`.
// On failure returns false, leaves any existing file at `path` untouched, removes the temporary and, when
// `error` is not null, sets it to a message the UI can show as it is. An existing file's permissions are kept.
bool writeFdpFile(const FdpFile& file, const std::string& path, std::string* error);

// The points file beside a model: "face.wrl" and "face.wrl.gz" give "face.fdp" in the same folder.
std::string fdpPathBeside(const std::string& modelPath);

}  // namespace fdp
