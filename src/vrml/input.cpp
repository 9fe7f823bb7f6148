#include "input.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdp::vrml {

namespace {

class PlainFileStream final : public ByteStream {
public:
    explicit PlainFileStream(int fd) : m_fd(fd) {}
    ~PlainFileStream() override { ::close(m_fd); }

    long read(char* dst, std::size_t size, std::string& error) override
    {
        for (;;) {
            const ssize_t n = ::read(m_fd, dst, size);
            if (n >= 0) {
                m_position += std::uint64_t(n);
                return long(n);
            }
            if (errno == EINTR)
                continue;
            error = std::strerror(errno);
            return -1;
        }
    }
    std::uint64_t position() const override { return m_position; }

private:
    int m_fd;
    std::uint64_t m_position = 0;
};

class GzipFileStream final : public ByteStream {
public:
    explicit GzipFileStream(gzFile file) : m_file(file) { gzbuffer(m_file, 1 << 18); }
    ~GzipFileStream() override { gzclose(m_file); }

    long read(char* dst, std::size_t size, std::string& error) override
    {
        const int n = gzread(m_file, dst, unsigned(size));
        int code = Z_OK;
        const char* message = gzerror(m_file, &code);
        if (n > 0 || (n == 0 && code == Z_OK))
            return n;
        // A stream cut short reads as a normal end unless the error state is asked.
        if (code == Z_BUF_ERROR) {
            error = "gzip data is damaged: unexpected end of file";
            return -1;
        }
        std::string text = message ? message : "unknown zlib error";
        if (text.starts_with("<fd:"))  // zlib names the stream "<fd:3>: ..."; the file is named elsewhere
            if (const std::size_t colon = text.find(": "); colon != std::string::npos)
                text.erase(0, colon + 2);
        error = "gzip data is damaged: " + text;
        return -1;
    }
    std::uint64_t position() const override { return std::uint64_t(gzoffset(m_file)); }

private:
    gzFile m_file;
};

}  // namespace

Input::~Input() = default;

std::unique_ptr<Input> Input::fromText(std::string_view text)
{
    std::unique_ptr<Input> input(new Input);
    input->m_begin = text.data();
    input->m_end = text.data() + text.size();
    input->m_eof = true;
    input->m_position = text.size();
    return input;
}

std::unique_ptr<Input> Input::openFile(const std::string& path, std::string& error, bool readAhead)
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
    const bool gzip = got == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
    std::unique_ptr<ByteStream> stream;
    if (gzip) {
        gzFile gz = gzdopen(fd, "rb");
        if (!gz) {
            ::close(fd);
            error = "cannot start the gzip decoder";
            return nullptr;
        }
        stream = std::make_unique<GzipFileStream>(gz);
    } else {
#ifdef POSIX_FADV_SEQUENTIAL
        ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
        stream = std::make_unique<PlainFileStream>(fd);
    }
    // A small file is read on the parsing thread: starting a thread would cost more than reading ahead saves.
    // A gzip file's text is some four times its size, and inflating it is slow.
    const bool threaded = readAhead && size >= (gzip ? 1 : 4) * kChunk;
    return fromStream(std::move(stream), size, kChunk, kChunk, threaded);
}

std::unique_ptr<Input> Input::fromStream(std::unique_ptr<ByteStream> stream, std::uint64_t sourceSize,
                                         std::size_t pieceSize, std::size_t front, bool threaded)
{
    std::unique_ptr<Input> input(new Input);
    input->m_ahead = std::make_unique<ReadAhead>(std::move(stream), pieceSize, front, threaded);
    input->m_sourceSize = sourceSize;
    return input;
}

void Input::takeWindow(const char* keepFrom, std::size_t kept, std::size_t want, Piece next)
{
    const std::size_t front = m_ahead->front();
    if (kept <= front && (kept + next.size >= want || next.end)) {
        char* const start = next.buffer.data() + front - kept;
        if (kept > 0)
            std::memcpy(start, keepFrom, kept);
        m_begin = start;
        m_end = start + kept + next.size;
        m_eof = next.end;
        m_position = next.position;
        m_error = next.error;
        m_ahead->giveBack(std::move(m_window));  // `keepFrom` lay in it, or in m_joined
        m_window = std::move(next);              // the vector's bytes stay where they are
        return;
    }
    std::vector<char> joined;
    joined.reserve(std::max(want, kept + next.size));
    joined.assign(keepFrom, keepFrom + kept);
    for (;;) {
        joined.insert(joined.end(), next.data(front), next.data(front) + next.size);
        m_eof = next.end;
        m_position = next.position;
        m_error = next.error;
        m_ahead->giveBack(std::move(next));
        if (m_eof || joined.size() >= want)
            break;
        next = m_ahead->take();
    }
    m_ahead->giveBack(std::move(m_window));
    m_window = Piece{};
    m_joined.swap(joined);
    m_begin = m_joined.data();
    m_end = m_joined.data() + m_joined.size();
}

bool Input::refill(const char* keepFrom, std::size_t want)
{
    if (m_eof)
        return false;
    const std::size_t kept = std::size_t(m_end - keepFrom);
    m_base += std::uint64_t(keepFrom - m_begin);
    takeWindow(keepFrom, kept, want, m_ahead->take());
    if (m_progress && m_sourceSize > 0) {
        const double fraction = std::min(1.0, double(m_position) / double(m_sourceSize));
        if (!m_progress(fraction)) {
            m_cancelled = true;
            m_eof = true;
            m_error = "cancelled";  // what is in the window is still parsed; then the input ends
            m_ahead.reset();        // stop reading
            return false;
        }
    }
    return std::size_t(m_end - m_begin) > kept;
}

}  // namespace fdp::vrml
