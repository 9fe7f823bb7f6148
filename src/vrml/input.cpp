#include "input.h"

#include <zlib.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdp::vrml {

namespace {

class MemoryInput final : public Input {
public:
    explicit MemoryInput(std::string_view text)
    {
        m_begin = text.data();
        m_end = text.data() + text.size();
        m_eof = true;
    }

protected:
    long readSome(char*, std::size_t) override { return 0; }
};

class PlainFileInput final : public Input {
public:
    explicit PlainFileInput(int fd) : m_fd(fd) {}
    ~PlainFileInput() override { ::close(m_fd); }

protected:
    long readSome(char* dst, std::size_t size) override
    {
        for (;;) {
            const ssize_t n = ::read(m_fd, dst, size);
            if (n >= 0)
                return long(n);
            if (errno == EINTR)
                continue;
            m_error = std::strerror(errno);
            return -1;
        }
    }

private:
    int m_fd;
};

class GzipFileInput final : public Input {
public:
    explicit GzipFileInput(gzFile file) : m_file(file) { gzbuffer(m_file, 1 << 18); }
    ~GzipFileInput() override { gzclose(m_file); }

    std::uint64_t sourcePosition() const override { return std::uint64_t(gzoffset(m_file)); }

protected:
    long readSome(char* dst, std::size_t size) override
    {
        const int n = gzread(m_file, dst, unsigned(size));
        int code = Z_OK;
        const char* message = gzerror(m_file, &code);
        if (n > 0 || (n == 0 && code == Z_OK))
            return n;
        // A stream cut short reads as a normal end unless the error state is asked.
        if (code == Z_BUF_ERROR) {
            m_error = "gzip data is damaged: unexpected end of file";
            return -1;
        }
        std::string text = message ? message : "unknown zlib error";
        if (text.starts_with("<fd:"))  // zlib names the stream "<fd:3>: ..."; the file is named elsewhere
            if (const std::size_t colon = text.find(": "); colon != std::string::npos)
                text.erase(0, colon + 2);
        m_error = "gzip data is damaged: " + text;
        return -1;
    }

private:
    gzFile m_file;
};

}  // namespace

Input::~Input() = default;

std::unique_ptr<Input> Input::fromText(std::string_view text) { return std::make_unique<MemoryInput>(text); }

std::unique_ptr<Input> Input::openFile(const std::string& path, std::string& error)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = std::strerror(errno);
        return nullptr;
    }
    struct stat info {};
    const std::uint64_t size = ::fstat(fd, &info) == 0 ? std::uint64_t(info.st_size) : 0;
    unsigned char magic[2] = {0, 0};
    const ssize_t got = ::pread(fd, magic, 2, 0);
    if (got == 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
        gzFile gz = gzdopen(fd, "rb");
        if (!gz) {
            ::close(fd);
            error = "cannot start the gzip decoder";
            return nullptr;
        }
        auto input = std::make_unique<GzipFileInput>(gz);
        input->m_sourceSize = size;
        return input;
    }
#ifdef POSIX_FADV_SEQUENTIAL
    ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
    auto input = std::make_unique<PlainFileInput>(fd);
    input->m_sourceSize = size;
    return input;
}

bool Input::refill(const char* keepFrom, std::size_t want)
{
    if (m_eof)
        return false;
    const std::size_t kept = std::size_t(m_end - keepFrom);
    const std::size_t capacity = std::max(kChunk, want) + kChunk;
    if (m_buffer.size() < capacity) {
        std::vector<char> bigger(capacity);
        if (kept > 0)
            std::memcpy(bigger.data(), keepFrom, kept);
        m_buffer.swap(bigger);
    } else if (kept > 0) {
        std::memmove(m_buffer.data(), keepFrom, kept);
    }
    m_base += std::uint64_t(keepFrom - m_begin);
    char* data = m_buffer.data();
    std::size_t filled = kept;
    // Fill the window, not just `want`, so that refills stay rare.
    while (filled < m_buffer.size()) {
        const long n = readSome(data + filled, m_buffer.size() - filled);
        if (n < 0) {
            m_eof = true;
            break;
        }
        if (n == 0) {
            m_eof = true;
            break;
        }
        filled += std::size_t(n);
        if (filled >= kept + want && filled >= kChunk)
            break;
    }
    m_begin = data;
    m_end = data + filled;
    if (m_progress && m_sourceSize > 0) {
        const double fraction = std::min(1.0, double(sourcePosition()) / double(m_sourceSize));
        if (!m_progress(fraction)) {
            m_cancelled = true;
            m_eof = true;
            m_error = "cancelled";  // what is in the window is still parsed; then the input ends
            return false;
        }
    }
    return filled > kept;
}

}  // namespace fdp::vrml
