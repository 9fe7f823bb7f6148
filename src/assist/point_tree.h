#pragma once

// A k-d tree over a set of points for nearest-point queries at any distance (fdp::VertexGrid answers "within a
// fixed radius" only). Built once in O(n log n); a query visits O(log n) nodes on well-spread points. Holds a
// view of the points, which must outlive it. Plain C++20 + GLM.

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <vector>

namespace fdp::assist {

class PointTree {
public:
    struct Hit {
        int index = -1;  // into the points given to the constructor; -1 when nothing was found
        float distance = std::numeric_limits<float>::infinity();

        bool found() const { return index >= 0; }
    };

    PointTree() = default;
    // Non-finite points are left out; so are the points whose index `keep` rejects, when given.
    explicit PointTree(std::span<const glm::vec3> points, const std::function<bool(int)>& keep = {});

    // The nearest point to `p`; not found for an empty tree or a non-finite `p`.
    Hit nearest(const glm::vec3& p) const;
    // The nearest point that `accept` takes (called only on candidates closer than the best so far).
    Hit nearest(const glm::vec3& p, const std::function<bool(int)>& accept) const;

    std::size_t size() const { return m_order.size(); }
    bool empty() const { return m_order.empty(); }

private:
    struct Node {
        float split = 0.0f;
        std::int32_t axis = -1;  // -1: leaf holding m_order[begin, end)
        std::int32_t begin = 0, end = 0;
        std::int32_t left = -1, right = -1;
    };
    std::int32_t build(std::int32_t begin, std::int32_t end, int depth);
    template <typename Accept>
    void search(std::int32_t node, const glm::vec3& p, const Accept& accept, Hit& best, float& best2) const;

    std::span<const glm::vec3> m_points;
    std::vector<std::int32_t> m_order;
    std::vector<Node> m_nodes;
};

}  // namespace fdp::assist
