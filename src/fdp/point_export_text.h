#pragma once

// What the five point writers share (point_formats.h): number text, XML attribute escaping, the order points are
// written in and surface names by index. Internal to src/fdp.

#include "fdp/fdp_file.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fdp {

// Shortest text that reads back to the same float ("2.5", "-6", "0.1"); "0" for NaN and infinities.
std::string shortestNumber(float value);

// `s` escaped for a double-quoted XML attribute value.
std::string xmlAttribute(std::string_view s);

// The file's points in catalogue order; ids the catalogue does not have come last, in id order.
std::vector<FeaturePoint> inCatalogueOrder(const FdpFile& file);

// The name of the surface record with this index; empty when there is none.
std::string surfaceNameOf(std::span<const FdpFile::SurfaceRecord> surfaces, int index);

}  // namespace fdp
