// The peer for loading: Coin3D (Debian's libcoin-dev, the VRML97 library FreeCAD uses) reading the same generated
// faces as vrml_load_bench with SoDB::readAll and collecting their triangles with an SoCallbackAction, world-space
// corners included: the least a viewer built on Coin does before it can draw or pick. Same counters as
// vrml_load_bench, so scripts/bench can set the two side by side (they run one after the other, so compare
// ratios, each against the floor of its own run).

#include "bench_support.h"

#include "sys/memory_tuning.h"

#include <benchmark/benchmark.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/VRMLnodes/SoVRMLCoordinate.h>
#include <Inventor/VRMLnodes/SoVRMLImageTexture.h>
#include <Inventor/VRMLnodes/SoVRMLIndexedFaceSet.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace {

struct Collected {
    std::vector<float> corners;  // world space, three per triangle corner
    std::size_t faceSets = 0;
    std::size_t points = 0;
};

SoCallbackAction::Response onFaceSet(void* data, SoCallbackAction*, const SoNode* node)
{
    auto& out = *static_cast<Collected*>(data);
    ++out.faceSets;
    const auto* ifs = static_cast<const SoVRMLIndexedFaceSet*>(node);
    if (const SoNode* coord = ifs->coord.getValue())
        if (coord->isOfType(SoVRMLCoordinate::getClassTypeId()))
            out.points += std::size_t(static_cast<const SoVRMLCoordinate*>(coord)->point.getNum());
    return SoCallbackAction::CONTINUE;
}

void onTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* a, const SoPrimitiveVertex* b,
                const SoPrimitiveVertex* c)
{
    auto& out = *static_cast<Collected*>(data);
    const SbMatrix& m = action->getModelMatrix();
    for (const SoPrimitiveVertex* v : {a, b, c}) {
        SbVec3f world;
        m.multVecMatrix(v->getPoint(), world);
        out.corners.insert(out.corners.end(), {world[0], world[1], world[2]});
    }
}

SoCallbackAction::Response skipTexture(void*, SoCallbackAction*, const SoNode*) { return SoCallbackAction::PRUNE; }

// Returns the number of points of the face sets, or -1 when Coin cannot read the file.
std::int64_t readWithCoin(const std::string& path, std::size_t& triangles)
{
    SoInput input;
    if (!input.openFile(path.c_str()))
        return -1;
    SoSeparator* root = SoDB::readAll(&input);
    input.closeFile();
    if (!root)
        return -1;
    root->ref();
    Collected out;
    SoCallbackAction action{SbViewportRegion(1280, 800)};
    action.addPreCallback(SoVRMLIndexedFaceSet::getClassTypeId(), onFaceSet, &out);
    action.addTriangleCallback(SoVRMLIndexedFaceSet::getClassTypeId(), onTriangle, &out);
    action.addPreCallback(SoVRMLImageTexture::getClassTypeId(), skipTexture, nullptr);
    action.apply(root);
    root->unref();
    triangles = out.corners.size() / 9;
    benchmark::DoNotOptimize(out.corners.data());
    return std::int64_t(out.points);
}

void BM_CoinLoad(benchmark::State& state)
{
    const std::string& path = fdp::bench::modelFile(std::size_t(state.range(0)));
    if (path.empty()) {
        state.SkipWithError("cannot generate the model file");
        return;
    }
    std::int64_t vertices = 0;
    std::size_t triangles = 0, peak = 0;
    bool first = true;
    for (auto _ : state) {
        fdp::bench::PeakProbe probe;
        if (first) {
            state.PauseTiming();
            probe.start();
            state.ResumeTiming();
        }
        vertices = readWithCoin(path, triangles);
        if (vertices < 0) {
            state.SkipWithError("Coin cannot read the model file");
            return;
        }
        if (first) {
            state.PauseTiming();
            peak = probe.peakDelta();
            state.ResumeTiming();
            first = false;
        }
    }
    const auto fileBytes = std::int64_t(std::filesystem::file_size(path));
    state.SetBytesProcessed(fileBytes * std::int64_t(state.iterations()));
    state.SetItemsProcessed(vertices * std::int64_t(state.iterations()));
    state.counters["vertices"] = double(vertices);
    state.counters["triangles"] = double(triangles);
    state.counters["file_MB"] = double(fileBytes) / 1e6;
    state.counters["peak_MB"] = double(peak) / 1e6;
    state.counters["peak_B_per_vertex"] = vertices > 0 ? double(peak) / double(vertices) : 0.0;
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (std::size_t n : fdp::bench::kSizes)
        b->Arg(std::int64_t(n));
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_CoinLoad)->Apply(sizes);

// The same memory set-up as fdpedit's loader gets (src/sys/memory_tuning.h), so neither side is favoured.
int main(int argc, char** argv)
{
    fdp::sys::relaunchWithMemoryTuning(argv);
    SoDB::init();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    SoDB::finish();
    return 0;
}
