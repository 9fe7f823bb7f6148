#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fdp::vrml {

// A byte source that the lexer reads through a window of at most a few MiB, so a 200 MB file never sits in
// memory whole. Plain files are read with read(); gzip files (recognised by their magic bytes, whatever the
// name) are inflated with zlib; text already in memory is used in place.
class Input {
public:
    static constexpr std::size_t kChunk = std::size_t(1) << 20;

    // Opens `path`. Returns null and sets `error` when the file cannot be opened.
    static std::unique_ptr<Input> openFile(const std::string& path, std::string& error);
    // Wraps text in memory; the text must outlive the Input.
    static std::unique_ptr<Input> fromText(std::string_view text);

    virtual ~Input();

    const char* begin() const { return m_begin; }
    const char* end() const { return m_end; }
    bool atEof() const { return m_eof; }
    // Offset in the whole stream of `begin()`.
    std::uint64_t baseOffset() const { return m_base; }

    // Keeps the bytes from `keepFrom` on and appends more input after them, so that at least `want` bytes from
    // `keepFrom` are available when the stream holds that many. `keepFrom` must lie in [begin(), end()].
    // Returns false when nothing more could be read (end of input or a read error; see error()).
    bool refill(const char* keepFrom, std::size_t want);

    const std::string& error() const { return m_error; }

    // Size of the file on disk (compressed size for gzip), 0 for text in memory.
    std::uint64_t sourceSize() const { return m_sourceSize; }
    // How far into the file on disk reading has come (compressed bytes for gzip).
    virtual std::uint64_t sourcePosition() const { return m_base + std::uint64_t(m_end - m_begin); }

    // Called after each refill with the fraction of the file read so far; returning false cancels: the input
    // then ends, error() says "cancelled" and cancelled() is true.
    void setProgress(std::function<bool(double)> progress) { m_progress = std::move(progress); }
    bool cancelled() const { return m_cancelled; }

protected:
    Input() = default;
    // Reads up to `size` bytes into `dst`; returns the count, 0 at the end, -1 on error (sets m_error).
    virtual long readSome(char* dst, std::size_t size) = 0;

    const char* m_begin = nullptr;
    const char* m_end = nullptr;
    bool m_eof = false;
    std::uint64_t m_base = 0;
    std::uint64_t m_sourceSize = 0;
    std::string m_error;
    bool m_cancelled = false;
    std::function<bool(double)> m_progress;

private:
    std::vector<char> m_buffer;
};

}  // namespace fdp::vrml
