#include "file_stamp.h"

#include <filesystem>
#include <system_error>

namespace fdp {

FileStamp stampFile(const std::string& path)
{
    namespace fs = std::filesystem;
    FileStamp stamp;
    stamp.path = path;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::is_regular_file(status))
        return stamp;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error)
        return stamp;
    const fs::file_time_type time = fs::last_write_time(path, error);
    if (error)
        return stamp;
    stamp.exists = true;
    stamp.size = size;
    stamp.modified = std::int64_t(time.time_since_epoch().count());
    return stamp;
}

std::vector<FileStamp> restamp(const std::vector<FileStamp>& files)
{
    std::vector<FileStamp> now;
    now.reserve(files.size());
    for (const FileStamp& f : files)
        now.push_back(stampFile(f.path));
    return now;
}

}  // namespace fdp
