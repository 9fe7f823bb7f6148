// Loading big VRML97 models, against a floor: reading the same file in 1 MiB pieces and converting every number
// in it with std::from_chars, which no parser that looks at every number can beat. The models are generated
// faces (fdp::facegen) of 100k and 1M vertices with normals and texture coordinates, written once into
// FDP_BENCH_DATA_DIR and reused by later runs while the generator stamp in their second line still matches.

#include "facegen/face_generator.h"
#include "vrml/loader.h"

#include <benchmark/benchmark.h>

#include "sys/memory_tuning.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using fdp::facegen::FaceOptions;

#ifndef FDP_BENCH_DATA_DIR
#error "FDP_BENCH_DATA_DIR must name the folder for generated models"
#endif

FaceOptions modelOptions(std::size_t vertices)
{
    FaceOptions options;
    options.targetVertices = vertices;
    options.normals = true;
    options.texCoords = true;
    return options;
}

std::string sizeLabel(std::size_t vertices)
{
    if (vertices % 1'000'000 == 0)
        return std::to_string(vertices / 1'000'000) + "m";
    if (vertices % 1'000 == 0)
        return std::to_string(vertices / 1'000) + "k";
    return std::to_string(vertices);
}

// A file is current when its second line is the generator stamp for these options and it ends like a complete
// write (writeVrmlFile renames into place, so a half-written file should not exist anyway).
bool isCurrent(const fs::path& path, const FaceOptions& options)
{
    std::ifstream in(path, std::ios::binary);
    std::string header, stamp;
    if (!in || !std::getline(in, header) || !std::getline(in, stamp) || stamp != fdp::facegen::generatorStamp(options))
        return false;
    in.seekg(-2, std::ios::end);
    std::array<char, 2> tail{};
    return bool(in.read(tail.data(), 2)) && tail[0] == '}' && tail[1] == '\n';
}

// The model file for `vertices`, generated on first use in this process unless a current one is on disk.
// Returns an empty string (and prints why) when it cannot be written.
const std::string& modelFile(std::size_t vertices)
{
    static std::mutex mutex;
    static std::map<std::size_t, std::string> files;
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = files.find(vertices); it != files.end())
        return it->second;

    const FaceOptions options = modelOptions(vertices);
    const fs::path path = fs::path(FDP_BENCH_DATA_DIR) / ("face-" + sizeLabel(vertices) + ".wrl");
    std::string& result = files[vertices];
    if (isCurrent(path, options)) {
        result = path.string();
        return result;
    }
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    std::fprintf(stderr, "generating %s ...\n", path.c_str());
    const fdp::facegen::FaceModel model = fdp::facegen::generateFace(options);
    std::string error;
    if (fdp::facegen::writeVrmlFile(model, path.string(), &error))
        result = path.string();
    else
        std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), error.c_str());
    return result;
}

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

bool readAndConvert(const std::string& path, std::vector<char>& buffer, Tally& tally, std::size_t& bytes)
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
        bytes += std::size_t(n);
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

void BM_FloorReadAndConvert(benchmark::State& state)
{
    const std::string& path = modelFile(std::size_t(state.range(0)));
    if (path.empty()) {
        state.SkipWithError("cannot generate the model file");
        return;
    }
    std::vector<char> buffer(kPiece + kCarry);
    std::size_t bytes = 0;
    std::size_t numbers = 0;
    for (auto _ : state) {
        Tally tally;
        if (!readAndConvert(path, buffer, tally, bytes)) {
            state.SkipWithError("cannot read the model file");
            return;
        }
        numbers = tally.numbers;
        benchmark::DoNotOptimize(tally.sum);
    }
    state.SetBytesProcessed(std::int64_t(bytes));
    state.counters["numbers"] = double(numbers);
}

void BM_LoadFile(benchmark::State& state)
{
    const std::string& path = modelFile(std::size_t(state.range(0)));
    if (path.empty()) {
        state.SkipWithError("cannot generate the model file");
        return;
    }
    const auto fileBytes = std::int64_t(fs::file_size(path));
    std::size_t vertices = 0;
    for (auto _ : state) {
        fdp::vrml::LoadResult result = fdp::vrml::loadFile(path);
        if (!result.ok()) {
            state.SkipWithError(result.errorMessage().c_str());
            return;
        }
        vertices = result.scene->vertexCount();
        benchmark::DoNotOptimize(result);
    }
    state.SetBytesProcessed(fileBytes * std::int64_t(state.iterations()));
    state.counters["vertices"] = double(vertices);
}

}  // namespace

// Three iterations each: one 1M-vertex load takes seconds, and the spread between runs is small. Wall-clock time,
// because the loader flattens on several threads and both read a file.
BENCHMARK(BM_FloorReadAndConvert)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK(BM_LoadFile)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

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
