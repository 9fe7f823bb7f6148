#include "motion_file.h"

#include "fap_table.h"
#include "sys/atomic_file.h"
#include "sys/gzip.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fdp::motion {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "fdpedit-morph-targets";
constexpr int kVersion = 1;
// Offsets are written as integers in steps of (the target's largest offset component) / kSteps: 6 significant
// digits of each target's own motion, and short numbers that gzip well.
constexpr double kSteps = 1e6;

json targetJson(const MorphTarget& target)
{
    float largest = 0.0f;
    for (const SurfaceDisplacement& d : target.surfaces)
        for (const glm::vec3& o : d.offsets)
            largest = std::max({largest, std::abs(o.x), std::abs(o.y), std::abs(o.z)});
    const double step = largest > 0.0f ? largest / kSteps : 1.0;
    json surfaces = json::array();
    for (const SurfaceDisplacement& d : target.surfaces) {
        json vertices = json::array(), offsets = json::array();
        std::uint32_t previous = 0;
        for (std::size_t i = 0; i < d.vertices.size() && i < d.offsets.size(); ++i) {
            vertices.push_back(d.vertices[i] - (i == 0 ? 0 : previous));
            previous = d.vertices[i];
            for (int k = 0; k < 3; ++k)
                offsets.push_back(std::llround(d.offsets[i][k] / step));
        }
        surfaces.push_back({{"surface", d.surface}, {"vertexSteps", vertices}, {"offsets", offsets}});
    }
    json j = {{"fap", target.fap}, {"value", target.value}, {"step", step}, {"surfaces", surfaces}};
    if (const FapInfo* info = findFap(target.fap))
        j["name"] = info->name;
    return j;
}

}  // namespace

std::string writeMotion(const MotionSet& motion)
{
    json root = {{"format", kFormat}, {"version", kVersion}};
    json surfaces = json::array();
    for (const MotionSet::SurfaceRecord& s : motion.surfaces)
        surfaces.push_back({{"name", s.name}, {"vertexCount", s.vertexCount}});
    root["surfaces"] = surfaces;
    json targets = json::array();
    for (const MorphTarget& t : motion.targets)
        targets.push_back(targetJson(t));
    root["targets"] = targets;
    // One target per line: diffs of a regenerated file stay readable.
    std::string text = "{\"format\":" + root["format"].dump() + ",\"version\":" + root["version"].dump() +
                       ",\n\"surfaces\":" + root["surfaces"].dump() + ",\n\"targets\":[\n";
    for (std::size_t i = 0; i < targets.size(); ++i)
        text += targets[i].dump() + (i + 1 < targets.size() ? ",\n" : "\n");
    text += "]}\n";
    return text;
}

bool writeMotionFile(const MotionSet& motion, const std::string& path, std::string* error)
{
    std::string text = writeMotion(motion);
    if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) {
        std::string compressed;
        if (!sys::gzipText(text, compressed)) {
            if (error)
                *error = "compression failed";
            return false;
        }
        text = std::move(compressed);
    }
    return sys::writeFileAtomically(path, text, error);
}

std::string motionFileBeside(const std::string& modelPath)
{
    namespace fs = std::filesystem;
    std::string base = modelPath;
    for (const char* ext : {".gz", ".wrz", ".wrl", ".WRL", ".glb", ".gltf", ".obj", ".fbx", ".dae", ".ply"}) {
        const std::string e = ext;
        if (base.size() > e.size() && base.compare(base.size() - e.size(), e.size(), e) == 0)
            base.resize(base.size() - e.size());
    }
    std::error_code ec;
    for (const char* suffix : {".morphs.json.gz", ".morphs.json"})
        if (fs::is_regular_file(base + suffix, ec))
            return base + suffix;
    return {};
}

MotionReadResult readMotionFile(const std::string& path)
{
    std::string text, error;
    if (!sys::readMaybeGzippedFile(path, text, &error))
        return {{}, false, error};
    return readMotion(text, path);
}

}  // namespace fdp::motion
