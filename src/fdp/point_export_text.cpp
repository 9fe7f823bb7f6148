#include "fdp/point_export_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace fdp {

std::string shortestNumber(float value)
{
    if (!std::isfinite(value))
        return "0";
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string xmlAttribute(std::string_view s)
{
    std::string out;
    for (const char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\n': out += "&#10;"; break;
            default: out += c;
        }
    }
    return out;
}

std::vector<FeaturePoint> inCatalogueOrder(const FdpFile& file)
{
    std::vector<FeaturePoint> points = file.points;
    std::stable_sort(points.begin(), points.end(), [](const FeaturePoint& a, const FeaturePoint& b) {
        const int ia = catalogueIndex(a.id()), ib = catalogueIndex(b.id());
        if (ia != ib)
            return (ia < 0 ? std::numeric_limits<int>::max() : ia) < (ib < 0 ? std::numeric_limits<int>::max() : ib);
        return a.id() < b.id();
    });
    return points;
}

std::string surfaceNameOf(std::span<const FdpFile::SurfaceRecord> surfaces, int index)
{
    for (const FdpFile::SurfaceRecord& r : surfaces)
        if (r.index == index)
            return r.name;
    return {};
}

}  // namespace fdp
