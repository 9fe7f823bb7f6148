// The chin's corners 2.11/2.12 ("chin left/right corner", 8.7.x < x < 8.3.x): on the chin's lower outline in the
// face's frontal plane through the chin's bottom 2.1, halfway across between the lower lip's outer midpoint 8.7
// (8.8) and the mouth corner 8.3 (8.4), the mean of the two sides when both are there. The point is the lowest
// skin hit of a vertical line there (the chin's underside), within `kBelow` under 2.1 and above the lip. Only on a
// chin with a flat, level underside (chin_profile.cpp); the corner is left as placed otherwise or without a hit.

#include "detect/refinement_context.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>
#include <optional>

namespace fdp::detect::refinement {

namespace {

constexpr float kBelow = 0.05f;  // face sizes under 2.1 a hit may lie (the chin's underside dips under its bottom)

// The lowest height at which the vertical line through (across, depth) meets `skin`'s triangles between `lo`
// and `hi`; nullopt when it meets none there.
std::optional<float> lowestHit(const Context& c, int skin, float across, float depth, float lo, float hi)
{
    const Frame& f = c.frame();
    const SurfaceGeometry& s = c.target().model()[std::size_t(skin)];
    const auto flat = [&](const glm::vec3& p) { return glm::vec2(f.across(p) - across, glm::dot(p, f.front) - depth); };
    const auto cross = [](const glm::vec2& a, const glm::vec2& b) { return a.x * b.y - a.y * b.x; };
    std::optional<float> best;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const TriangleView::Triangle tri = s.triangles[t];
        if (tri[0] >= s.positions.size() || tri[1] >= s.positions.size() || tri[2] >= s.positions.size())
            continue;
        const glm::vec3 &a = s.positions[tri[0]], &b = s.positions[tri[1]], &p = s.positions[tri[2]];
        const glm::vec2 a2 = flat(a), b2 = flat(b), c2 = flat(p);
        const float area = cross(b2 - a2, c2 - a2);
        if (std::abs(area) < 1e-12f)
            continue;
        // Barycentric weights of the line's foot (the origin of the flat coordinates).
        const float wb = cross(-a2, c2 - a2) / area, wc = cross(b2 - a2, -a2) / area, wa = 1.0f - wb - wc;
        if (wa < 0.0f || wb < 0.0f || wc < 0.0f)
            continue;
        const float h = glm::dot(wa * a + wb * b + wc * p, f.up);
        if (h >= lo && h <= hi && (!best || h < *best))
            best = h;
    }
    return best;
}

// Halfway across between the lip's outer midpoint and the mouth corner on one side (signed, + on the face's
// left); nullopt when either is missing or they are not on one side in order.
std::optional<float> halfway(const Context& c, FeaturePointId lipMid, FeaturePointId mouthCorner)
{
    const auto lip = c.position(lipMid), mouth = c.position(mouthCorner);
    if (!lip || !mouth)
        return std::nullopt;
    const float a = c.frame().across(*lip), b = c.frame().across(*mouth);
    if (a * b <= 0.0f || std::abs(b) <= std::abs(a))
        return std::nullopt;
    return 0.5f * (a + b);
}

void placeCorner(Context& c, int skin, FeaturePointId corner, FeaturePointId lipMid, float across,
                 const glm::vec3& bottom)
{
    const auto lip = c.position(lipMid);
    if (!c.movable(corner) || !lip)
        return;
    const Frame& f = c.frame();
    const float depth = glm::dot(bottom, f.front);
    const float hBottom = glm::dot(bottom, f.up), hLip = glm::dot(*lip, f.up);
    const std::optional<float> h = lowestHit(c, skin, across, depth, hBottom - kBelow * f.size, hLip);
    if (!h)
        return;
    const glm::vec3 point = (glm::dot(f.mid, f.left) + across) * f.left + depth * f.front + *h * f.up;
    const VertexRef v = c.freeVertexNear(skin, point, corner);
    if (v.surface < 0)
        return;
    c.move(corner, v, 0.75f,
           "on the chin's lower outline at 2.1's depth, halfway between the lip's midpoint and "
           "the mouth corner");
}

}  // namespace

void refineChinCorners(Context& c, const RefinementOptions& o)
{
    const FeaturePointId bottomId{2, 1};
    const int skin = c.surfaceOf(bottomId);
    const auto bottom = c.position(bottomId);
    if (skin < 0 || !bottom || c.target().model()[std::size_t(skin)].triangles.empty())
        return;
    // A round chin's outline has no corner where its front meets its underside: where the corners are on it is
    // a convention (the generator puts them halfway down the chin's front), and the registration's stays.
    if (!flatChinUnderside(c, o))
        return;
    // The face is mirror symmetric: with both sides' bands, each corner takes their mean distance from the
    // midline (one side's lip points may be a few millimetres off where the other's are right).
    // A side whose band lies on the other side of the midline has none.
    std::optional<float> left = halfway(c, {8, 7}, {8, 3}), right = halfway(c, {8, 8}, {8, 4});
    if (left && *left <= 0.0f)
        left.reset();
    if (right && *right >= 0.0f)
        right.reset();
    const float both = left && right ? 0.5f * (*left - *right) : 0.0f;
    if (left)
        placeCorner(c, skin, {2, 11}, {8, 7}, right ? both : *left, *bottom);
    if (right)
        placeCorner(c, skin, {2, 12}, {8, 8}, left ? -both : *right, *bottom);
}

}  // namespace fdp::detect::refinement
