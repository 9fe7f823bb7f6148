#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace fdp::vrml {

// The first attribute index of a surface's corners, in order, that falls outside [0, count): checked while the
// faces are read instead of in another pass over the corners.
struct IndexCheck {
    static constexpr std::size_t kBlock = 4096;

    const std::vector<std::int32_t>* index = nullptr;  // null: the attribute is not given, or cannot be wrong
    bool perVertex = true;
    std::size_t count = 0;
    std::optional<std::int64_t> bad;

    // Stops checking (index = null) when no corner of any face can be out of range, which one pass over the
    // index tells at a fraction of the cost of looking at every corner.
    void skipWhenAllInRange(const std::vector<std::int32_t>& coordIndex, std::size_t points);

    // Checks the index of one corner: `slot`, its place in coordIndex, of face `face`.
    void corner(const std::vector<std::int32_t>& coordIndex, std::uint32_t slot, std::uint32_t face)
    {
        if (!index || bad)
            return;
        std::int64_t idx;
        if (perVertex)
            idx = index->empty() ? coordIndex[slot] : (slot < index->size() ? (*index)[slot] : -1);
        else
            idx = index->empty() ? std::int64_t(face) : (face < index->size() ? (*index)[face] : -1);
        if (idx < 0 || std::size_t(idx) >= count)
            bad = idx;
    }
};

}  // namespace fdp::vrml
