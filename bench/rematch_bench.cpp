// Re-matching a .fdp against a re-modelled face: 84 points and 400 lip vertices whose vertices all moved up by
// 50 indices (vertices added at the front), on generated grids of 100k and 1M vertices. The baseline in the
// same run is one pass over the model's vertices (a distance per vertex), the least any matcher must read;
// without the grid the matcher would make one such pass per item.
#include "fdp/rematch.h"

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include <vector>

namespace {

struct Setup {
    std::vector<glm::vec3> before, after;
    fdp::FdpFile file;
};

Setup makeSetup(int vertices)
{
    Setup s;
    const int side = 317;
    for (int i = 0; i < vertices; ++i)
        s.before.push_back(
            {float(i % side) * 0.01f, float((i / side) % side) * 0.01f, float(i / (side * side)) * 0.01f});
    s.after.assign(50, glm::vec3(-5.0f));
    s.after.insert(s.after.end(), s.before.begin(), s.before.end());
    const auto at = [&s](int v) {
        const glm::vec3 p = s.before[std::size_t(v)];
        return fdp::Position{p.x, p.y, p.z};
    };
    int k = 0;
    for (const fdp::FeaturePointInfo& info : fdp::standardFeaturePoints()) {
        const int v = (997 * k++ + 13) % vertices;
        s.file.points.push_back({info.id.group, info.id.index, at(v), 0, v});
    }
    for (int i = 0; i < 400; ++i) {
        const int v = (501 * i + 7) % vertices;
        (i % 2 ? s.file.upperLip : s.file.lowerLip).push_back({at(v), 0, v, true});
    }
    return s;
}

void BM_Rematch(benchmark::State& state)
{
    const Setup s = makeSetup(int(state.range(0)));
    const fdp::ModelGeometry model = {{"Skin", s.after, {}}};
    for (auto _ : state) {
        fdp::RematchResult r = fdp::rematch(s.file, model);
        benchmark::DoNotOptimize(r);
    }
    state.counters["items"] = double(s.file.points.size() + s.file.upperLip.size() + s.file.lowerLip.size());
}

void BM_OnePassBaseline(benchmark::State& state)
{
    const Setup s = makeSetup(int(state.range(0)));
    const glm::vec3 probe{1.0f, 2.0f, 0.5f};
    for (auto _ : state) {
        float best = 1e30f;
        for (const glm::vec3& p : s.after)
            best = std::min(best, glm::distance(p, probe));
        benchmark::DoNotOptimize(best);
    }
}

}  // namespace

BENCHMARK(BM_OnePassBaseline)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Rematch)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
