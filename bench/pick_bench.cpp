// pickVertex on big point clouds, against the cost of merely transforming every vertex once (BM_TransformPass):
// the pick should cost no more than about one transform pass, and stay within 2 ms at 1M vertices. Times are wall
// clock (UseRealTime), since the pick shares its scan with a helper thread. Run with --benchmark_repetitions=10
// or so on a shared machine and read the _min rows.

#include "render/camera.h"
#include "render/picking.h"

#include <benchmark/benchmark.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <random>
#include <vector>

namespace {

using fdp::render::Camera;
using fdp::render::DepthSampler;
using fdp::render::PickQuery;
using fdp::render::PickSurface;
using fdp::render::Viewport;

const Viewport kViewport{1920, 1080, 1.0f};

// A bumpy unit sphere, shuffled so that memory order says nothing about screen position (as in a real mesh
// whose vertex order follows its modelling history). Built once per size.
const std::vector<glm::vec3>& cloud(std::size_t n)
{
    static std::map<std::size_t, std::vector<glm::vec3>> cache;
    std::vector<glm::vec3>& points = cache[n];
    if (points.empty()) {
        std::mt19937 rng(12345);
        std::normal_distribution<float> gauss(0.0f, 1.0f);
        std::uniform_real_distribution<float> bump(0.95f, 1.05f);
        points.reserve(n);
        while (points.size() < n) {
            const glm::vec3 g(gauss(rng), gauss(rng), gauss(rng));
            const float len = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
            if (len > 1e-6f)
                points.push_back(g * (bump(rng) / len));
        }
    }
    return points;
}

// The cloud's bounding sphere (radius 1.05) fills the view's height: the cursor in the middle has the front and
// the back of the sphere under it, a few hundred vertices within 8 px at 1M.
Camera framedCamera()
{
    Camera camera;
    camera.frame(glm::vec3(-0.61f), glm::vec3(0.61f));
    return camera;
}

void pick(benchmark::State& state, bool withSampler)
{
    const std::vector<glm::vec3>& points = cloud(std::size_t(state.range(0)));
    const Camera camera = framedCamera();
    const PickSurface surface{points, true};
    PickQuery query;
    query.cursor = glm::vec2(kViewport.width / 2.0f, kViewport.height / 2.0f);
    // 8 px from 100k vertices on; a sparser cloud gets a wider box, so that something lies under the cursor.
    query.radius = 8.0f * std::max(1.0f, std::sqrt(100'000.0f / float(points.size())));
    const DepthSampler sampler = [](int, int) { return 1.0f; };
    int found = 0;
    for (auto _ : state) {
        const fdp::render::PickResult r =
            fdp::render::pickVertex(camera, kViewport, {&surface, 1}, query, withSampler ? &sampler : nullptr);
        found += r ? 1 : 0;
        benchmark::DoNotOptimize(r);
    }
    if (found != int(state.iterations()))
        state.SkipWithError("nothing picked");
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
}

void BM_Pick(benchmark::State& state) { pick(state, false); }
void BM_PickWithDepthSampler(benchmark::State& state) { pick(state, true); }

// The baseline: one pass of the view-projection transform over every vertex into a reused buffer.
void BM_TransformPass(benchmark::State& state)
{
    const std::vector<glm::vec3>& points = cloud(std::size_t(state.range(0)));
    const Camera camera = framedCamera();
    const glm::mat4 viewProjection = camera.projectionMatrix(kViewport) * camera.viewMatrix();
    std::vector<glm::vec4> clip(points.size());
    for (auto _ : state) {
        for (std::size_t i = 0; i < points.size(); ++i)
            clip[i] = viewProjection * glm::vec4(points[i], 1.0f);
        benchmark::DoNotOptimize(clip.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));
}

// On a shared machine the mean and median carry other processes' load; with --benchmark_repetitions=N the
// minimum is the closest to the code's own cost.
double minimum(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

}  // namespace

BENCHMARK(BM_TransformPass)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Arg(3'000'000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);
BENCHMARK(BM_Pick)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Arg(3'000'000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);
BENCHMARK(BM_PickWithDepthSampler)
    ->Arg(1'000'000)
    ->Arg(3'000'000)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->ComputeStatistics("min", minimum);

BENCHMARK_MAIN();
