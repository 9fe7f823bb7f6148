// The jaw (open_jaw, thrust_jaw, shift_jaw, depress_chin): the lower teeth and the tongue move rigidly, the skin
// by a weight that is 1 on the lower lip, the chin and the jaw and fades to 0 towards the upper lip, the cheeks,
// the ears, the back of the neck and the neck's cut.

#include "face_motion_parts.h"

namespace fdp::facegen::detail {

namespace {

// The polar angle of p seen from the skin's ray origin, from +y: the skin's rows (skin_shape.h).
float rayPhi(const MotionContext& c, const glm::vec3& p)
{
    const glm::vec3 d = p - c.a.rayOrigin;
    const float len = glm::length(d);
    return len > 0.0f ? std::acos(std::clamp(d.y / len, -1.0f, 1.0f)) : 0.0f;
}

// How much a skin vertex follows the jaw.
float jawWeight(const MotionContext& c, std::uint32_t v, const glm::vec3& p)
{
    const SkinPart part = c.part(v);
    if (part == SkinPart::LeftEar || part == SkinPart::RightEar)
        return 0.0f;
    const float s = std::abs(p.x) / c.cornerX;
    const float below = c.mouthLineY(p.x) - p.y;  // cm under the mouth line
    // Across the mouth line the weight rises from 0 (above) to 1 (below), over more skin at the cheeks.
    const float width = 2.0f + 0.6f * smoothstep(1.0f, 2.0f, s);
    const float b = smoothstep(-width, width, below);
    // Between the lips the cut lets the lips part: the lower one follows fully in the middle, the upper one
    // stays; towards the inner corners both come back to b, so the corners stretch and nothing tears.
    const float front =
        smoothstep(c.mouthZ - 4.0f, c.mouthZ - 2.5f, p.z) * (1.0f - smoothstep(1.5f, 3.0f, std::abs(below)));
    const float g = (1.0f - smoothstep(0.0f, c.innerX / c.cornerX, s)) * front;
    float w = b;
    if (part == SkinPart::Upper)
        w = b * (1.0f - g);
    else if (part == SkinPart::Lower)
        w = b + (1.0f - b) * g;
    // Towards the ears and the back of the neck, and down the throat to the neck's cut.
    w *= smoothstep(-0.5f, 3.5f, p.z);
    w *= 1.0f - smoothstep(2.5f, c.a.neckPhi - 0.01f, rayPhi(c, p));
    return w;
}

void addRigidJaw(const MotionContext& c, TargetDraft& t, const std::function<glm::vec3(const glm::vec3&)>& move,
                 float skinScale)
{
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
        const float w = jawWeight(c, v, p) * skinScale;
        return w > 0.0f ? w * (move(p) - p) : glm::vec3(0.0f);
    });
    for (int s : {kLowerTeeth, kTongue})
        t.add(c, s, [&](std::uint32_t, const glm::vec3& p) { return move(p) - p; });
}

}  // namespace

glm::vec3 jawHinge(const MotionContext& c) { return {0.0f, -2.2f * c.a.faceHeight, 0.9f}; }

void addJawMotion(const MotionContext& c, std::vector<TargetDraft>& out)
{
    const glm::vec3 hinge = jawHinge(c);
    const glm::vec3 chin = c.point("2.1");
    const float skinAt21 = ownWeight(jawWeight(c, std::uint32_t(c.model.landmark("2.1")->vertex), chin));
    {
        // open_jaw: the turn about the hinge (with the condyles' glide forward and down the joint's slope, as a
        // real jaw opens: a pure turn would swing the chin, which lies mostly under the hinge, back rather than
        // down) that lowers 2.1 by the full value.
        const float drop = c.amount(*motion::findFap(3));
        const glm::vec3 glidePerRadian{0.0f, -1.5f, 3.5f};
        const auto open = [&](const glm::vec3& p, float angle) {
            return rotateAbout(p, hinge, {1.0f, 0.0f, 0.0f}, angle) + angle * glidePerRadian;
        };
        // The drop first grows with the angle, then shrinks (the chin swings back under the hinge): search below
        // the angle of the largest drop, which a face whose MNS is unusually long (FaceOptions::upperLipDip) gets.
        float hi = 0.0f;
        for (float a = 0.01f; a < 1.2f && chin.y - open(chin, hi).y < drop; a += 0.01f)
            if (chin.y - open(chin, a).y > chin.y - open(chin, hi).y)
                hi = a;
        float lo = 0.0f;
        for (int i = 0; i < 40; ++i) {
            const float mid = 0.5f * (lo + hi);
            (chin.y - open(chin, mid).y < drop ? lo : hi) = mid;
        }
        const float angle = 0.5f * (lo + hi);
        TargetDraft t{3, {}};
        addRigidJaw(
            c, t, [&](const glm::vec3& p) { return open(p, angle); }, 1.0f / skinAt21);
        out.push_back(std::move(t));
    }
    for (int fap : {14, 15}) {
        const motion::FapInfo& info = *motion::findFap(fap);
        const glm::vec3 d = c.amount(info) * info.direction;
        TargetDraft t{fap, {}};
        addRigidJaw(
            c, t, [&](const glm::vec3& p) { return p + d; }, 1.0f / skinAt21);
        out.push_back(std::move(t));
    }
    {
        // depress_chin: the chin's soft tissue up, kept off the lower lip.
        const motion::FapInfo& info = *motion::findFap(18);
        const glm::vec3 p210 = c.point("2.10");
        const auto weight = [&](std::uint32_t v, const glm::vec3& p) {
            if (c.part(v) != SkinPart::Lower)
                return 0.0f;
            const glm::vec3 q = (p - p210) / glm::vec3(2.2f, 1.8f, 2.0f);
            const float below = c.mouthLineY(p.x) - p.y;
            return bump(glm::length(q)) * smoothstep(0.5f * c.lowerLipHeight, 1.3f * c.lowerLipHeight, below);
        };
        const float at = ownWeight(weight(std::uint32_t(c.model.landmark("2.10")->vertex), p210));
        const glm::vec3 d = c.amount(info) * info.direction / at;
        TargetDraft t{18, {}};
        t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) { return weight(v, p) * d; });
        out.push_back(std::move(t));
    }
}

}  // namespace fdp::facegen::detail
