#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fdp::vrml {

// The bytes of a file in order: read() of a plain file, or zlib inflating a gzip one.
class ByteStream {
public:
    virtual ~ByteStream() = default;
    // Reads up to `size` bytes into `dst`; returns the count, 0 at the end, -1 on error (and sets `error`).
    virtual long read(char* dst, std::size_t size, std::string& error) = 0;
    // How far into the file on disk reading has come (compressed bytes for gzip).
    virtual std::uint64_t position() const = 0;
};

// A piece of the stream, read into a buffer that keeps `front` bytes free before the data, so that the tail of
// the previous window can be put in front of it without moving the piece.
struct Piece {
    std::vector<char> buffer;  // front + piece size
    std::size_t size = 0;      // bytes read, from buffer.data() + front on
    bool end = false;          // the stream ends after these bytes (or failed: then `error` says why)
    std::string error;
    std::uint64_t position = 0;  // ByteStream::position() after this piece was read

    const char* data(std::size_t front) const { return buffer.data() + front; }
};

// Reads a stream a few pieces ahead of its reader, on a thread of its own, so that copying a plain file out of
// the page cache or inflating a gzip one overlaps the parsing of the piece before. Below `threadFrom` bytes of
// file the pieces are read on the caller's thread when asked for: a thread costs more than it saves there.
class ReadAhead {
public:
    static constexpr std::size_t kPieces = 3;

    ReadAhead(std::unique_ptr<ByteStream> stream, std::size_t pieceSize, std::size_t front, bool threaded);
    ReadAhead(const ReadAhead&) = delete;
    ReadAhead& operator=(const ReadAhead&) = delete;
    // Stops the reading thread (after the read under way).
    ~ReadAhead();

    std::size_t front() const { return m_front; }
    // The next piece, waiting for it if need be. After a piece with `end` set, returns empty pieces with `end`.
    // A caller holds at most kPieces - 1 pieces at a time (the reading thread needs a free one to go on).
    Piece take();
    // Gives a piece's buffer back to be filled again.
    void giveBack(Piece&& piece);

private:
    void fill(Piece& piece);
    void loop();

    std::unique_ptr<ByteStream> m_stream;
    const std::size_t m_pieceSize;
    const std::size_t m_front;
    bool m_ended = false;  // the reading side: the stream has ended
    struct Taken {         // the taking side: what the pieces taken so far said
        bool end = false;
        std::string error;
        std::uint64_t position = 0;
    } m_taken;

    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::vector<Piece> m_free;  // buffers to fill
    std::deque<Piece> m_ready;  // filled, in order
    bool m_quit = false;
    std::thread m_thread;
};

}  // namespace fdp::vrml
