#include "face_fdp.h"

#include <algorithm>
#include <filesystem>

namespace fdp::facegen {

FdpFile toFdpFile(const FaceModel& model, const std::string& modelName)
{
    FdpFile file;
    file.headerRest = modelName + " 0 0 0 0 0 0";
    file.comments.push_back("# Feature points of a generated face: " + generatorStamp(model.options).substr(2));
    for (const Landmark& l : model.landmarks) {
        const std::optional<FeaturePointId> id = parseFeaturePointId(l.id);
        if (!id)
            continue;
        const glm::vec3& p = model.surfaces[std::size_t(l.surface)].positions[std::size_t(l.vertex)];
        FeaturePoint point;
        point.group = id->group;
        point.index = id->index;
        point.position = {p.x, p.y, p.z};
        point.surface = l.surface;
        point.vertex = l.vertex;
        file.points.push_back(point);
    }
    std::sort(file.points.begin(), file.points.end(),
              [](const FeaturePoint& a, const FeaturePoint& b) { return a.id() < b.id(); });
    return file;
}

bool writeFaceFiles(const FaceModel& model, const std::string& wrlPath, const std::string& fdpPath, std::string* error)
{
    if (!writeVrmlFile(model, wrlPath, error))
        return false;
    if (fdpPath.empty())
        return true;
    const std::string name = std::filesystem::path(wrlPath).filename().string();
    return writeFdpFile(toFdpFile(model, name), fdpPath, error);
}

}  // namespace fdp::facegen
