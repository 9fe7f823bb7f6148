// The eyes: the lids close by turning about the eyeball's centre (each skin vertex keeps its distance from it,
// so a lid slides over the eyeball and never into it), the eyeballs turn rigidly about their centres (the lids
// following a look up or down) and thrust forward with the skin round them.

#include "face_motion_parts.h"

#include <numbers>

namespace fdp::facegen::detail {

namespace {

// A vertex in eye-local angles (SkinShape::eyePoint): azimuth alpha toward the temple, elevation beta.
struct EyeLocal {
    float alpha = 0.0f, beta = 0.0f, dist = 0.0f;
    float weight = 0.0f;  // 0 outside the region round the eye the lids live in
};

EyeLocal eyeLocal(const MotionContext& c, int eye, const glm::vec3& p)
{
    const glm::vec3 d = p - c.eyeCentre(eye);
    EyeLocal e;
    e.dist = glm::length(d);
    const float r = c.a.eyeRadius;
    if (e.dist < 1e-6f || e.dist > 2.4f * r)
        return e;
    const glm::vec3 u = d / e.dist;
    const float side = eye == 0 ? 1.0f : -1.0f;
    e.alpha = std::atan2(side * u.x, u.z);
    e.beta = std::asin(std::clamp(u.y, -1.0f, 1.0f));
    e.weight = (1.0f - smoothstep(1.2f * r, 2.35f * r, e.dist)) * smoothstep(-0.2f, 0.2f, u.z);
    return e;
}

glm::vec3 fromEyeLocal(const MotionContext& c, int eye, float alpha, float beta, float dist)
{
    const float side = eye == 0 ? 1.0f : -1.0f;
    const glm::vec3 u{side * std::cos(beta) * std::sin(alpha), std::sin(beta), std::cos(beta) * std::cos(alpha)};
    return c.eyeCentre(eye) + dist * u;
}

// The opening at alpha: the upper lid's rim at top, the lower's at bottom, and how far a closing lid turns there
// (radians, 0 at and beyond the corners).
struct Opening {
    float top, bottom, gap;
};

Opening openingAt(const MotionContext& c, float alpha)
{
    const SkinShape::Fissure& f = c.shape.fissure();
    const float margin = c.shape.marginOffset();
    const auto at = [&](float a) {
        const float t = std::clamp((a - f.alpha0) / f.halfWidth, -1.0f, 1.0f);
        Opening o;
        o.top = c.shape.upperLidBeta(a) + margin * (1.0f - t * t);
        o.bottom = c.shape.lowerLidBeta(a) - margin * (1.0f - t * t);
        o.gap = std::max(o.top - o.bottom, 0.0f);
        return o;
    };
    Opening o = at(alpha);
    // The outline meets the corners at an infinite slope, and so would the turn: over the outer 30% of the
    // opening it tapers quadratically instead, leaving a hairline there when closed rather than tearing the
    // skin round the corners.
    constexpr float kTaper = 0.7f;
    const float t = std::clamp((alpha - f.alpha0) / f.halfWidth, -1.0f, 1.0f);
    if (std::abs(t) > kTaper) {
        const float edge = at(f.alpha0 + std::copysign(kTaper, t) * f.halfWidth).gap;
        o.gap = std::min(o.gap, edge * (1.0f - t * t) / (1.0f - kTaper * kTaper));
    }
    return o;
}

// How far (a fraction of the opening's gap) the lid turns a vertex at beta: 1 on the lid, fading towards the
// brow (upper) or the cheek (lower); in the opening (skin sunk under the eyeball) in proportion, so the opening
// closes up without folding.
float lidProfile(const Opening& o, float beta, bool upper)
{
    const float halfPi = 0.5f * std::numbers::pi_v<float>;
    if (upper) {
        if (beta < o.bottom)
            return 0.0f;
        if (beta < o.top)
            return (beta - o.bottom) / std::max(o.top - o.bottom, 1e-4f);
        return 1.0f - smoothstep(o.top, halfPi - 0.1f, beta);
    }
    if (beta > o.top)
        return 0.0f;
    if (beta > o.bottom)
        return (o.top - beta) / std::max(o.top - o.bottom, 1e-4f);
    return 1.0f - smoothstep(-o.bottom, 1.3f, -beta);
}

void addLidFap(const MotionContext& c, int fap, int eye, bool upper, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const Landmark* l = c.model.landmark(std::string(info.point));
    if (!l)
        return;
    // The turn that moves the landmark by the full value, vertically.
    const EyeLocal e1 = eyeLocal(c, eye, c.point(l->id));
    const Opening o1 = openingAt(c, e1.alpha);
    const float profile1 = lidProfile(o1, e1.beta, upper) * e1.weight;
    const float drop = c.amount(info) * (upper ? 1.0f : -1.0f);  // > 0: the lid's point goes down
    const float target = std::clamp(std::sin(e1.beta) - drop / std::max(e1.dist, 1e-3f), -1.0f, 1.0f);
    const float turn1 = e1.beta - std::asin(target);  // > 0: down
    const float scale = profile1 * o1.gap > 1e-4f ? turn1 / (profile1 * o1.gap) : 0.0f;
    TargetDraft t{fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
        const SkinPart part = c.part(v);
        if (part == SkinPart::LeftEar || part == SkinPart::RightEar)
            return glm::vec3(0.0f);
        const EyeLocal e = eyeLocal(c, eye, p);
        if (e.weight <= 0.0f)
            return glm::vec3(0.0f);
        const Opening o = openingAt(c, e.alpha);
        const float turn = scale * o.gap * lidProfile(o, e.beta, upper) * e.weight;
        return turn == 0.0f ? glm::vec3(0.0f) : fromEyeLocal(c, eye, e.alpha, e.beta - turn, e.dist) - p;
    });
    out.push_back(std::move(t));
}

// The eyeball turns rigidly; when it looks up or down (pitch) the lids follow it by half the angle, turning about
// its centre like a closing lid, so the rim keeps its place on the iris.
void addEyeballTurn(const MotionContext& c, int fap, int eye, bool pitch, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const float angle = c.amount(info);
    const glm::vec3 centre = c.eyeCentre(eye);
    TargetDraft t{fap, {}};
    if (pitch) {
        constexpr float kLidsFollow = 0.5f;
        t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
            const SkinPart part = c.part(v);
            if (part == SkinPart::LeftEar || part == SkinPart::RightEar)
                return glm::vec3(0.0f);
            const EyeLocal e = eyeLocal(c, eye, p);
            if (e.weight <= 0.0f)
                return glm::vec3(0.0f);
            const Opening o = openingAt(c, e.alpha);
            const float lids = lidProfile(o, e.beta, true) + lidProfile(o, e.beta, false);
            const float turn = kLidsFollow * angle * lids * e.weight;
            return turn == 0.0f ? glm::vec3(0.0f) : fromEyeLocal(c, eye, e.alpha, e.beta - turn, e.dist) - p;
        });
    }
    t.add(c, eye == 0 ? kLeftEye : kRightEye,
          [&](std::uint32_t, const glm::vec3& p) { return rotateAbout(p, centre, info.direction, angle) - p; });
    out.push_back(std::move(t));
}

void addEyeballThrust(const MotionContext& c, int fap, int eye, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const glm::vec3 d = c.amount(info) * info.direction;
    const glm::vec3 centre = c.eyeCentre(eye);
    const float r = c.a.eyeRadius;
    TargetDraft t{fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
        const SkinPart part = c.part(v);
        if (part == SkinPart::LeftEar || part == SkinPart::RightEar)
            return glm::vec3(0.0f);
        const float dist = glm::distance(p, centre);
        return (1.0f - smoothstep(1.2f * r, 2.0f * r, dist)) * d;
    });
    t.add(c, eye == 0 ? kLeftEye : kRightEye, [&](std::uint32_t, const glm::vec3&) { return d; });
    out.push_back(std::move(t));
}

}  // namespace

void addEyeMotion(const MotionContext& c, std::vector<TargetDraft>& out)
{
    addLidFap(c, 19, 0, true, out);
    addLidFap(c, 20, 1, true, out);
    addLidFap(c, 21, 0, false, out);
    addLidFap(c, 22, 1, false, out);
    addEyeballTurn(c, 23, 0, false, out);
    addEyeballTurn(c, 24, 1, false, out);
    addEyeballTurn(c, 25, 0, true, out);
    addEyeballTurn(c, 26, 1, true, out);
    addEyeballThrust(c, 27, 0, out);
    addEyeballThrust(c, 28, 1, out);
}

}  // namespace fdp::facegen::detail
