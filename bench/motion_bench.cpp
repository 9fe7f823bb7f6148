// Motion (issue 18): cloning the guide's motion (facegen::generateMotion on the 14k standard guide) onto a 100k
// generated face (variant 3) against loading that face from its VRML file, alternated iteration by iteration in
// one benchmark so both see the machine in the same state (goal: cloning under 2 s on 2 cores); and a pose with
// every FAP nonzero applied at 100k vertices (goal: under 16 ms, one frame), and validation's motion check, against
// the same load.
// Run with --benchmark_repetitions=3 or so and read the ratios.

#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "facegen/face_motion.h"
#include "motion/clone.h"
#include "motion/fap_table.h"
#include "motion/motion_check.h"
#include "motion/motion_set.h"
#include "vrml/loader.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace fdp;
namespace fs = std::filesystem;

facegen::FaceOptions options(int variant, std::size_t vertices)
{
    facegen::FaceOptions o;
    o.variant = variant;
    o.targetVertices = vertices;
    o.normals = false;
    o.texCoords = false;
    return o;
}

// The guide in memory, its polygons fanned into triangles as a VRML scene has them, with its points and motion.
struct Guide {
    facegen::FaceModel model = facegen::generateFace(options(0, 14000));
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    ModelGeometry geometry;
    FdpFile points = facegen::toFdpFile(model, "guide");
    motion::MotionSet motion = facegen::generateMotion(model);

    Guide()
    {
        for (const facegen::FaceSurface& s : model.surfaces) {
            auto& tris = triangles.emplace_back();
            for (const std::vector<std::uint32_t>& f : s.faces)
                for (std::size_t k = 2; k < f.size(); ++k)
                    tris.push_back({f[0], f[k - 1], f[k]});
        }
        geometry = geometryOf(model);
        for (std::size_t s = 0; s < geometry.size(); ++s)
            geometry[s].triangles = TriangleView::of(triangles[s]);
    }
};

const Guide& guide()
{
    static const Guide g;
    return g;
}

// The 100k target written once to a folder of its own (removed at exit), with its true points.
struct Target {
    fs::path folder;
    std::string path;
    FdpFile points;
    std::size_t vertices = 0;

    Target()
    {
        folder = fs::temp_directory_path() / ("fdp-motion-bench-" + std::to_string(::getpid()));
        fs::create_directories(folder);
        path = (folder / "target.wrl").string();
        const facegen::FaceModel model = facegen::generateFace(options(3, 100'000));
        vertices = model.vertexCount();
        points = facegen::toFdpFile(model, "target.wrl");
        std::string error;
        if (!facegen::writeVrmlFile(model, path, &error)) {
            std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), error.c_str());
            path.clear();
        }
    }
    ~Target()
    {
        std::error_code ignored;
        fs::remove_all(folder, ignored);
    }
};

const Target& target()
{
    static const Target t;
    return t;
}

double since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

double fastest(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

// Load, then clone onto what was loaded; each timed on its own.
void BM_CloneVsLoad(benchmark::State& state)
{
    const Guide& g = guide();
    const Target& t = target();
    if (t.path.empty()) {
        state.SkipWithError("cannot write the target");
        return;
    }
    std::vector<double> loads, clones;
    std::size_t morphTargets = 0, correspondences = 0;
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        vrml::LoadResult loaded = vrml::loadFile(t.path);
        loads.push_back(since(start));
        if (!loaded.ok()) {
            state.SkipWithError(loaded.errorMessage().c_str());
            return;
        }
        const ModelGeometry geometry = geometryOf(*loaded.scene);
        motion::CloneInput in{&g.geometry, &g.points, &g.motion, &geometry, &t.points};
        start = std::chrono::steady_clock::now();
        const motion::CloneResult r = motion::cloneMotion(in);
        clones.push_back(since(start));
        morphTargets = r.motion.targets.size();
        correspondences = std::size_t(r.report.correspondences);
    }
    state.counters["vertices"] = double(t.vertices);
    state.counters["morph_targets"] = double(morphTargets);
    state.counters["correspondences"] = double(correspondences);
    state.counters["load_ms"] = fastest(loads);
    state.counters["clone_ms"] = fastest(clones);
    state.counters["clone_per_load"] = fastest(clones) / fastest(loads);
}

// The target loaded and the guide's motion cloned onto it, once per benchmark; null (the benchmark skipped, saying
// why) when the target cannot be written or read.
struct ClonedTarget {
    vrml::Scene scene;
    ModelGeometry geometry;
    motion::CloneResult cloned;
};

std::unique_ptr<ClonedTarget> clonedTarget(benchmark::State& state)
{
    const Guide& g = guide();
    const Target& t = target();
    if (t.path.empty()) {
        state.SkipWithError("cannot write the target");
        return nullptr;
    }
    vrml::LoadResult loaded = vrml::loadFile(t.path);
    if (!loaded.ok()) {
        state.SkipWithError(loaded.errorMessage().c_str());
        return nullptr;
    }
    auto out = std::make_unique<ClonedTarget>();
    out->scene = std::move(*loaded.scene);
    out->geometry = geometryOf(out->scene);
    out->cloned = motion::cloneMotion({&g.geometry, &g.points, &g.motion, &out->geometry, &t.points});
    return out;
}

// Every FAP at half its full value on the cloned motion, posed into buffers kept between frames (as the view
// does), against the load once per iteration.
void BM_PoseVsLoad(benchmark::State& state)
{
    const Target& t = target();
    const std::unique_ptr<ClonedTarget> c = clonedTarget(state);
    if (!c)
        return;
    const ModelGeometry& geometry = c->geometry;
    const motion::CloneResult& cloned = c->cloned;
    motion::Pose pose;
    for (const motion::FapInfo& fap : motion::lowLevelFaps())
        pose[fap.number] = 0.5f * fap.fullValue;
    std::vector<std::span<const glm::vec3>> neutral;
    for (const SurfaceGeometry& s : geometry)
        neutral.push_back(s.positions);
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<double> loads, poses;
    std::size_t moved = 0;
    for (const motion::MorphTarget& m : cloned.motion.targets)
        for (const motion::SurfaceDisplacement& d : m.surfaces)
            moved += d.vertices.size();
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        for (int frame = 0; frame < 10; ++frame) {
            motion::applyPose(cloned.motion, pose, neutral, positions);
            benchmark::DoNotOptimize(positions.data());
        }
        poses.push_back(since(start) / 10.0);
        start = std::chrono::steady_clock::now();
        vrml::LoadResult again = vrml::loadFile(t.path);
        benchmark::DoNotOptimize(again.scene);
        loads.push_back(since(start));
    }
    state.counters["vertices"] = double(t.vertices);
    state.counters["offsets"] = double(moved);
    state.counters["load_ms"] = fastest(loads);
    state.counters["pose_ms"] = fastest(poses);
    state.counters["pose_per_load"] = fastest(poses) / fastest(loads);
}

// Validation's motion check (every morph target at its full value, every skin triangle) on the cloned motion,
// against the load.
void BM_CheckVsLoad(benchmark::State& state)
{
    const Target& t = target();
    const std::unique_ptr<ClonedTarget> c = clonedTarget(state);
    if (!c)
        return;
    const ModelGeometry& geometry = c->geometry;
    const motion::CloneResult& cloned = c->cloned;
    std::vector<double> loads, checks;
    std::size_t stretched = 0;
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        const motion::MotionCheckResult r = motion::checkMotion(geometry, t.points, cloned.motion);
        checks.push_back(since(start));
        stretched = r.stretched.size();
        start = std::chrono::steady_clock::now();
        vrml::LoadResult again = vrml::loadFile(t.path);
        benchmark::DoNotOptimize(again.scene);
        loads.push_back(since(start));
    }
    state.counters["stretched"] = double(stretched);
    state.counters["load_ms"] = fastest(loads);
    state.counters["check_ms"] = fastest(checks);
    state.counters["check_per_load"] = fastest(checks) / fastest(loads);
}

BENCHMARK(BM_CloneVsLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_PoseVsLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_CheckVsLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
