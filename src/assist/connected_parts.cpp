#include "connected_parts.h"

#include <numeric>

namespace fdp::assist {

std::vector<std::vector<int>> connectedParts(const ModelGeometry& model)
{
    std::vector<std::vector<int>> parts(model.size());
    for (std::size_t s = 0; s < model.size(); ++s) {
        const std::size_t n = model[s].positions.size();
        std::vector<int> parent(n);
        std::iota(parent.begin(), parent.end(), 0);
        const auto root = [&](int v) {
            while (parent[std::size_t(v)] != v)
                v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
            return v;
        };
        for (std::size_t t = 0; t < model[s].triangles.size(); ++t) {
            const auto tri = model[s].triangles[t];
            if (tri[0] < n && tri[1] < n && tri[2] < n) {
                parent[std::size_t(root(int(tri[1])))] = root(int(tri[0]));
                parent[std::size_t(root(int(tri[2])))] = root(int(tri[0]));
            }
        }
        parts[s].resize(n);
        for (std::size_t v = 0; v < n; ++v)
            parts[s][v] = model[s].triangles.empty() ? 0 : root(int(v));
    }
    return parts;
}

}  // namespace fdp::assist
