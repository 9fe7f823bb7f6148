#include "tongue_points.h"

#include "detect/refinement_context.h"

#include <glm/geometric.hpp>

#include <algorithm>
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
    if (out.middle.surface < 0)
        return std::nullopt;
    // The borders: where the tongue's section at 6.2's depth is widest (through its triangles; the slab's rings of
    // vertices lie in front of and behind it), then the vertex nearest there.
    const float at = -glm::dot(positions[std::size_t(out.middle.vertex)] - tip, front);
    const auto triangles = model[std::size_t(tongue)].triangles;
    glm::vec3 widest[2] = {tip + most * left - at * front, tip + least * left - at * front};
    float extreme[2] = {-INFINITY, INFINITY};
    const auto behind = [&](std::uint32_t v) { return -glm::dot(positions[v] - tip, front) - at; };
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto tri = triangles[t];
        if (std::max({tri[0], tri[1], tri[2]}) >= positions.size())
            continue;
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t i = tri[std::size_t(e)], j = tri[std::size_t((e + 1) % 3)];
            const float si = behind(i), sj = behind(j);
            if ((si < 0.0f) == (sj < 0.0f) || si == sj)
                continue;
            const glm::vec3 q = positions[i] + (si / (si - sj)) * (positions[j] - positions[i]);
            const float across = glm::dot(q - tip, left);
            if (across > extreme[0]) {
                extreme[0] = across;
                widest[0] = q;
            }
            if (across < extreme[1]) {
                extreme[1] = across;
                widest[1] = q;
            }
        }
    }
    out.left = target.nearestOn(tongue, widest[0]);
    out.right = target.nearestOn(tongue, widest[1]);
    if (out.middle.surface < 0 || out.left.surface < 0 || !(most > half) || !(least < -half))
        return std::nullopt;
    return out;
}

float meanFaceSize(const std::optional<glm::vec3>& leftPupil, const std::optional<glm::vec3>& rightPupil,
                   const std::optional<glm::vec3>& chin)
{
    return leftPupil && rightPupil && chin ? 0.5f * (glm::length(*leftPupil - *chin) + glm::length(*rightPupil - *chin))
                                           : 0.0f;
}

namespace refinement {

namespace {

// This face's own |3.5 - 2.1| (and |3.6 - 2.1|): the frame's is the guide's carried over by the similarity, before
// the registration fitted the face. 0 when a point is missing.
float placedFaceSize(const Context& c)
{
    return meanFaceSize(c.position({3, 5}), c.position({3, 6}), c.position({2, 1}));
}

}  // namespace

void refineTongue(Context& c, const RefinementOptions& options)
{
    const std::optional<glm::vec3> tip = c.position({6, 1});
    const float size = placedFaceSize(c);
    const int tongue = c.surfaceOf({6, 1});
    if (!tip || tongue < 0 || !(size > 0.0f))
        return;
    const Frame& f = c.frame();
    const std::optional<TonguePoints> t =
        tonguePointsBehindTip(c.target(), tongue, *tip, options.tongueDepth * size, f.front, f.up, f.left);
    if (!t)
        return;
    const std::pair<FeaturePointId, VertexRef> moves[] = {{{6, 2}, t->middle}, {{6, 3}, t->left}, {{6, 4}, t->right}};
    for (const auto& [id, v] : moves)
        if (c.movable(id))
            if (const PlacedPoint* p = c.placement().find(id))
                c.move(id, v, p->confidence, p->reason + ", measured from the tongue's tip");
}

}  // namespace refinement

}  // namespace fdp::detect
