// The renderer on OSMesa (llvmpipe, software) at 1280x800 in solid mode, on the generated faces of 10k to 3M
// vertices: the upload of a loaded scene (Renderer::setScene), the first frame after loading (upload and one
// frame, what the artist waits for once the file is read), a frame of a scene already uploaded, and the resident
// memory of the process with the model shown. Each frame is waited for by reading one depth value back.
// Resident memory is only meaningful in a fresh process: scripts/bench runs BM_ResidentWithModelShown alone, one
// size per process.

#include "bench_support.h"

#include "render/camera.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "sys/memory_tuning.h"
#include "vrml/loader.h"

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace {

using namespace fdp;

constexpr int kWidth = 1280, kHeight = 800;

render::OsMesaContext* context()
{
    static std::unique_ptr<render::OsMesaContext> c = [] {
        std::string error;
        auto made = render::OsMesaContext::create(kWidth, kHeight, &error);
        if (!made)
            std::fprintf(stderr, "no OSMesa context: %s\n", error.c_str());
        return made;
    }();
    return c.get();
}

// The loaded model of the benchmark's size, kept until another size is asked for (a 3M scene is large).
const vrml::Scene* scene(benchmark::State& state)
{
    static std::size_t loadedSize = 0;
    static std::optional<vrml::Scene> loaded;
    const auto size = std::size_t(state.range(0));
    if (loadedSize != size) {
        loaded.reset();
        loadedSize = size;
        const std::string& path = bench::modelFile(size);
        if (!path.empty()) {
            vrml::LoadResult r = vrml::loadFile(path);
            loaded = std::move(r.scene);
        }
    }
    if (!loaded)
        state.SkipWithError("cannot load the model");
    return loaded ? &*loaded : nullptr;
}

std::unique_ptr<render::Renderer> makeRenderer(benchmark::State& state)
{
    std::string error;
    std::unique_ptr<render::Renderer> r =
        context() ? render::Renderer::create(render::OsMesaContext::procAddress(), &error) : nullptr;
    if (!r)
        state.SkipWithError(("no renderer: " + error).c_str());
    return r;
}

struct View {
    render::Camera camera;
    render::Viewport viewport{kWidth, kHeight, 1.0f};
    render::RenderSettings settings;

    explicit View(const vrml::Scene& s)
    {
        const vrml::Bounds b = s.bounds();
        camera.frame(b.min, b.max);
        settings.mode = render::RenderMode::Solid;
    }
};

// Draws one frame and waits until it is done.
void drawFrame(render::Renderer& renderer, const View& view, std::span<const render::Marker> markers = {})
{
    renderer.render(view.camera, view.viewport, view.settings, markers);
    benchmark::DoNotOptimize(renderer.readDepth(kWidth / 2, kHeight / 2));
}

void counters(benchmark::State& state, const vrml::Scene& s, std::size_t peak)
{
    const auto vertices = std::int64_t(s.vertexCount());
    state.SetItemsProcessed(vertices * std::int64_t(state.iterations()));
    state.counters["vertices"] = double(vertices);
    state.counters["triangles"] = double(s.triangleCount());
    state.counters["peak_MB"] = double(peak) / 1e6;
    state.counters["peak_B_per_vertex"] = vertices > 0 ? double(peak) / double(vertices) : 0.0;
}

// Runs `work` per iteration, measuring the peak memory of the first.
template <typename Work>
std::size_t measured(benchmark::State& state, Work&& work)
{
    std::size_t peak = 0;
    bool first = true;
    for (auto _ : state) {
        bench::PeakProbe probe;
        if (first) {
            state.PauseTiming();
            probe.start();
            state.ResumeTiming();
        }
        work();
        if (first) {
            state.PauseTiming();
            peak = probe.peakDelta();
            state.ResumeTiming();
            first = false;
        }
    }
    return peak;
}

void BM_Upload(benchmark::State& state)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    const std::size_t peak = measured(state, [&] {
        renderer->setScene(s);
        benchmark::DoNotOptimize(renderer->readDepth(0, 0));
    });
    counters(state, *s, peak);
}

void BM_FirstFrame(benchmark::State& state)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    const View view(*s);
    const std::size_t peak = measured(state, [&] {
        renderer->setScene(s);
        drawFrame(*renderer, view);
    });
    counters(state, *s, peak);
}

// Orbits a little every frame, as while the artist turns the head: at full quality, or as while a drag is in
// progress (RenderSettings::interactive: heavy scenes single-sampled, and from 2x
// Renderer::kDefaultInteractiveTriangles triangles drawn with their coarse triangles).
void orbitingFrames(benchmark::State& state, bool interactive)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    View view(*s);
    view.settings.interactive = interactive;
    view.settings.progressive = interactive;  // as the editor: moving frames keep the preview of the next rest
    renderer->setScene(s);
    drawFrame(*renderer, view);
    const glm::vec2 centre(kWidth / 2.0f, kHeight / 2.0f);
    const std::size_t peak = measured(state, [&] {
        view.camera.orbit(centre, centre + glm::vec2(2.0f, 0.0f), view.viewport);
        drawFrame(*renderer, view);
    });
    counters(state, *s, peak);
    state.counters["coarse_frames"] = double(renderer->frameStats().coarseFrames);
}

void BM_Frame(benchmark::State& state) { orbitingFrames(state, false); }
void BM_InteractiveFrame(benchmark::State& state) { orbitingFrames(state, true); }

// 84 markers spread over the first surface (the skin), the first of them current.
std::vector<render::Marker> spreadMarkers(const vrml::Scene& s)
{
    std::vector<render::Marker> markers(84);
    const vrml::Surface& skin = s.surfaces.front();
    for (std::size_t i = 0; i < markers.size(); ++i)
        markers[i].position = skin.positions[i * skin.positions.size() / markers.size()];
    markers[0].kind = render::MarkerKind::Current;
    return markers;
}

// The camera comes to rest after a drag: the frames the editor draws from then on (RenderSettings::progressive,
// the markers pulsing), until the full-quality picture is complete. The time of an iteration is that wait; the
// counters give the frames it took and the longest of them, which is how long the window cannot answer.
void BM_CameraStops(benchmark::State& state)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    View view(*s);
    view.settings.progressive = true;
    renderer->setScene(s);
    const std::vector<render::Marker> markers = spreadMarkers(*s);
    const auto frame = [&] { drawFrame(*renderer, view, markers); };
    frame();
    const glm::vec2 centre(kWidth / 2.0f, kHeight / 2.0f);
    double longest = 0.0;
    std::uint64_t frames = 0;
    int phase = 0;
    for (auto _ : state) {
        state.PauseTiming();
        view.camera.orbit(centre, centre + glm::vec2(2.0f, 0.0f), view.viewport);
        view.settings.interactive = true;  // the drag's last frame
        frame();
        view.settings.interactive = false;
        state.ResumeTiming();
        do {
            const auto start = std::chrono::steady_clock::now();
            view.settings.pulsePhase = float(++phase % 30) / 30.0f;
            frame();
            longest = std::max(
                longest, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            ++frames;
        } while (renderer->refining());
    }
    counters(state, *s, 0);
    state.counters["frames"] = double(frames) / double(std::max<benchmark::IterationCount>(1, state.iterations()));
    state.counters["longest_frame_ms"] = longest;
}

// A frame in which only the markers change (the current point pulses at 30 Hz, the hover ring follows the
// cursor) while the camera rests: heavy scenes reuse their scene layer (Renderer::kDefaultSceneCacheTriangles).
void BM_MarkerFrame(benchmark::State& state)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    View view(*s);
    renderer->setScene(s);
    drawFrame(*renderer, view);
    std::vector<render::Marker> markers = spreadMarkers(*s);
    int phase = 0;
    const std::size_t peak = measured(state, [&] {
        view.settings.pulsePhase = float(++phase % 30) / 30.0f;
        drawFrame(*renderer, view, markers);
    });
    counters(state, *s, peak);
    state.counters["reused_frames"] = double(renderer->frameStats().reusedFrames);
}

// The baseline of a frame: the same 1280x800 frame with nothing in it (background, multisample resolve, present).
void BM_EmptyFrame(benchmark::State& state)
{
    std::unique_ptr<render::Renderer> renderer = makeRenderer(state);
    if (!renderer)
        return;
    const vrml::Scene empty;
    View view(empty);
    renderer->setScene(nullptr);
    drawFrame(*renderer, view);
    for (auto _ : state)
        drawFrame(*renderer, view);
}

// Load, upload, one frame; then the whole process's resident size per vertex, and what each step added to it
// (malloc_trim after each, so freed heap does not count): the scene, the GL buffers (in the process on llvmpipe),
// and what the first frame left behind (llvmpipe's binned triangles). Run alone in its process.
void BM_ResidentWithModelShown(benchmark::State& state)
{
    const std::string& path = bench::modelFile(std::size_t(state.range(0)));
    std::unique_ptr<render::Renderer> renderer = path.empty() ? nullptr : makeRenderer(state);
    if (!renderer)
        return;
    const auto trimmedResident = [] {
        ::malloc_trim(0);
        return double(bench::residentBytes());
    };
    double before = 0, loaded = 0, uploaded = 0, resident = 0;
    std::size_t vertices = 0;
    for (auto _ : state) {
        renderer->setScene(nullptr);
        before = trimmedResident();
        std::optional<vrml::Scene> s;
        {
            vrml::LoadResult r = vrml::loadFile(path);
            if (!r.ok()) {
                state.SkipWithError(r.errorMessage().c_str());
                return;
            }
            s = std::move(r.scene);
        }
        loaded = trimmedResident();
        renderer->setScene(&*s);
        uploaded = trimmedResident();
        drawFrame(*renderer, View(*s));
        resident = trimmedResident();
        vertices = s->vertexCount();
        renderer->setScene(nullptr);
    }
    const double v = double(vertices);
    state.SetItemsProcessed(std::int64_t(vertices) * std::int64_t(state.iterations()));
    state.counters["vertices"] = v;
    state.counters["rss_MB"] = resident / 1e6;
    state.counters["rss_B_per_vertex"] = resident / v;
    state.counters["scene_B_per_vertex"] = (loaded - before) / v;
    state.counters["gl_B_per_vertex"] = (uploaded - loaded) / v;
    state.counters["frame_B_per_vertex"] = (resident - uploaded) / v;
}

// A slider of the Motion panel moved: every surface posed again (Renderer::setSurfacePositions, two poses in turn
// so no driver can skip an unchanged buffer) and one frame drawn, against BM_Upload and BM_FirstFrame, what the same
// change would cost through setScene. The pose's own arithmetic (motion::applyPose) is in bench/motion_bench.
void poseFrames(benchmark::State& state, bool draw)
{
    const vrml::Scene* s = scene(state);
    std::unique_ptr<render::Renderer> renderer = s ? makeRenderer(state) : nullptr;
    if (!renderer)
        return;
    const View view(*s);
    renderer->setScene(s);
    drawFrame(*renderer, view);
    std::vector<std::vector<glm::vec3>> poses[2];
    for (int k = 0; k < 2; ++k)
        for (const vrml::Surface& surface : s->surfaces) {
            poses[k].push_back(surface.positions);
            for (std::size_t i = 0; i < surface.positions.size(); i += 3)
                poses[k].back()[i].y += k == 0 ? 0.002f : -0.002f;
        }
    int turn = 0;
    const std::size_t peak = measured(state, [&] {
        const std::vector<std::vector<glm::vec3>>& pose = poses[turn++ % 2];
        for (std::size_t i = 0; i < pose.size(); ++i)
            renderer->setSurfacePositions(int(i), pose[i]);
        if (draw)
            drawFrame(*renderer, view);
        else
            benchmark::DoNotOptimize(renderer->readDepth(0, 0));
    });
    counters(state, *s, peak);
}

void BM_PoseSurfaces(benchmark::State& state) { poseFrames(state, false); }
void BM_PosedFrame(benchmark::State& state) { poseFrames(state, true); }

void sizes(benchmark::internal::Benchmark* b)
{
    for (std::size_t n : bench::kSizes)
        b->Arg(std::int64_t(n));
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Upload)->Apply(sizes);
BENCHMARK(BM_FirstFrame)->Apply(sizes);
BENCHMARK(BM_Frame)->Apply(sizes);
BENCHMARK(BM_InteractiveFrame)->Apply(sizes);
BENCHMARK(BM_MarkerFrame)->Apply(sizes);
BENCHMARK(BM_CameraStops)->Apply(sizes);
BENCHMARK(BM_PoseSurfaces)->Apply(sizes);
BENCHMARK(BM_PosedFrame)->Apply(sizes);
BENCHMARK(BM_EmptyFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ResidentWithModelShown)->Apply(sizes)->Iterations(1);

int main(int argc, char** argv)
{
    fdp::sys::relaunchWithMemoryTuning(argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
