#include "read_ahead.h"

namespace fdp::vrml {

ReadAhead::ReadAhead(std::unique_ptr<ByteStream> stream, std::size_t pieceSize, std::size_t front, bool threaded)
    : m_stream(std::move(stream)), m_pieceSize(pieceSize), m_front(front)
{
    m_free.resize(threaded ? kPieces : 1);
    if (threaded)
        m_thread = std::thread([this] { loop(); });
}

ReadAhead::~ReadAhead()
{
    if (!m_thread.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_quit = true;
    }
    m_changed.notify_all();
    m_thread.join();
}

void ReadAhead::fill(Piece& piece)
{
    piece.buffer.resize(m_front + m_pieceSize);
    piece.size = 0;
    piece.end = m_ended;
    piece.error.clear();
    char* const dst = piece.buffer.data() + m_front;
    while (!piece.end && piece.size < m_pieceSize) {
        const long n = m_stream->read(dst + piece.size, m_pieceSize - piece.size, piece.error);
        if (n <= 0)
            piece.end = true;
        else
            piece.size += std::size_t(n);
    }
    m_ended = piece.end;
    piece.position = m_stream->position();
}

void ReadAhead::loop()
{
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [this] { return m_quit || (!m_free.empty() && !m_ended); });
        if (m_quit)
            return;
        Piece piece = std::move(m_free.back());
        m_free.pop_back();
        lock.unlock();
        fill(piece);  // the stream is only ever read here, outside the lock
        lock.lock();
        m_ready.push_back(std::move(piece));
        m_changed.notify_all();
    }
}

Piece ReadAhead::take()
{
    Piece piece;
    if (m_taken.end) {
        piece.end = true;  // past the end
    } else if (!m_thread.joinable()) {
        if (!m_free.empty()) {
            piece = std::move(m_free.back());
            m_free.pop_back();
        }
        fill(piece);
    } else {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_changed.wait(lock, [this] { return !m_ready.empty(); });
        piece = std::move(m_ready.front());
        m_ready.pop_front();
    }
    if (piece.end && !m_taken.end) {
        m_taken.end = true;
        m_taken.error = piece.error;
    }
    piece.error = m_taken.error;
    if (piece.buffer.empty())
        piece.position = m_taken.position;
    m_taken.position = piece.position;
    return piece;
}

void ReadAhead::giveBack(Piece&& piece)
{
    if (piece.buffer.empty())
        return;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_free.push_back(std::move(piece));
    }
    m_changed.notify_all();
}

}  // namespace fdp::vrml
