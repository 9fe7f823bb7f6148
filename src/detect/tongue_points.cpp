#include "tongue_points.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace fdp::detect {

namespace {

// The slab of vertices at the depth is this many vertex spacings thick, and the midline this wide.
constexpr float kSlab = 1.5f;

}  // namespace

std::optional<TonguePoints> tonguePointsBehindTip(const assist::MeshIndex& target, int tongue, const glm::vec3& tip,
                                                  float depth, const glm::vec3& front, const glm::vec3& up,
                                                  const glm::vec3& left)
{
    const ModelGeometry& model = target.model();
    if (tongue < 0 || std::size_t(tongue) >= model.size() || !(depth > 0.0f))
        return std::nullopt;
    const auto positions = model[std::size_t(tongue)].positions;
    const float half = kSlab * std::max(target.spacing(tongue), 1e-6f);
    // The tongue must reach past the depth, or the slab would only graze its back.
    float deepest = 0.0f;
    for (const glm::vec3& p : positions)
        deepest = std::max(deepest, glm::dot(tip - p, front));
    if (deepest < depth + half)
        return std::nullopt;
    TonguePoints out{{-1, -1}, {-1, -1}, {-1, -1}};
    float top = -INFINITY, most = -INFINITY, least = INFINITY;
    std::vector<int> slab;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3 d = positions[v] - tip;
        if (std::abs(-glm::dot(d, front) - depth) > half)
            continue;
        slab.push_back(int(v));
        const float across = glm::dot(d, left), height = glm::dot(d, up);
        // The top of the midline: high and near the middle (a coarse tongue has no vertex right on it).
        if (std::abs(across) <= half && height - std::abs(across) > top) {
            top = height - std::abs(across);
            out.middle = {tongue, int(v)};
        }
        most = std::max(most, across);
        least = std::min(least, across);
    }
    // The borders: the vertices nearest to where the tongue is widest, at the depth itself (the slab's rings of
    // vertices lie in front of and behind it).
    const auto nearestTo = [&](float across) {
        VertexRef best{-1, -1};
        float closest = INFINITY;
        for (int v : slab) {
            const glm::vec3 d = positions[std::size_t(v)] - tip;
            const float off = std::hypot(-glm::dot(d, front) - depth, glm::dot(d, left) - across);
            if (off < closest) {
                closest = off;
                best = {tongue, v};
            }
        }
        return best;
    };
    out.left = nearestTo(most);
    out.right = nearestTo(least);
    if (out.middle.surface < 0 || out.left.surface < 0 || !(most > half) || !(least < -half))
        return std::nullopt;
    return out;
}

}  // namespace fdp::detect
