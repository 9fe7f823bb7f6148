#include "bench_support.h"

#include "facegen/face_generator.h"

#include <malloc.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#ifndef FDP_BENCH_DATA_DIR
#error "FDP_BENCH_DATA_DIR must name the folder for generated models"
#endif

namespace fdp::bench {

namespace {

namespace fs = std::filesystem;

facegen::FaceOptions modelOptions(std::size_t vertices)
{
    facegen::FaceOptions options;
    options.targetVertices = vertices;
    options.normals = true;
    options.texCoords = true;
    return options;
}

// A file is current when its second line is the generator stamp for these options and it ends like a complete
// write (writeVrmlFile renames into place, so a half-written file should not exist anyway).
bool isCurrent(const fs::path& path, const facegen::FaceOptions& options)
{
    std::ifstream in(path, std::ios::binary);
    std::string header, stamp;
    if (!in || !std::getline(in, header) || !std::getline(in, stamp) || stamp != facegen::generatorStamp(options))
        return false;
    in.seekg(-2, std::ios::end);
    std::array<char, 2> tail{};
    return bool(in.read(tail.data(), 2)) && tail[0] == '}' && tail[1] == '\n';
}

std::size_t statusField(const char* name)
{
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f)
        return 0;
    char line[256];
    std::size_t kib = 0;
    const std::string prefix = std::string(name) + ":";
    while (std::fgets(line, sizeof line, f))
        if (std::string_view(line).starts_with(prefix)) {
            std::sscanf(line + prefix.size(), "%zu", &kib);
            break;
        }
    std::fclose(f);
    return kib * 1024;
}

}  // namespace

std::string sizeLabel(std::size_t vertices)
{
    if (vertices % 1'000'000 == 0)
        return std::to_string(vertices / 1'000'000) + "m";
    if (vertices % 1'000 == 0)
        return std::to_string(vertices / 1'000) + "k";
    return std::to_string(vertices);
}

const std::string& modelFile(std::size_t vertices)
{
    static std::mutex mutex;
    static std::map<std::size_t, std::string> files;
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = files.find(vertices); it != files.end())
        return it->second;

    const facegen::FaceOptions options = modelOptions(vertices);
    const fs::path path = fs::path(FDP_BENCH_DATA_DIR) / ("face-" + sizeLabel(vertices) + ".wrl");
    std::string& result = files[vertices];
    if (isCurrent(path, options)) {
        result = path.string();
        return result;
    }
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    std::fprintf(stderr, "generating %s ...\n", path.c_str());
    const facegen::FaceModel model = facegen::generateFace(options);
    std::string error;
    if (facegen::writeVrmlFile(model, path.string(), &error))
        result = path.string();
    else
        std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), error.c_str());
    return result;
}

std::size_t residentBytes() { return statusField("VmRSS"); }
std::size_t peakResidentBytes() { return statusField("VmHWM"); }

void PeakProbe::start()
{
    ::malloc_trim(0);
    m_before = residentBytes();
    if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
        std::fputs("5", f);  // resets VmHWM to the current resident size (Linux 4.0)
        std::fclose(f);
    }
}

std::size_t PeakProbe::peakDelta() const
{
    const std::size_t peak = peakResidentBytes();
    return peak > m_before ? peak - m_before : 0;
}

}  // namespace fdp::bench
