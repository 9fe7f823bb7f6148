#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fdp {

// What a file looked like at one moment: enough to tell that an exporter rewrote it, in place or by renaming
// another file over it (a new file has a new write time even when its size is the same).
struct FileStamp {
    std::string path;
    bool exists = false;
    std::uintmax_t size = 0;
    std::int64_t modified = 0;  // last write time in the file system's own ticks (nanoseconds on Linux)

    bool operator==(const FileStamp&) const = default;
};

// The stamp of `path` now; `exists` false (and the rest zero) when it cannot be read.
FileStamp stampFile(const std::string& path);
// The stamps of these files now, in the same order.
std::vector<FileStamp> restamp(const std::vector<FileStamp>& files);

}  // namespace fdp
