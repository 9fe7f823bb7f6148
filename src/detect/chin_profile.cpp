// The chin on the face's midline profile: 2.1, the bottom of the chin, where its front curve meets its underside
// (the lowest point of the face's outline seen from the front: there the skin's normal turns to the face's
// down); 2.10, the chin boss, the most prominent point of the chin between the hollow under the lower lip and
// 2.1. Both stay near where the registration put them (within `reach`), so the lip or the neck cannot take them.

#include "detect/refinement_context.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace fdp::detect::refinement {

namespace {

constexpr float kReach = 0.12f;  // face sizes from the registration's point

struct ProfileVertex {
    VertexRef ref;
    glm::vec3 position{0.0f}, normal{0.0f};
};

// The skin's vertices on the mirror plane below the lower lip, their normals facing out, those facing up or back
// (inside the mouth) left out.
std::vector<ProfileVertex> chinProfile(const Context& c, int skin, const glm::vec3& lip, const glm::vec3& chin,
                                       const RefinementOptions& o)
{
    const Frame& f = c.frame();
    const float band = o.midlineBand * std::max(c.target().spacing(skin), 1e-6f);
    std::vector<ProfileVertex> out;
    const auto positions = c.target().model()[std::size_t(skin)].positions;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3& p = positions[v];
        if (std::abs(f.across(p)) <= band && glm::dot(p - lip, f.up) < 0.0f && glm::length(p - chin) <= 0.35f * f.size)
            out.push_back({{skin, int(v)}, p, c.target().normal({skin, int(v)})});
    }
    if (out.empty())
        return out;
    // The winding may be inside out: the most frontward vertex faces the front.
    const auto front = std::max_element(out.begin(), out.end(), [&](const ProfileVertex& a, const ProfileVertex& b) {
        return glm::dot(a.position, f.front) < glm::dot(b.position, f.front);
    });
    if (glm::dot(front->normal, f.front) < 0.0f)
        for (ProfileVertex& p : out)
            p.normal = -p.normal;
    std::erase_if(out, [&](const ProfileVertex& p) {
        return glm::dot(p.normal, f.up) > 0.5f || glm::dot(p.normal, f.front) < -0.5f;
    });
    return out;
}

// The chin's underside when it is flat and level: the line (height against depth) through the profile's vertices
// facing down within `flatAngle`, when there are 3 or more spanning `flatSpan` face sizes in depth and the line
// is level within `levelAngle`; nullopt otherwise. On a round chin or an underside that rises towards the neck the
// lowest point is clear, and the registration places it; on a level one every vertex along it is about as low,
// and the outline's lowest point seen from the front is the underside's front end.
std::optional<std::pair<float, float>> flatUnderside(const Frame& f, const std::vector<ProfileVertex>& profile,
                                                     const glm::vec3& bottom, const glm::vec3& boss)
{
    constexpr float flatAngle = 10.0f, levelAngle = 5.0f, flatSpan = 0.15f, flatReach = 0.25f;
    double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    float lo = INFINITY, hi = -INFINITY;
    for (const ProfileVertex& p : profile)
        if (glm::dot(p.normal, -f.up) >= std::cos(glm::radians(flatAngle)) &&
            glm::dot(p.position - boss, f.up) < 0.0f && glm::length(p.position - bottom) <= flatReach * f.size) {
            const double x = glm::dot(p.position, f.front), y = glm::dot(p.position, f.up);
            n += 1.0;
            sx += x;
            sy += y;
            sxx += x * x;
            sxy += x * y;
            lo = std::min(lo, float(x));
            hi = std::max(hi, float(x));
        }
    const double det = n * sxx - sx * sx;
    if (n < 3.0 || hi - lo < flatSpan * f.size || !(std::abs(det) > 0.0))
        return std::nullopt;
    const double slope = (n * sxy - sx * sy) / det;
    if (std::abs(slope) > std::tan(glm::radians(double(levelAngle))))
        return std::nullopt;
    return std::pair<float, float>{float((sy - slope * sx) / n), float(slope)};
}

// The chin's front and the hollow above it face the front (within 60 degrees); its underside and the neck
// behind it do not.
bool facesFront(const Frame& f, const ProfileVertex& p) { return glm::dot(p.normal, f.front) >= 0.5f; }

// The least frontward point of the face's outer profile between two heights: per band of `bin` in height the
// most frontward vertex facing the front (the skin inside the mouth lies behind it), the least of those.
float hollowAbove(const Frame& f, const std::vector<ProfileVertex>& profile, float from, float to, float bin)
{
    std::vector<float> outer(std::size_t(std::clamp((to - from) / bin, 0.0f, 1000.0f)) + 1, -INFINITY);
    for (const ProfileVertex& u : profile) {
        const float h = glm::dot(u.position, f.up);
        if (h > from && h < to && facesFront(f, u)) {
            float& band = outer[std::min(outer.size() - 1, std::size_t((h - from) / bin))];
            band = std::max(band, glm::dot(u.position, f.front));
        }
    }
    float hollow = INFINITY;
    for (float v : outer)
        if (v > -INFINITY)
            hollow = std::min(hollow, v);
    return hollow;
}

}  // namespace

bool flatChinUnderside(const Context& c, const RefinementOptions& o)
{
    const int skin = c.surfaceOf({2, 1});
    const auto bottom = c.position({2, 1}), boss = c.position({2, 10});
    auto lip = c.position({8, 2});
    if (!lip)
        lip = c.position({2, 3});
    if (skin < 0 || !bottom || !boss || !lip || c.target().model()[std::size_t(skin)].triangles.empty())
        return false;
    return flatUnderside(c.frame(), chinProfile(c, skin, *lip, *bottom, o), *bottom, *boss).has_value();
}

void refineChin(Context& c, const RefinementOptions& o)
{
    const FeaturePointId bottomId{2, 1}, bossId{2, 10};
    const int skin = c.surfaceOf(bottomId);
    const auto bottom = c.position(bottomId), boss = c.position(bossId);
    auto lip = c.position({8, 2});
    if (!lip)
        lip = c.position({2, 3});
    if (skin < 0 || !bottom || !boss || !lip || c.target().model()[std::size_t(skin)].triangles.empty())
        return;
    const Frame& f = c.frame();
    const std::vector<ProfileVertex> profile = chinProfile(c, skin, *lip, *bottom, o);
    const auto height = [&](const glm::vec3& p) { return glm::dot(p, f.up); };
    const auto front = [&](const ProfileVertex& p) { return glm::dot(p.position, f.front); };

    // 2.1: where the chin's front curve leaves its flat underside: the most frontward vertex facing down (within
    // the angle) that still lies on the underside's line. Seen from the front, the outline's lowest point.
    glm::vec3 chinBottom = *bottom;
    if (const auto underside = flatUnderside(f, profile, *bottom, *boss)) {
        const float cosDown = std::cos(glm::radians(o.chinDownAngle));
        const ProfileVertex* best = nullptr;
        for (const ProfileVertex& p : profile) {
            const float offLine = std::abs(height(p.position) - (underside->first + underside->second * front(p)));
            if (glm::dot(p.normal, -f.up) >= cosDown && height(p.position) < height(*boss) &&
                glm::length(p.position - *bottom) <= kReach * f.size && offLine <= o.chinOffUnderside * f.size &&
                (!best || front(p) > front(*best)))
                best = &p;
        }
        if (best && c.movable(bottomId) && c.isFree(best->ref, bottomId)) {
            chinBottom = best->position;
            c.move(bottomId, best->ref, 0.85f, "on the midline profile, where the chin's front meets its underside");
        }
    }

    // 2.10: the chin's most prominent vertex, the furthest in front of the hollow above it (the least frontward
    // vertex between it and the lower lip); none when the chin does not come `chinProminence` forward of it.
    const ProfileVertex* best = nullptr;
    float bestProminence = o.chinProminence * f.size;
    const float bin = std::max(c.target().spacing(skin), 1e-6f);
    for (const ProfileVertex& p : profile) {
        if (height(p.position) <= height(chinBottom) || glm::length(p.position - *boss) > kReach * f.size ||
            !facesFront(f, p))
            continue;
        const float hollow = hollowAbove(f, profile, height(p.position), height(*lip), bin);
        if (front(p) - hollow > bestProminence) {
            best = &p;
            bestProminence = front(p) - hollow;
        }
    }
    if (best && c.movable(bossId) && c.isFree(best->ref, bossId))
        c.move(bossId, best->ref, 0.85f, "on the midline profile, the chin's most prominent point");
}

}  // namespace fdp::detect::refinement
