// landmarker.io's LJSON: export only.
#include "fdp/point_export_text.h"
#include "fdp/point_format_parts.h"

#include <map>

namespace fdp {

namespace {

// Every standard point in catalogue order, then the defined group-12 points, so that a point's place in "points"
// says which feature point it is.
std::vector<FeaturePointId> ljsonOrder(const FdpFile& file)
{
    std::vector<FeaturePointId> ids;
    for (const FeaturePointInfo& info : standardFeaturePoints())
        ids.push_back(info.id);
    for (const FeaturePoint& p : inCatalogueOrder(file))
        if (!findFeaturePoint(p.id()) || !findFeaturePoint(p.id())->standard)
            ids.push_back(p.id());
    return ids;
}

std::string labelsText(const std::map<int, std::vector<std::size_t>>& groups)
{
    std::string labels;
    bool first = true;
    for (const auto& [group, mask] : groups) {
        labels += first ? "\n    " : ",\n    ";
        first = false;
        labels += "{\"label\": \"group " + std::to_string(group) + "\", \"mask\": [";
        for (std::size_t k = 0; k < mask.size(); ++k)
            labels += (k ? ", " : "") + std::to_string(mask[k]);
        labels += "]}";
    }
    return labels;
}

}  // namespace

std::string exportLjson(const FdpFile& file)
{
    const std::vector<FeaturePointId> ids = ljsonOrder(file);
    std::string points;
    std::map<int, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const FeaturePoint* p = file.find(ids[i]);
        points += i ? ",\n      " : "\n      ";
        points += p ? "[" + shortestNumber(p->position.x) + ", " + shortestNumber(p->position.y) + ", " +
                          shortestNumber(p->position.z) + "]"
                    : std::string("[null, null, null]");  // undefined points keep their place
        groups[ids[i].group].push_back(i);
    }
    return "{\n  \"version\": 2,\n  \"labels\": [" + labelsText(groups) +
           "\n  ],\n  \"landmarks\": {\n    \"points\": [" + points + "\n    ],\n    \"connectivity\": []\n  }\n}\n";
}

}  // namespace fdp
