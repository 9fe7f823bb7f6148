#include "export_plan.h"

#include "fap_table.h"
#include "vrml/normals.h"

#include <algorithm>

namespace fdp::motion {

namespace {

bool movesAnything(const SurfaceDisplacement& d)
{
    const std::size_t n = std::min(d.vertices.size(), d.offsets.size());
    for (std::size_t i = 0; i < n; ++i)
        if (d.offsets[i] != glm::vec3(0.0f))
            return true;
    return false;
}

}  // namespace

Sequence standardSequence() { return {testSequence(), testSequenceDuration()}; }

int ExportPlan::indexOf(int fap) const
{
    for (std::size_t i = 0; i < faps.size(); ++i)
        if (faps[i].fap == fap)
            return int(i);
    return -1;
}

ExportPlan planExport(const vrml::Scene& scene, const MotionSet& motion, std::span<const int> faps)
{
    ExportPlan plan;
    plan.fapsOfSurface.resize(scene.surfaces.size());
    std::vector<int> wanted(faps.begin(), faps.end());
    if (wanted.empty())
        for (const MorphTarget& t : motion.targets)
            wanted.push_back(t.fap);
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    for (int number : wanted) {
        const FapInfo* info = findFap(number);
        const MorphTarget* target = motion.find(number);
        if (!info || !target || target->value == 0.0f) {
            plan.warnings.push_back("FAP " + std::to_string(number) +
                                    (info ? " " + std::string(info->name) : std::string()) +
                                    (info ? ": the motion has no morph target for it; not exported"
                                          : ": no such low-level FAP; not exported"));
            continue;
        }
        const std::size_t index = plan.faps.size();
        plan.faps.push_back({number, info->name, info->fullValue, target});
        for (const SurfaceDisplacement& d : target->surfaces)
            if (d.surface >= 0 && std::size_t(d.surface) < scene.surfaces.size() && movesAnything(d))
                plan.fapsOfSurface[std::size_t(d.surface)].push_back(index);
    }
    return plan;
}

std::vector<glm::vec3> denseOffsets(const ExportedFap& fap, int surface, std::size_t vertexCount)
{
    std::vector<glm::vec3> offsets(vertexCount, glm::vec3(0.0f));
    const float scale = fap.scale();
    for (const SurfaceDisplacement& d : fap.target->surfaces) {
        if (d.surface != surface)
            continue;
        const std::size_t n = std::min(d.vertices.size(), d.offsets.size());
        for (std::size_t i = 0; i < n; ++i)
            if (d.vertices[i] < vertexCount)
                offsets[d.vertices[i]] = scale * d.offsets[i];
    }
    return offsets;
}

Pose restrictedPose(const ExportPlan& plan, const Pose& pose)
{
    Pose out;
    for (const ExportedFap& f : plan.faps)
        out[f.fap] = pose[f.fap];
    return out;
}

std::vector<std::vector<glm::vec3>> posedPositions(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose)
{
    std::vector<std::vector<glm::vec3>> positions;
    positions.reserve(scene.surfaces.size());
    for (const vrml::Surface& s : scene.surfaces)
        positions.push_back(s.positions);
    addPose(motion, pose, positions);
    return positions;
}

std::vector<glm::vec3> computedNormals(const vrml::Surface& surface, std::span<const glm::vec3> positions)
{
    const vrml::RenderMesh& r = surface.render;
    const bool parallel = !r.positionOf.empty() && surface.renderTriangles().size() == surface.triangles.size();
    const std::vector<vrml::Triangle>& triangles = parallel ? surface.renderTriangles() : surface.triangles;
    const std::vector<glm::vec3> corners = vrml::computeCornerNormals(positions, surface.triangles, kMovedCreaseAngle);
    std::vector<glm::vec3> normals(parallel ? r.positionOf.size() : positions.size(), glm::vec3(0, 0, 1));
    for (std::size_t t = 0; t < triangles.size() && 3 * t + 2 < corners.size(); ++t)
        for (int c = 0; c < 3; ++c)
            if (triangles[t].v[c] < normals.size())
                normals[triangles[t].v[c]] = corners[3 * t + std::size_t(c)];
    return normals;
}

vrml::Scene posedScene(const vrml::Scene& scene, const MotionSet& motion, const Pose& pose)
{
    vrml::Scene posed = scene;
    std::vector<std::vector<glm::vec3>> positions = posedPositions(scene, motion, pose);
    for (std::size_t s = 0; s < posed.surfaces.size(); ++s) {
        vrml::Surface& surface = posed.surfaces[s];
        if (positions[s] == surface.positions)
            continue;
        surface.positions = std::move(positions[s]);
        if (!surface.render.normals.empty() && surface.render.normals.size() == surface.render.positionOf.size())
            surface.render.normals = computedNormals(surface, surface.positions);
    }
    return posed;
}

CleanSequence cleanSequence(const Sequence& sequence)
{
    CleanSequence out;
    for (const Keyframe& k : sequence.keyframes) {
        if (k.time < 0.0f || (!out.keyframes.empty() && k.time <= out.keyframes.back()->time)) {
            out.warnings.push_back("test sequence: the keyframe at " + std::to_string(k.time) +
                                   " s is not after the one before it; left out");
            continue;
        }
        out.keyframes.push_back(&k);
    }
    if (out.keyframes.size() < 2) {
        out.keyframes.clear();
        return out;
    }
    out.duration = std::max(sequence.duration, out.keyframes.back()->time);
    return out;
}

}  // namespace fdp::motion
