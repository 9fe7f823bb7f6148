#include "atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <streambuf>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdp::sys {
namespace {

namespace fs = std::filesystem;

std::string inQuotes(const fs::path& p) { return "'" + p.string() + "'"; }

std::string failure(const std::string& what, int error) { return what + ": " + std::strerror(error); }

bool setError(std::string* error, std::string message)
{
    if (error)
        *error = std::move(message);
    return false;
}

bool writeAll(int fd, std::string_view data)
{
    while (!data.empty()) {
        const ssize_t n = ::write(fd, data.data(), data.size());
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return false;
        }
        data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
}

// An output buffer on a file descriptor that keeps the errno of its first failed write, so the message can say
// why the stream went bad.
class FdOutputBuffer : public std::streambuf {
public:
    explicit FdOutputBuffer(int fd) : m_fd(fd) { setp(m_buffer, m_buffer + sizeof m_buffer); }

    int writeError() const { return m_error; }

protected:
    int_type overflow(int_type ch) override
    {
        if (!flushBuffer())
            return traits_type::eof();
        if (!traits_type::eq_int_type(ch, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(ch);
            pbump(1);
        }
        return traits_type::not_eof(ch);
    }

    std::streamsize xsputn(const char* data, std::streamsize count) override
    {
        if (count < static_cast<std::streamsize>(sizeof m_buffer))
            return std::streambuf::xsputn(data, count);
        if (!flushBuffer() || !put({data, static_cast<std::size_t>(count)}))
            return 0;
        return count;
    }

    int sync() override { return flushBuffer() ? 0 : -1; }

private:
    bool flushBuffer()
    {
        const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
        setp(m_buffer, m_buffer + sizeof m_buffer);
        return put(pending);
    }

    bool put(std::string_view data)
    {
        if (m_error != 0)
            return false;
        if (!writeAll(m_fd, data))
            m_error = errno != 0 ? errno : EIO;
        return m_error == 0;
    }

    int m_fd;
    int m_error = 0;
    char m_buffer[64 * 1024];
};

// The temporary beside the target (same file system, so the rename is atomic), removed unless committed.
class TemporaryFile {
public:
    TemporaryFile() = default;
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile()
    {
        if (m_fd >= 0)
            ::close(m_fd);
        if (!m_path.empty())
            ::unlink(m_path.c_str());
    }

    bool create(const fs::path& folder, const fs::path& target, std::string* error);
    bool takeModeOf(const fs::path& target, std::string* error);
    bool syncAndClose(std::string* error);
    bool renameOver(const fs::path& target, std::string* error);

    int fd() const { return m_fd; }
    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
    int m_fd = -1;
};

bool TemporaryFile::create(const fs::path& folder, const fs::path& target, std::string* error)
{
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path candidate = folder / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                                             '-' + std::to_string(counter++));
        // 0666: a new file gets the umask's default mode, as any editor's would.
        m_fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (m_fd >= 0) {
            m_path = candidate;
            return true;
        }
        if (errno != EEXIST)
            break;
    }
    return setError(error, failure("cannot create a temporary file in " + inQuotes(folder), errno));
}

bool TemporaryFile::takeModeOf(const fs::path& target, std::string* error)
{
    struct stat existing {};
    if (::stat(target.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode))
        return true;
    if (::fchmod(m_fd, existing.st_mode & 07777) != 0)
        return setError(error, failure("cannot give " + inQuotes(m_path) + " the mode of " + inQuotes(target), errno));
    return true;
}

bool TemporaryFile::syncAndClose(std::string* error)
{
    if (::fsync(m_fd) != 0) {
        const int e = errno;
        ::close(m_fd);
        m_fd = -1;
        return setError(error, failure("cannot flush " + inQuotes(m_path) + " to disk", e));
    }
    const int closed = ::close(m_fd);
    m_fd = -1;
    if (closed != 0)
        return setError(error, failure("cannot close " + inQuotes(m_path), errno));
    return true;
}

bool TemporaryFile::renameOver(const fs::path& target, std::string* error)
{
    if (::rename(m_path.c_str(), target.c_str()) != 0)
        return setError(error, failure("cannot rename " + inQuotes(m_path) + " to " + inQuotes(target), errno));
    m_path.clear();
    return true;
}

using FillTemporary = std::function<bool(TemporaryFile&, std::string*)>;

bool writeThroughTemporary(const std::string& path, const FillTemporary& fill, std::string* error)
{
    const fs::path target(path);
    if (target.filename().empty())
        return setError(error, "the path names no file");
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    TemporaryFile temporary;
    if (!temporary.create(folder, target, error) || !temporary.takeModeOf(target, error) || !fill(temporary, error) ||
        !temporary.syncAndClose(error) || !temporary.renameOver(target, error))
        return false;
    syncDirectory(folder.string(), nullptr);
    return true;
}

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view contents, std::string* error)
{
    return writeThroughTemporary(
        path,
        [contents](TemporaryFile& temporary, std::string* error) {
            if (!writeAll(temporary.fd(), contents))
                return setError(error, failure("cannot write " + inQuotes(temporary.path()), errno));
            return true;
        },
        error);
}

bool writeFileAtomically(const std::string& path, const std::function<bool(std::ostream&)>& writeContents,
                         std::string* error)
{
    return writeThroughTemporary(
        path,
        [&writeContents](TemporaryFile& temporary, std::string* error) {
            FdOutputBuffer buffer(temporary.fd());
            std::ostream stream(&buffer);
            const bool produced = writeContents(stream);
            stream.flush();
            if (buffer.writeError() != 0)
                return setError(error, failure("cannot write " + inQuotes(temporary.path()), buffer.writeError()));
            if (!produced || !stream)
                return setError(error,
                                "cannot write " + inQuotes(temporary.path()) + ": the contents were not produced");
            return true;
        },
        error);
}

bool syncDirectory(const std::string& folder, std::string* error)
{
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return setError(error, failure("cannot open the folder " + inQuotes(folder), errno));
    const bool synced = ::fsync(fd) == 0;
    const int e = errno;
    ::close(fd);
    if (!synced)
        return setError(error, failure("cannot flush the folder " + inQuotes(folder) + " to disk", e));
    return true;
}

}  // namespace fdp::sys
