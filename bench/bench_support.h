#pragma once

// What the stage benchmarks share: the generated model files they all read, the sizes, and the memory probe.
// Plain C++ (no Google Benchmark types), so every bench program can link it.

#include <cstddef>
#include <string>

namespace fdp::bench {

// The face sizes of the stage table (vertices over all surfaces together).
inline constexpr std::size_t kSizes[] = {10'000, 100'000, 1'000'000, 3'000'000};

// "10k", "1m".
std::string sizeLabel(std::size_t vertices);

// The generated face of about `vertices` vertices with normals and texture coordinates, as a VRML97 file in
// FDP_BENCH_DATA_DIR: written on first use unless a current one (same generator stamp, complete) is on disk,
// then reused by every later run. Returns an empty string (and prints why) when it cannot be written.
const std::string& modelFile(std::size_t vertices);

// Resident set figures of this process from /proc/self/status, in bytes (0 where they cannot be read).
std::size_t residentBytes();      // VmRSS
std::size_t peakResidentBytes();  // VmHWM

// Peak resident memory that one stage adds. start() gives free heap memory back to the system (so the stage's
// allocations fault in fresh pages, as in a new process), notes the resident size and resets the peak
// (/proc/self/clear_refs); peakDelta() is the peak since then minus that resident size.
class PeakProbe {
public:
    void start();
    std::size_t peakDelta() const;

private:
    std::size_t m_before = 0;
};

}  // namespace fdp::bench
