#pragma once

// A vertex of a model: `surface.vertex` as a .fdp file stores it. The one (surface, vertex) type of every layer:
// the vertex grid, the suggestion and detection code, the document, the views. Plain C++20.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace fdp {

struct VertexRef {
    int surface = -1;
    int vertex = -1;

    // Says nothing about whether a model has the vertex, only that it names one.
    bool valid() const { return surface >= 0 && vertex >= 0; }
    // By surface, then vertex (as std::pair orders them).
    friend auto operator<=>(const VertexRef&, const VertexRef&) = default;
};

}  // namespace fdp

template <>
struct std::hash<fdp::VertexRef> {
    std::size_t operator()(const fdp::VertexRef& v) const noexcept
    {
        return std::hash<std::int64_t>{}((std::int64_t(v.surface) << 32) | std::uint32_t(v.vertex));
    }
};
