#include "animated_guide.h"

#include "motion_file.h"
#include "vrml/loader.h"

namespace fdp::motion {

std::string motionMismatch(const MotionSet& motion, const ModelGeometry& model)
{
    if (motion.surfaces.size() != model.size())
        return "the model has " + std::to_string(model.size()) + " surfaces, the motion was made for " +
               std::to_string(motion.surfaces.size());
    for (std::size_t s = 0; s < model.size(); ++s)
        if (motion.surfaces[s].vertexCount != model[s].positions.size())
            return "surface " + std::to_string(s) + " '" + std::string(model[s].name) + "' has " +
                   std::to_string(model[s].positions.size()) + " vertices, the motion was made for " +
                   std::to_string(motion.surfaces[s].vertexCount);
    return {};
}

std::vector<MotionSet::SurfaceRecord> surfaceRecordsOf(const ModelGeometry& model)
{
    std::vector<MotionSet::SurfaceRecord> records;
    for (const SurfaceGeometry& s : model)
        records.push_back({std::string(s.name), s.positions.size()});
    return records;
}

AnimatedGuideResult loadAnimatedGuide(const std::string& modelPath)
{
    AnimatedGuideResult result;
    vrml::LoadResult loaded = vrml::loadFile(modelPath);
    if (!loaded.ok()) {
        result.error = loaded.errorMessage();
        return result;
    }
    const std::string fdpPath = fdpPathBeside(modelPath);
    ReadResult points = readFdpFile(fdpPath);
    if (!points.loaded || points.hasErrors()) {
        result.error = fdpPath + ": " +
                       (points.diagnostics.empty() ? std::string("cannot be read") : points.diagnostics[0].format());
        return result;
    }
    const std::string motionPath = motionFileBeside(modelPath);
    if (motionPath.empty()) {
        result.error = modelPath + ": the guide has no motion (no .morphs.json or .morphs.json.gz beside it)";
        return result;
    }
    MotionReadResult motion = readMotionFile(motionPath);
    if (!motion.ok) {
        result.error = motion.error;
        return result;
    }
    const std::string mismatch = motionMismatch(motion.motion, geometryOf(*loaded.scene));
    if (!mismatch.empty()) {
        result.error = motionPath + ": does not fit " + modelPath + ": " + mismatch;
        return result;
    }
    result.guide = AnimatedGuide{modelPath, std::move(*loaded.scene), std::move(points.file), std::move(motion.motion)};
    return result;
}

}  // namespace fdp::motion
