#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace fdp::render {

// A window over the primitives a scene layer draws, in the order it draws them, so that a heavy layer can be
// drawn a piece at a time over several frames (the renderer's progressive frame at rest): every draw call asks
// for the part of its primitives that falls inside [begin, end) and draws only that. The same layer drawn with
// consecutive windows draws every primitive exactly once, in the same order as one full draw.
class DrawWindow {
public:
    struct Range {
        std::size_t first = 0;  // the first primitive of the call to draw
        std::size_t count = 0;  // how many; 0: nothing of this call
    };

    DrawWindow() = default;  // everything
    DrawWindow(std::size_t begin, std::size_t end) : m_begin(begin), m_end(std::max(begin, end)) {}

    // The part of a draw call of `primitives` primitives inside the window; moves past the call.
    Range take(std::size_t primitives)
    {
        const std::size_t from = m_seen;
        m_seen += primitives;
        const std::size_t lo = std::max(from, m_begin), hi = std::min(m_seen, m_end);
        return hi > lo ? Range{lo - from, hi - lo} : Range{};
    }

    // The window starts the layer: the background and the clear belong to this piece.
    bool startsLayer() const { return m_begin == 0; }
    // Every primitive the layer has passed so far ended inside or before the window: the layer is complete.
    bool finishesLayer() const { return m_seen <= m_end; }
    std::size_t end() const { return m_end; }

private:
    std::size_t m_begin = 0;
    std::size_t m_end = SIZE_MAX;
    std::size_t m_seen = 0;
};

}  // namespace fdp::render
