#include "fdp_file.h"

#include "fdp/vertex_ref.h"

#include <algorithm>

namespace fdp {

using Severity = FdpDiagnostic::Severity;

const FeaturePoint* FdpFile::find(FeaturePointId id) const
{
    const auto it = std::find_if(points.begin(), points.end(), [&](const FeaturePoint& p) { return p.id() == id; });
    return it == points.end() ? nullptr : &*it;
}

bool FdpFile::samePoints(const FdpFile& other) const
{
    if (points.size() != other.points.size() || upperLip != other.upperLip || lowerLip != other.lowerLip)
        return false;
    return std::all_of(points.begin(), points.end(), [&other](const FeaturePoint& p) {
        const FeaturePoint* q = other.find(p.id());
        return q && *q == p;
    });
}

std::string FdpDiagnostic::format() const
{
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ':' + std::to_string(line);
        if (column > 0)
            out += ':' + std::to_string(column);
    }
    out += severity == Severity::Error ? ": error: " : ": warning: ";
    out += message;
    return out;
}

bool ReadResult::hasErrors() const
{
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const FdpDiagnostic& d) { return d.severity == Severity::Error; });
}

}  // namespace fdp
