#include "index_check.h"

#include <algorithm>

namespace fdp::vrml {

void IndexCheck::skipWhenAllInRange(const std::vector<std::int32_t>& coordIndex, std::size_t points)
{
    if (!index)
        return;
    bool inRange = true;
    if (perVertex && index->empty()) {
        inRange = count >= points;  // the points' own indices, which the faces check
    } else if (perVertex) {
        inRange = index->size() >= coordIndex.size();
        for (std::size_t k = 0; inRange && k < coordIndex.size(); k += kBlock) {
            bool bad = false;
            for (std::size_t e = std::min(k + kBlock, coordIndex.size()), j = k; j < e; ++j)
                bad |= coordIndex[j] >= 0 && std::uint64_t(std::uint32_t((*index)[j])) >= count;
            inRange = !bad;
        }
    } else {
        std::size_t faces = 0;
        for (const std::int32_t v : coordIndex)
            faces += v < 0;
        faces += !coordIndex.empty() && coordIndex.back() >= 0;
        inRange = index->empty() ? count >= faces : index->size() >= faces;
        for (std::size_t f = 0; inRange && !index->empty() && f < faces; ++f)
            inRange = std::uint64_t(std::uint32_t((*index)[f])) < count;
    }
    if (inRange)
        index = nullptr;
}

}  // namespace fdp::vrml
