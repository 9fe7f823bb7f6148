#pragma once

#include "read_ahead.h"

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
// name) are inflated with zlib; text already in memory is used in place. Files of more than a few pieces are
// read a few pieces ahead on a thread of their own (read_ahead.h), so that reading overlaps parsing.
class Input {
public:
    static constexpr std::size_t kChunk = std::size_t(1) << 20;

    // Opens `path`. Returns null and sets `error` when the file cannot be opened. `readAhead` false reads every
    // piece on the caller's thread when it is needed (what the benchmark compares reading ahead with).
    static std::unique_ptr<Input> openFile(const std::string& path, std::string& error, bool readAhead = true);
    // Wraps text in memory; the text must outlive the Input.
    static std::unique_ptr<Input> fromText(std::string_view text);
    // Reads `stream` in pieces of `pieceSize` bytes with `front` bytes of room before each (a window that keeps
    // more than `front` bytes, or wants more than one piece, is joined in a buffer of its own), on a thread of
    // its own when `threaded`. openFile uses pieces and room of kChunk; tests use small ones.
    static std::unique_ptr<Input> fromStream(std::unique_ptr<ByteStream> stream, std::uint64_t sourceSize,
                                             std::size_t pieceSize, std::size_t front, bool threaded);

    Input(const Input&) = delete;
    Input& operator=(const Input&) = delete;
    ~Input();

    const char* begin() const { return m_begin; }
    const char* end() const { return m_end; }
    bool atEof() const { return m_eof; }
    // Offset in the whole stream of `begin()`.
    std::uint64_t baseOffset() const { return m_base; }

    // Keeps the bytes from `keepFrom` on and appends more input after them, so that at least `want` bytes from
    // `keepFrom` are available when the stream holds that many. `keepFrom` must lie in [begin(), end()]; the
    // bytes before it are gone. Returns false when nothing more could be read (end of input or a read error; see
    // error()).
    bool refill(const char* keepFrom, std::size_t want);

    const std::string& error() const { return m_error; }

    // Size of the file on disk (compressed size for gzip), 0 for text in memory.
    std::uint64_t sourceSize() const { return m_sourceSize; }
    // How far into the file on disk reading has come (compressed bytes for gzip).
    std::uint64_t sourcePosition() const { return m_position; }

    // Called after each refill with the fraction of the file read so far; returning false cancels: the input
    // then ends, error() says "cancelled" and cancelled() is true.
    void setProgress(std::function<bool(double)> progress) { m_progress = std::move(progress); }
    bool cancelled() const { return m_cancelled; }

private:
    Input() = default;
    // Puts the `kept` bytes at `keepFrom` before the data of `next`: in its front room when they fit and it
    // holds `want` bytes with them, else joined with further pieces in m_joined. Sets the window.
    void takeWindow(const char* keepFrom, std::size_t kept, std::size_t want, Piece next);

    const char* m_begin = nullptr;
    const char* m_end = nullptr;
    bool m_eof = false;
    std::uint64_t m_base = 0;
    std::uint64_t m_sourceSize = 0;
    std::uint64_t m_position = 0;
    std::string m_error;
    bool m_cancelled = false;
    std::function<bool(double)> m_progress;

    std::unique_ptr<ReadAhead> m_ahead;  // null for text in memory
    Piece m_window;                      // the piece the window lies in, if it lies in one
    std::vector<char> m_joined;          // else the window: pieces joined
};

}  // namespace fdp::vrml
