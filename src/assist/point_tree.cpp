#include "point_tree.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace fdp::assist {
namespace {

constexpr std::int32_t kLeafSize = 8;

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

PointTree::PointTree(std::span<const glm::vec3> points, const std::function<bool(int)>& keep) : m_points(points)
{
    m_order.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        if (finite(points[i]) && (!keep || keep(int(i))))
            m_order.push_back(std::int32_t(i));
    if (!m_order.empty()) {
        m_nodes.reserve(2 * m_order.size() / kLeafSize + 2);
        build(0, std::int32_t(m_order.size()), 0);
    }
}

std::int32_t PointTree::build(std::int32_t begin, std::int32_t end, int depth)
{
    const std::int32_t id = std::int32_t(m_nodes.size());
    m_nodes.push_back({});
    if (end - begin <= kLeafSize || depth > 40) {
        m_nodes[std::size_t(id)] = {0.0f, -1, begin, end, -1, -1};
        return id;
    }
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::int32_t i = begin; i < end; ++i) {
        lo = glm::min(lo, m_points[std::size_t(m_order[std::size_t(i)])]);
        hi = glm::max(hi, m_points[std::size_t(m_order[std::size_t(i)])]);
    }
    const glm::vec3 extent = hi - lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const std::int32_t mid = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
                     [&](std::int32_t a, std::int32_t b) {
                         return m_points[std::size_t(a)][axis] < m_points[std::size_t(b)][axis];
                     });
    const float split = m_points[std::size_t(m_order[std::size_t(mid)])][axis];
    const std::int32_t left = build(begin, mid, depth + 1);
    const std::int32_t right = build(mid, end, depth + 1);
    m_nodes[std::size_t(id)] = {split, axis, begin, end, left, right};
    return id;
}

template <typename Accept>
void PointTree::search(std::int32_t id, const glm::vec3& p, const Accept& accept, Hit& best, float& best2) const
{
    const Node& node = m_nodes[std::size_t(id)];
    if (node.axis < 0) {
        for (std::int32_t i = node.begin; i < node.end; ++i) {
            const std::int32_t index = m_order[std::size_t(i)];
            const glm::vec3 d = m_points[std::size_t(index)] - p;
            const float d2 = d.x * d.x + d.y * d.y + d.z * d.z;
            if (d2 < best2 && accept(index)) {
                best2 = d2;
                best.index = index;
            }
        }
        return;
    }
    const float delta = p[node.axis] - node.split;
    const std::int32_t nearSide = delta < 0.0f ? node.left : node.right;
    const std::int32_t farSide = delta < 0.0f ? node.right : node.left;
    search(nearSide, p, accept, best, best2);
    if (delta * delta < best2)
        search(farSide, p, accept, best, best2);
}

PointTree::Hit PointTree::nearest(const glm::vec3& p) const { return nearest(p, {}); }

PointTree::Hit PointTree::nearest(const glm::vec3& p, const std::function<bool(int)>& accept) const
{
    Hit best;
    if (m_nodes.empty() || !finite(p))
        return best;
    float best2 = std::numeric_limits<float>::infinity();
    if (accept)
        search(0, p, accept, best, best2);
    else
        search(
            0, p, [](int) { return true; }, best, best2);
    if (best.found())
        best.distance = std::sqrt(best2);
    return best;
}

}  // namespace fdp::assist
