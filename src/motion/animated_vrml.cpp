#include "animated_vrml.h"

#include "fap_table.h"
#include "vrml/scene_writer.h"

#include <algorithm>
#include <set>

namespace fdp::motion {

namespace {

bool endsWith(const std::string& s, std::string_view tail)
{
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void appendKeys(std::string& out, std::span<const float> keys)
{
    out += "  key [";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        out += i % 16 ? " " : "\n   ";
        vrml::appendVrmlFloat(out, keys[i]);
    }
    out += "\n  ]\n";
}

// "DEF NAME CoordinateInterpolator { key [...] keyValue [...] }" with one list of points per key.
void writeInterpolator(std::string& out, const std::string& name, std::span<const float> keys,
                       std::span<const std::span<const glm::vec3>> values)
{
    out += "DEF " + name + " CoordinateInterpolator {\n";
    appendKeys(out, keys);
    out += "  keyValue [\n";
    for (std::size_t k = 0; k < values.size(); ++k) {
        out += "    # key " + std::to_string(k) + "\n";
        vrml::appendVrmlPoints(out, values[k], "    ");
    }
    out += "  ]\n}\n";
}

constexpr const char* kMorphComment =
    "# Morph targets: one CoordinateInterpolator per MPEG-4 FAP and surface it moves, DEF FAP<n>_<name>_<surface>,\n"
    "# key [0 1], keyValue the neutral points then the points with that FAP alone at its full value (see the\n"
    "# comment on each). VRML97 cannot add interpolators together, so they are not routed: a pose of several FAPs\n"
    "# is neutral + sum over FAPs of (value / full value) * (posed - neutral), for a script or a tool to combine.\n";

void writeMorphTargets(std::string& out, const vrml::Scene& scene, const ExportPlan& plan,
                       const std::vector<std::string>& ids)
{
    out += kMorphComment;
    const float keys[] = {0.0f, 1.0f};
    for (const ExportedFap& f : plan.faps) {
        const FapInfo* info = findFap(f.fap);
        for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
            const auto& of = plan.fapsOfSurface[s];
            if (std::find_if(of.begin(), of.end(), [&](std::size_t i) { return plan.faps[i].fap == f.fap; }) ==
                of.end())
                continue;
            const std::vector<glm::vec3>& neutral = scene.surfaces[s].positions;
            std::vector<glm::vec3> posed = denseOffsets(f, int(s), neutral.size());
            for (std::size_t v = 0; v < posed.size(); ++v)
                posed[v] += neutral[v];
            out += "# FAP " + std::to_string(f.fap) + " " + std::string(f.name) + " (" +
                   std::string(info ? info->description : "") + ") at its full value ";
            vrml::appendVrmlFloat(out, f.value);
            out += std::string(" ") + (info ? std::string(unitName(info->unit)) : "") + "\n";
            const std::span<const glm::vec3> values[] = {neutral, posed};
            writeInterpolator(out, "FAP" + std::to_string(f.fap) + "_" + std::string(f.name) + "_" + ids[s], keys,
                              values);
        }
    }
}

// The surfaces the (restricted) sequence moves: those moved by a FAP some keyframe gives a value.
std::vector<bool> movedBySequence(const ExportPlan& plan, const CleanSequence& sequence, std::size_t surfaces)
{
    std::vector<bool> moved(surfaces, false);
    for (std::size_t s = 0; s < surfaces; ++s)
        for (std::size_t i : plan.fapsOfSurface[s])
            for (const Keyframe* k : sequence.keyframes)
                if (k->pose[plan.faps[i].fap] != 0.0f)
                    moved[s] = true;
    return moved;
}

void writeSequence(std::string& out, const vrml::Scene& scene, const MotionSet& motion, const ExportPlan& plan,
                   const CleanSequence& sequence, const std::vector<std::string>& ids, const std::vector<bool>& moved)
{
    std::vector<float> keys;
    std::vector<std::vector<std::vector<glm::vec3>>> frames;  // [keyframe][surface][vertex]
    for (const Keyframe* k : sequence.keyframes) {
        keys.push_back(k->time / sequence.duration);
        frames.push_back(posedPositions(scene, motion, restrictedPose(plan, k->pose)));
    }
    out += "# The test sequence (" + std::to_string(keys.size()) + " keyframes, ";
    vrml::appendVrmlFloat(out, sequence.duration);
    out += " s, looped): each moving surface's points at every keyframe, played by PlayClock.\n";
    out += "DEF PlayClock TimeSensor {\n  loop TRUE\n  cycleInterval ";
    vrml::appendVrmlFloat(out, sequence.duration);
    out += "\n}\n";
    std::string routes;
    for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
        if (!moved[s])
            continue;
        std::vector<std::span<const glm::vec3>> values;
        for (const auto& frame : frames)
            values.emplace_back(frame[s]);
        writeInterpolator(out, "Play_" + ids[s], keys, values);
        routes += "ROUTE PlayClock.fraction_changed TO Play_" + ids[s] + ".set_fraction\n";
        routes += "ROUTE Play_" + ids[s] + ".value_changed TO " + ids[s] + "_Coord.set_point\n";
    }
    out += routes;
}

vrml::WriteHooks::SurfaceHook movingSurfaceHook(const std::string& id, float creaseAngle)
{
    vrml::WriteHooks::SurfaceHook hook;
    hook.coordinateDef = id + "_Coord";
    hook.dropNormals = true;
    hook.creaseAngle = creaseAngle;
    return hook;
}

ExportResult writeText(const std::string& text, const std::string& path, ExportResult result)
{
    vrml::WriteOptions options;
    options.gzip = endsWith(path, ".gz");
    // Every interpolator repeats every point of its surface: the text of a dense face runs to hundreds of MB, where
    // zlib's fastest level saves three quarters of the time for a fifth more bytes.
    options.gzipLevel = text.size() > (64u << 20) ? 1 : -1;
    const vrml::WriteResult written = vrml::writeVrmlText(text, path, options);
    result.ok = written.ok;
    result.error = written.error;
    result.warnings.insert(result.warnings.end(), written.warnings.begin(), written.warnings.end());
    return result;
}

}  // namespace

std::vector<std::string> surfaceIdentifiers(const vrml::Scene& scene)
{
    std::set<std::string> reserved;
    for (const vrml::Surface& s : scene.surfaces)
        reserved.insert(vrml::vrmlName(s.name));
    std::set<std::string> taken;
    std::vector<std::string> ids;
    for (const vrml::Surface& s : scene.surfaces) {
        const std::string base = vrml::vrmlName(s.name);
        std::string id = base;
        for (int n = 2; taken.count(id) || reserved.count(id + "_Coord") || reserved.count("Play_" + id); ++n)
            id = base + "_" + std::to_string(n);
        taken.insert(id);
        ids.push_back(id);
    }
    return ids;
}

std::string animatedVrml(const vrml::Scene& scene, const MotionSet& motion, const AnimatedVrmlOptions& options,
                         const std::string& outputPath, ExportResult* result)
{
    const ExportPlan plan = planExport(scene, motion, options.faps);
    const CleanSequence sequence = cleanSequence(options.sequence);
    const std::vector<std::string> ids = surfaceIdentifiers(scene);
    const std::vector<bool> moved = movedBySequence(plan, sequence, scene.surfaces.size());
    std::vector<bool> moving(scene.surfaces.size(), false);
    for (std::size_t s = 0; s < moving.size(); ++s)
        moving[s] = moved[s] || (options.morphTargets && plan.moves(s));

    vrml::WriteHooks hooks;
    hooks.headerComments = {"Animated by fdpedit: MPEG-4 FAP morph targets as CoordinateInterpolators, and a test",
                            "sequence that plays on opening (TimeSensor PlayClock); see the comments at the end."};
    hooks.surface = [&](std::size_t s) {
        return moving[s] ? movingSurfaceHook(ids[s], options.creaseAngle) : vrml::WriteHooks::SurfaceHook{};
    };
    hooks.epilogue = [&](std::string& out) {
        if (options.morphTargets)
            writeMorphTargets(out, scene, plan, ids);
        if (!sequence.keyframes.empty())
            writeSequence(out, scene, motion, plan, sequence, ids, moved);
    };
    std::vector<std::string> warnings = plan.warnings;
    warnings.insert(warnings.end(), sequence.warnings.begin(), sequence.warnings.end());
    std::string text = vrml::sceneToVrml(scene, outputPath, &warnings, hooks);
    if (result) {
        result->warnings.insert(result->warnings.end(), warnings.begin(), warnings.end());
        result->morphTargets = options.morphTargets ? plan.faps.size() : 0;
        result->movingSurfaces = std::size_t(std::count(moving.begin(), moving.end(), true));
        result->keyframes = sequence.keyframes.size();
        if (sequence.keyframes.empty())
            result->warnings.push_back("no test sequence to play (fewer than 2 keyframes); no TimeSensor written");
    }
    return text;
}

ExportResult writeAnimatedVrml(const vrml::Scene& scene, const MotionSet& motion, const std::string& path,
                               const AnimatedVrmlOptions& options)
{
    ExportResult result;
    const std::string text = animatedVrml(scene, motion, options, path, &result);
    return writeText(text, path, std::move(result));
}

std::string posedVrml(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                      const std::string& outputPath, ExportResult* result, float creaseAngle)
{
    const ExportPlan plan = planExport(scene, motion);
    const std::vector<std::vector<glm::vec3>> posed = posedPositions(scene, motion, pose);
    const std::vector<std::string> ids = surfaceIdentifiers(scene);
    std::vector<bool> moving(scene.surfaces.size(), false);
    for (std::size_t s = 0; s < moving.size(); ++s)
        moving[s] = posed[s] != scene.surfaces[s].positions;
    vrml::WriteHooks hooks;
    hooks.headerComments = {"A posed still written by fdpedit (MPEG-4 FAPs applied to the neutral face)."};
    hooks.surface = [&](std::size_t s) {
        vrml::WriteHooks::SurfaceHook hook;
        if (moving[s]) {
            hook = movingSurfaceHook(ids[s], creaseAngle);
            hook.coordinateDef.clear();
            hook.positions = posed[s];
        }
        return hook;
    };
    std::vector<std::string> warnings;
    std::string text = vrml::sceneToVrml(scene, outputPath, &warnings, hooks);
    if (result) {
        result->warnings.insert(result->warnings.end(), warnings.begin(), warnings.end());
        result->movingSurfaces = std::size_t(std::count(moving.begin(), moving.end(), true));
        for (int fap = kFirstLowLevelFap; fap <= kLastFap; ++fap)
            if (pose[fap] != 0.0f && plan.indexOf(fap) < 0)
                result->warnings.push_back("FAP " + std::to_string(fap) + " " + std::string(findFap(fap)->name) +
                                           ": the motion has no morph target for it; the pose leaves it out");
    }
    return text;
}

ExportResult writePosedVrml(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose,
                            const std::string& path, float creaseAngle)
{
    ExportResult result;
    const std::string text = posedVrml(scene, motion, pose, path, &result, creaseAngle);
    return writeText(text, path, std::move(result));
}

}  // namespace fdp::motion
