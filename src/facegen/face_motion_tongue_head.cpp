// The tongue (43-47) on its own surface, and the head's pitch, yaw and roll (48-50) about the top of the spine,
// every surface alike, the weight fading down the neck so the neck's cut edge stays.

#include "face_motion_parts.h"

namespace fdp::facegen::detail {

namespace {

struct TongueBox {
    glm::vec3 lo{1e9f}, hi{-1e9f};
    float length() const { return std::max(hi.z - lo.z, 1e-3f); }
};

TongueBox tongueBox(const MotionContext& c)
{
    TongueBox b;
    for (const glm::vec3& p : c.head[kTongue]) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

void addTipFap(const MotionContext& c, const TongueBox& box, int fap, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const glm::vec3 tip = c.point("6.1");
    const auto weight = [&](const glm::vec3& p) { return smoothstep(box.lo.z + 0.25f * box.length(), tip.z, p.z); };
    const glm::vec3 d = c.amount(info) * info.direction / ownWeight(weight(tip));
    TargetDraft t{fap, {}};
    t.add(c, kTongue, [&](std::uint32_t, const glm::vec3& p) { return weight(p) * d; });
    out.push_back(std::move(t));
}

void addTongueFaps(const MotionContext& c, std::vector<TargetDraft>& out)
{
    if (c.head[kTongue].empty())
        return;
    const TongueBox box = tongueBox(c);
    for (int fap : {43, 44, 45})
        addTipFap(c, box, fap, out);
    {
        // raise_tongue: the dorsum round 6.2, its upper surface most.
        const motion::FapInfo& info = *motion::findFap(46);
        const glm::vec3 top = c.point("6.2");
        const auto weight = [&](const glm::vec3& p) {
            return bump((p.z - top.z) / (0.8f * box.length())) * (0.3f + 0.7f * smoothstep(box.lo.y, top.y, p.y));
        };
        const glm::vec3 d = c.amount(info) * info.direction / ownWeight(weight(top));
        TargetDraft t{46, {}};
        t.add(c, kTongue, [&](std::uint32_t, const glm::vec3& p) { return weight(p) * d; });
        out.push_back(std::move(t));
    }
    {
        // tongue_roll: each side turns up about the midline of the dorsum, more towards the edges (6.3, 6.4)
        // and towards the front.
        const motion::FapInfo& info = *motion::findFap(47);
        const float angle = c.amount(info);
        const float halfWidth = std::max(0.5f * (box.hi.x - box.lo.x), 1e-3f);
        const float axisY = c.point("6.2").y;
        TargetDraft t{47, {}};
        t.add(c, kTongue, [&](std::uint32_t, const glm::vec3& p) {
            const float side = p.x >= 0.0f ? 1.0f : -1.0f;
            const float a = side * angle * smoothstep(0.0f, halfWidth, std::abs(p.x)) *
                            smoothstep(box.lo.z, box.lo.z + 0.4f * box.length(), p.z);
            return rotateAbout(p, {0.0f, axisY, p.z}, info.direction, a) - p;
        });
        out.push_back(std::move(t));
    }
}

}  // namespace

void addTongueMotion(const MotionContext& c, std::vector<TargetDraft>& out) { addTongueFaps(c, out); }

void addHeadMotion(const MotionContext& c, std::vector<TargetDraft>& out)
{
    const glm::vec3 pivot = c.a.spineTop;
    const auto weight = [&](const glm::vec3& p) {
        const glm::vec3 d = p - c.a.rayOrigin;
        const float len = glm::length(d);
        const float phi = len > 0.0f ? std::acos(std::clamp(d.y / len, -1.0f, 1.0f)) : 0.0f;
        return 1.0f - smoothstep(2.3f, c.a.neckPhi - 0.01f, phi);
    };
    for (int fap : {48, 49, 50}) {
        const motion::FapInfo& info = *motion::findFap(fap);
        const float angle = c.amount(info);
        TargetDraft t{fap, {}};
        for (int s = 0; s < int(c.head.size()); ++s)
            t.add(c, s, [&](std::uint32_t, const glm::vec3& p) {
                const float w = weight(p);
                return w > 0.0f ? w * (rotateAbout(p, pivot, info.direction, angle) - p) : glm::vec3(0.0f);
            });
        out.push_back(std::move(t));
    }
}

}  // namespace fdp::facegen::detail
