#pragma once

#include "half_worker.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fdp::vrml {

// The numbers of a large array, one window at a time, on two cores: the window up to ']' (or up to its last line
// end) is cut at a line end near its middle and each half is converted on its own thread. Used by the Lexer for
// readFloats and readInts; internal to src/vrml.

// The stretch of a window that is converted in bulk: from `begin` to `stop` (a ']' or a line start), cut at the
// line start `middle`. When the window holds no such stretch, `middle` is null and `unfitUntil` says up to where
// what makes it unfit holds (bulk is not worth trying again before it), or is null too when the window is merely
// small.
struct BulkStretch {
    const char* begin = nullptr;
    const char* middle = nullptr;
    const char* stop = nullptr;
    const char* unfitUntil = nullptr;

    bool fit() const { return middle != nullptr; }
};

// The stretch of [begin, windowEnd) that can be converted in bulk: none when it is small, holds a comment, or
// the array goes on past the window in lines too long to cut it at. `atEof`: the window ends the input.
BulkStretch findBulkStretch(const char* begin, const char* windowEnd, bool atEof);

// The line ends a bulk read passed, and where the last line it began starts (null when it passed none).
struct BulkLines {
    std::uint64_t count = 0;
    const char* lastStart = nullptr;
};

// The next, larger block for the array being read: allocated once the array fills half of its own, and faulted in
// by the helper a slice per window, so that growing is a copy into ready pages instead of the lexer's thread
// waiting for the kernel to clear them.
template <typename T>
struct SpareBlock {
    std::vector<T> block;
    std::size_t warmed = 0;  // elements from the start whose pages the helper has faulted in
};

// Converts stretches with a helper thread, started with the first one, and keeps the memory that the next ones
// reuse: the second half's numbers and the spare blocks of the arrays being read.
class BulkNumberReader {
public:
    // Appends the numbers of `stretch` (findBulkStretch) to `out`, and in `lines` the line ends they spanned.
    // Returns false, with `out` as it was, when the stretch holds anything but numbers and separators: the
    // lexer then reads it the careful way, which reports the exact problem. T is float or std::int32_t.
    template <typename T>
    bool read(const BulkStretch& stretch, std::vector<T>& out, BulkLines& lines);

private:
    template <typename T>
    std::vector<T>& secondHalf();
    template <typename T>
    SpareBlock<T>& spareBlock();

    HalfWorker m_worker;
    std::vector<float> m_floats;
    std::vector<std::int32_t> m_ints;
    SpareBlock<float> m_spareFloats;
    SpareBlock<std::int32_t> m_spareInts;
};

}  // namespace fdp::vrml
