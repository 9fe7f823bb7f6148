#include "bulk_number_reader.h"

#include "char_classes.h"
#include "number_scan.h"
#include "page_warmer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <type_traits>

namespace fdp::vrml {

namespace {

using chars::isDigit;
using chars::kChars;
using chars::Separator;

// Below this many bytes, handing half to the helper costs more than it saves.
constexpr std::size_t kMinBulk = 64 * 1024;

// Past the spaces at `p`, eight at a time.
inline const char* skipSpaces(const char* p, const char* end)
{
    while (end - p >= 8) {
        std::uint64_t word;
        std::memcpy(&word, p, 8);
        if constexpr (std::endian::native == std::endian::big)
            word = __builtin_bswap64(word);
        const std::uint64_t x = word ^ 0x2020202020202020ULL;  // zero bytes where the spaces are
        // The top bit of each byte that is not zero (no carry leaves a byte: at most 0x7F + 0x7F).
        const std::uint64_t notSpace =
            (((x & 0x7F7F7F7F7F7F7F7FULL) + 0x7F7F7F7F7F7F7F7FULL) | x) & 0x8080808080808080ULL;
        if (notSpace)
            return p + (std::countr_zero(notSpace) >> 3);
        p += 8;
    }
    while (p < end && *p == ' ')
        ++p;
    return p;
}

// Numbers and separators only, from `p` to `end` (which the caller cut at white space). Returns false at
// anything else: the caller then reads the run again the careful way, which reports the exact problem.
template <typename T>
bool parseRun(const char* p, const char* end, std::vector<T>& out, BulkLines& lines)
{
    while (p < end) {
        if (end - p >= number_scan::kCommonNumberReach && (isDigit(*p) || *p == '-')) {
            T value;
            if (const char* after = number_scan::scanCommonNumber(p, value)) {
                out.push_back(value);
                // The usual separators at once: ", ", or ",\n" or "\n" and the next line's indentation.
                const bool comma = after[0] == ',';
                if (after[comma] == '\n') {
                    p = lines.lastStart = after + comma + 1;
                    ++lines.count;
                    p = skipSpaces(p, end);
                } else {
                    p = after + (comma && after[1] == ' ') * 2;
                }
                continue;
            }
        }
        const char c = *p;
        const Separator separator = kChars.separator[static_cast<unsigned char>(c)];
        if (separator == chars::kBlank) {
            ++p;
            continue;
        }
        if (separator == chars::kLineEnd) {
            ++p;
            if (c == '\r' && p < end && *p == '\n')
                ++p;
            ++lines.count;
            lines.lastStart = p;
            p = skipSpaces(p, end);  // the indentation of the next line
            continue;
        }
        T value;
        const char* after;
        if constexpr (std::is_same_v<T, std::int32_t>) {
            after = number_scan::scanInt(p + (c == '-' || c == '+'), end, c == '-', value);
            if (!after)
                return false;
        } else {
            after = number_scan::scanNumber(p, end, value);
            if (!after)
                return false;
        }
        if (after < end && kChars.gluedToNumber[static_cast<unsigned char>(*after)])
            return false;
        out.push_back(value);
        p = after;
    }
    return true;
}

// A stretch unfit for bulk up to `until`.
BulkStretch unfitUntil(const char* until)
{
    BulkStretch none;
    none.unfitUntil = until;
    return none;
}

// Where the stretch from `begin` ends: at the array's ']', or when the array goes on past the window at the
// window's last line end (a number may continue in the next window). Whatever makes the window unfit is said up
// to the end of the array, not of the window: the next array in the window may well be fit.
BulkStretch findStretchEnd(const char* begin, const char* windowEnd, bool atEof)
{
    const std::size_t span = std::size_t(windowEnd - begin);
    const char* stop = static_cast<const char*>(std::memchr(begin, ']', span));
    if (std::memchr(begin, '#', std::size_t((stop ? stop : windowEnd) - begin)))
        return unfitUntil(stop ? stop : windowEnd);  // comments inside the array: the careful path
    if (!stop) {
        if (atEof)
            return unfitUntil(windowEnd);
        stop = windowEnd;
        while (stop > begin && stop[-1] != '\n')
            --stop;
        if (std::size_t(stop - begin) < kMinBulk)
            return unfitUntil(windowEnd);  // long lines: this window is read the careful way
    }
    if (std::size_t(stop - begin) < kMinBulk)
        return unfitUntil(stop);  // the array ends soon: read its tail the careful way, then look again
    BulkStretch stretch;
    stretch.begin = begin;
    stretch.stop = stop;
    return stretch;
}

// Where the space for this window's numbers in `out`, and in the spare block for the ones after, is faulted in.
struct WarmRanges {
    const void* out = nullptr;
    std::size_t outBytes = 0;
    const void* spare = nullptr;
    std::size_t spareBytes = 0;
};

// Makes room in `out` for `needed` elements, growing geometrically: reserving just this window's share each
// time would copy the whole array each time. Grows into the spare block when it is large enough, and allocates
// the next spare block once `out` is half full.
template <typename T>
void makeRoom(std::vector<T>& out, SpareBlock<T>& spare, std::size_t needed)
{
    if (out.capacity() < needed) {
        if (spare.block.capacity() >= needed) {
            spare.block.assign(out.begin(), out.end());
            out.swap(spare.block);
            std::vector<T>().swap(spare.block);
        } else {
            out.reserve(std::max(needed, 2 * out.capacity()));
        }
        spare.warmed = 0;
    }
    if (2 * out.size() >= out.capacity() && spare.block.capacity() < 2 * out.capacity()) {
        std::vector<T>().swap(spare.block);
        spare.block.reserve(2 * out.capacity());
        spare.warmed = 0;
    }
}

// What the helper faults in having converted its half: the pages of `out` the next window will fill, which the
// lexer's thread would otherwise wait for (it also copies the helper's numbers in), and a slice of the spare
// block, which is marked warmed.
template <typename T>
WarmRanges planWarming(const std::vector<T>& out, SpareBlock<T>& spare, std::size_t needed, std::size_t share)
{
    WarmRanges warm;
    const std::size_t warmEnd = std::min(out.capacity(), needed + 2 * share);
    warm.out = out.data() + needed;
    warm.outBytes = warmEnd > needed ? (warmEnd - needed) * sizeof(T) : 0;
    const std::size_t spareEnd =
        std::min(std::min(spare.block.capacity(), out.capacity() + 2 * share), spare.warmed + 4 * share);
    warm.spare = spare.block.data() + spare.warmed;
    warm.spareBytes = spareEnd > spare.warmed ? (spareEnd - spare.warmed) * sizeof(T) : 0;
    spare.warmed = std::max(spare.warmed, spareEnd);
    return warm;
}

}  // namespace

BulkStretch findBulkStretch(const char* begin, const char* windowEnd, bool atEof)
{
    if (std::size_t(windowEnd - begin) < kMinBulk)
        return {};
    BulkStretch stretch = findStretchEnd(begin, windowEnd, atEof);
    if (!stretch.stop)
        return stretch;
    const char* middle = begin + (stretch.stop - begin) / 2;
    while (middle < stretch.stop && *middle != '\n')
        ++middle;
    if (middle == stretch.stop)
        return unfitUntil(stretch.stop);
    stretch.middle = middle + 1;
    return stretch;
}

template <typename T>
std::vector<T>& BulkNumberReader::secondHalf()
{
    if constexpr (std::is_same_v<T, float>)
        return m_floats;
    else
        return m_ints;
}

template <typename T>
SpareBlock<T>& BulkNumberReader::spareBlock()
{
    if constexpr (std::is_same_v<T, float>)
        return m_spareFloats;
    else
        return m_spareInts;
}

template <typename T>
bool BulkNumberReader::read(const BulkStretch& stretch, std::vector<T>& out, BulkLines& lines)
{
    std::vector<T>& second = secondHalf<T>();
    SpareBlock<T>& spare = spareBlock<T>();
    second.clear();
    const std::size_t before = out.size();
    const std::size_t share = std::size_t(stretch.stop - stretch.begin) / 6;
    const std::size_t needed = before + share;
    makeRoom(out, spare, needed);
    const WarmRanges warm = planWarming(out, spare, needed, share);

    // The faulting in is not waited for; should the memory be reallocated or freed meanwhile, it only costs time.
    BulkLines secondLines;
    bool secondOk = false;
    m_worker.start([&] { secondOk = parseRun(stretch.middle, stretch.stop, second, secondLines); },
                   [warm] {
                       prefaultForWriting(warm.out, warm.outBytes);
                       prefaultForWriting(warm.spare, warm.spareBytes);
                   });
    BulkLines firstLines;
    const bool firstOk = parseRun(stretch.begin, stretch.middle, out, firstLines);
    m_worker.wait();
    if (!firstOk || !secondOk) {
        out.resize(before);
        return false;
    }

    out.insert(out.end(), second.begin(), second.end());
    lines.count = firstLines.count + secondLines.count;
    lines.lastStart = secondLines.lastStart ? secondLines.lastStart : firstLines.lastStart;
    return true;
}

template bool BulkNumberReader::read(const BulkStretch&, std::vector<float>&, BulkLines&);
template bool BulkNumberReader::read(const BulkStretch&, std::vector<std::int32_t>&, BulkLines&);

}  // namespace fdp::vrml
