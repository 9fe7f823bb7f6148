// Loading big VRML97 models stage by stage, against a floor: reading the same file in 1 MiB pieces and converting
// every number in it with std::from_chars, which no parser that looks at every number can beat. The stages are
// the loader's own: parse (text to nodes, vrml::parseVrml) and flatten (nodes to world-space surfaces,
// vrml::flattenScene); load is vrml::loadFile, the two together. The models are generated faces of 10k to 3M
// vertices (bench_support.h). Counters: throughput (bytes_per_second of the file, items_per_second = vertices),
// and the peak resident memory a stage adds (peak_MB, peak_B_per_vertex; first iteration, after malloc_trim).
// Wall-clock time, because the loader flattens on several threads and the stages read a file.

#include "bench_support.h"

#include "sys/memory_tuning.h"
#include "vrml/flatten.h"
#include "vrml/input.h"
#include "vrml/loader.h"
#include "vrml/parser.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using fdp::bench::PeakProbe;

// Characters that can belong to a number token. A token counts as a number when it starts with a digit, a sign
// or a point; it is a float when it has a point or an exponent.
constexpr std::array<bool, 256> kNumberChar = [] {
    std::array<bool, 256> t{};
    for (char c : std::string_view("0123456789+-.eE"))
        t[static_cast<unsigned char>(c)] = true;
    return t;
}();

struct Tally {
    double sum = 0.0;
    std::size_t numbers = 0;

    void token(const char* begin, const char* end)
    {
        if (*begin == '+')
            ++begin;
        if (begin == end || *begin == 'e' || *begin == 'E')
            return;
        bool isFloat = false;
        for (const char* p = begin; p < end; ++p)
            isFloat |= *p == '.' || *p == 'e' || *p == 'E';
        if (isFloat) {
            float f = 0.0f;
            if (std::from_chars(begin, end, f).ec == std::errc()) {
                sum += f;
                ++numbers;
            }
        } else {
            std::int64_t i = 0;
            if (std::from_chars(begin, end, i).ec == std::errc()) {
                sum += double(i);
                ++numbers;
            }
        }
    }
};

// Reads `path` in pieces of `buffer.size() - kCarry` bytes into the one buffer, converting every number. A token
// cut by the end of a piece is moved to the front of the buffer and the next piece is read in after it.
constexpr std::size_t kPiece = std::size_t(1) << 20;
constexpr std::size_t kCarry = 256;

bool readAndConvert(const std::string& path, std::vector<char>& buffer, Tally& tally)
{
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        return false;
    std::size_t carried = 0;
    for (;;) {
        const ssize_t n = ::read(fd, buffer.data() + carried, kPiece);
        if (n < 0) {
            ::close(fd);
            return false;
        }
        const char* p = buffer.data();
        const char* end = buffer.data() + carried + std::size_t(n);
        const bool last = n == 0;
        carried = 0;
        while (p < end) {
            if (!kNumberChar[static_cast<unsigned char>(*p)]) {
                ++p;
                continue;
            }
            const char* start = p;
            while (p < end && kNumberChar[static_cast<unsigned char>(*p)])
                ++p;
            if (p == end && !last && std::size_t(end - start) < kCarry) {
                // Possibly cut: keep it for the next piece.
                carried = std::size_t(end - start);
                std::memmove(buffer.data(), start, carried);
                break;
            }
            tally.token(start, p);
        }
        if (last)
            break;
    }
    ::close(fd);
    return true;
}

// The model for the benchmark's size, or null (the benchmark then skips with the reason).
const std::string* model(benchmark::State& state)
{
    const std::string& path = fdp::bench::modelFile(std::size_t(state.range(0)));
    if (path.empty()) {
        state.SkipWithError("cannot generate the model file");
        return nullptr;
    }
    return &path;
}

// Runs `stage` once per iteration; the first iteration also measures the peak memory it adds. `stage` returns
// the vertex count, or -1 after SkipWithError.
template <typename Stage>
void runStage(benchmark::State& state, const std::string& path, Stage&& stage)
{
    std::int64_t vertices = 0;
    std::size_t peak = 0;
    double firstMs = 0.0;
    bool first = true;
    for (auto _ : state) {
        PeakProbe probe;
        if (first) {
            state.PauseTiming();
            probe.start();
            state.ResumeTiming();
        }
        const auto start = std::chrono::steady_clock::now();
        vertices = stage();
        if (vertices < 0)
            return;
        if (first) {
            firstMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            state.PauseTiming();
            peak = probe.peakDelta();
            state.ResumeTiming();
            first = false;
        }
    }
    const auto fileBytes = std::int64_t(fs::file_size(path));
    state.SetBytesProcessed(fileBytes * std::int64_t(state.iterations()));
    state.SetItemsProcessed(vertices * std::int64_t(state.iterations()));
    state.counters["vertices"] = double(vertices);
    state.counters["file_MB"] = double(fileBytes) / 1e6;
    state.counters["peak_MB"] = double(peak) / 1e6;
    // The first iteration of a repetition. In the first repetition it grows the heap into memory the process has
    // not held before, as the first load after the editor starts; on this VM those pages are dear
    // (docs/performance.md), later iterations reuse them.
    state.counters["first_iteration_ms"] = firstMs;
    state.counters["peak_B_per_vertex"] = vertices > 0 ? double(peak) / double(vertices) : 0.0;
}

// The vertex count of a parsed but not flattened file is not known; the floor and the parse report the count
// that loading the same file gives, remembered per size.
std::int64_t& knownVertices(std::size_t size)
{
    static std::map<std::size_t, std::int64_t> counts;
    std::int64_t& n = counts[size];
    if (n == 0) {
        const fdp::vrml::LoadResult r = fdp::vrml::loadFile(fdp::bench::modelFile(size));
        n = r.ok() ? std::int64_t(r.scene->vertexCount()) : -1;
    }
    return n;
}

bool parse(const std::string& path, fdp::vrml::ParsedFile& out, std::string& error, bool readAhead = true)
{
    std::unique_ptr<fdp::vrml::Input> input = fdp::vrml::Input::openFile(path, error, readAhead);
    if (!input)
        return false;
    fdp::vrml::Diagnostics diagnostics;
    if (fdp::vrml::parseVrml(*input, path, {}, out, diagnostics))
        return true;
    error = diagnostics.empty() ? "parse failed" : diagnostics.front().format();
    return false;
}

void BM_Floor(benchmark::State& state)
{
    const std::string* path = model(state);
    if (!path)
        return;
    const std::int64_t vertices = knownVertices(std::size_t(state.range(0)));
    std::vector<char> buffer;
    std::size_t numbers = 0;
    runStage(state, *path, [&]() -> std::int64_t {
        buffer.resize(kPiece + kCarry);
        Tally tally;
        if (!readAndConvert(*path, buffer, tally)) {
            state.SkipWithError("cannot read the model file");
            return -1;
        }
        numbers = tally.numbers;
        benchmark::DoNotOptimize(tally.sum);
        return vertices;
    });
    state.counters["numbers"] = double(numbers);
}

void BM_Parse(benchmark::State& state)
{
    const std::string* path = model(state);
    if (!path)
        return;
    const std::int64_t vertices = knownVertices(std::size_t(state.range(0)));
    runStage(state, *path, [&]() -> std::int64_t {
        fdp::vrml::ParsedFile parsed;
        std::string error;
        if (!parse(*path, parsed, error)) {
            state.SkipWithError(error.c_str());
            return -1;
        }
        benchmark::DoNotOptimize(parsed.roots.data());
        return vertices;
    });
}

void BM_Flatten(benchmark::State& state)
{
    const std::string* path = model(state);
    if (!path)
        return;
    fdp::vrml::ParsedFile parsed;
    std::string error;
    if (!parse(*path, parsed, error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    const fdp::vrml::FileParser noInlines = [](const std::string&, fdp::vrml::Diagnostics&) {
        return std::shared_ptr<fdp::vrml::ParsedFile>();
    };
    runStage(state, *path, [&]() -> std::int64_t {
        fdp::vrml::Scene scene;
        fdp::vrml::Diagnostics diagnostics;
        if (!fdp::vrml::flattenScene(parsed, {}, noInlines, scene, diagnostics)) {
            state.SkipWithError("flatten failed");
            return -1;
        }
        return std::int64_t(scene.vertexCount());
    });
}

void BM_Load(benchmark::State& state)
{
    const std::string* path = model(state);
    if (!path)
        return;
    runStage(state, *path, [&]() -> std::int64_t {
        fdp::vrml::LoadResult result = fdp::vrml::loadFile(*path);
        if (!result.ok()) {
            state.SkipWithError(result.errorMessage().c_str());
            return -1;
        }
        return std::int64_t(result.scene->vertexCount());
    });
}

// The load and the floor alternated within one benchmark, iteration by iteration, so that both see the machine
// in the same state: its speed drifts by up to 1.7x from one minute to the next, and BM_Floor runs minutes
// before BM_Load. The goal's ratio comes from here: the fastest load over the fastest floor, and the medians.
void BM_LoadVsFloor(benchmark::State& state)
{
    const std::string* path = model(state);
    if (!path)
        return;
    std::vector<char> buffer(kPiece + kCarry);
    std::vector<double> floors, loads;
    std::int64_t vertices = 0;
    const auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    };
    for (auto _ : state) {
        auto start = std::chrono::steady_clock::now();
        Tally tally;
        if (!readAndConvert(*path, buffer, tally)) {
            state.SkipWithError("cannot read the model file");
            return;
        }
        benchmark::DoNotOptimize(tally.sum);
        floors.push_back(since(start));
        start = std::chrono::steady_clock::now();
        {
            fdp::vrml::LoadResult result = fdp::vrml::loadFile(*path);
            if (!result.ok()) {
                state.SkipWithError(result.errorMessage().c_str());
                return;
            }
            vertices = std::int64_t(result.scene->vertexCount());
        }
        loads.push_back(since(start));
    }
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : v[v.size() / 2];
    };
    const double fastestFloor = *std::min_element(floors.begin(), floors.end());
    const double fastestLoad = *std::min_element(loads.begin(), loads.end());
    state.counters["vertices"] = double(vertices);
    state.counters["floor_ms"] = fastestFloor;
    state.counters["load_ms"] = fastestLoad;
    state.counters["fastest_ratio"] = fastestLoad / fastestFloor;
    state.counters["median_ratio"] = median(loads) / median(floors);
    state.counters["first_load_ms"] = loads.front();
}

// The file read a few pieces ahead on a thread of its own against read on the parsing thread, alternated
// parse by parse, for the plain model and the same model gzip-compressed (written once beside it). Counters:
// the fastest parse each way and their ratio.
void BM_ReadAhead(benchmark::State& state)
{
    const std::string* plain = model(state);
    if (!plain)
        return;
    const std::string gzip = *plain + ".gz";
    if (!fs::exists(gzip) || fs::last_write_time(gzip) < fs::last_write_time(*plain)) {
        const std::string part = gzip + ".part";
        const std::string command = "gzip -c -6 '" + *plain + "' > '" + part + "' && mv '" + part + "' '" + gzip + "'";
        if (std::system(command.c_str()) != 0) {
            state.SkipWithError("cannot write the gzip model");
            return;
        }
    }
    std::map<std::string, double> fastest;
    const auto since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    };
    for (auto _ : state) {
        for (const auto& [name, path] : {std::pair{"plain", *plain}, std::pair{"gzip", gzip}}) {
            for (const bool ahead : {false, true}) {
                const auto start = std::chrono::steady_clock::now();
                fdp::vrml::ParsedFile parsed;
                std::string error;
                if (!parse(path, parsed, error, ahead)) {
                    state.SkipWithError(error.c_str());
                    return;
                }
                const std::string key = std::string(name) + (ahead ? "_ahead_ms" : "_same_thread_ms");
                const double ms = since(start);
                fastest[key] = fastest.contains(key) ? std::min(fastest[key], ms) : ms;
            }
        }
    }
    for (const auto& [key, ms] : fastest)
        state.counters[key] = ms;
    state.counters["plain_ratio"] = fastest["plain_ahead_ms"] / fastest["plain_same_thread_ms"];
    state.counters["gzip_ratio"] = fastest["gzip_ahead_ms"] / fastest["gzip_same_thread_ms"];
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (std::size_t n : fdp::bench::kSizes)
        b->Arg(std::int64_t(n));
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Floor)->Apply(sizes);
BENCHMARK(BM_Parse)->Apply(sizes);
BENCHMARK(BM_Flatten)->Apply(sizes);
BENCHMARK(BM_Load)->Apply(sizes);
BENCHMARK(BM_LoadVsFloor)->Apply(sizes)->Iterations(6);
BENCHMARK(BM_ReadAhead)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(4);

// The same memory set-up as fdptool and fdpedit (src/sys/memory_tuning.h), so the figures are the programs'.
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
