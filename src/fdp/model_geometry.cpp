#include "model_geometry.h"

#include <algorithm>

namespace fdp {

std::vector<FdpFile::SurfaceRecord> surfaceRecords(const ModelGeometry& model)
{
    std::vector<FdpFile::SurfaceRecord> records;
    records.reserve(model.size());
    for (std::size_t i = 0; i < model.size(); ++i) {
        std::string name(model[i].name);
        std::replace(name.begin(), name.end(), '\n', ' ');
        std::replace(name.begin(), name.end(), '\r', ' ');
        // The file keeps no trailing blanks either, so a record compares equal to the one read back.
        name.erase(name.find_last_not_of(" \t\f\v") + 1);
        records.push_back({static_cast<int>(i), static_cast<int>(model[i].positions.size()), std::move(name)});
    }
    return records;
}

}  // namespace fdp
