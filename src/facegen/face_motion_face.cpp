// Brows (31-38), cheeks (39-42), nose (61-64) and ears (65-68): the brows share the skin along them, the cheeks and
// the nose move the skin round each point by a compact ellipsoidal falloff (the cheeks leaving the lids to the
// eyelid FAPs), the ears move rigidly with the skin round their roots.

#include "face_motion_parts.h"

namespace fdp::facegen::detail {

namespace {

bool isEar(SkinPart part) { return part == SkinPart::LeftEar || part == SkinPart::RightEar; }

// How much of a falloff near an eye survives: none on the lids, all beyond the eye's surroundings.
float awayFromEyes(const MotionContext& c, const glm::vec3& p, float inner, float outer)
{
    float w = 1.0f;
    for (int eye : {0, 1})
        w *= smoothstep(inner * c.a.eyeRadius, outer * c.a.eyeRadius, glm::distance(p, c.eyeCentre(eye)));
    return w;
}

struct Falloff {
    int fap;
    glm::vec3 radii;  // cm
    enum Keep { Anywhere, OffLids } keep = Anywhere;
};

float falloffWeight(const MotionContext& c, const Falloff& f, const glm::vec3& centre, std::uint32_t v,
                    const glm::vec3& p)
{
    if (isEar(c.part(v)))
        return 0.0f;
    const float w = bump(glm::length((p - centre) / f.radii));
    if (w <= 0.0f)
        return 0.0f;
    switch (f.keep) {
        case Falloff::Anywhere: return w;
        case Falloff::OffLids: return w * awayFromEyes(c, p, 1.25f, 2.0f);
    }
    return w;
}

void addFalloff(const MotionContext& c, const Falloff& f, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(f.fap);
    const Landmark* l = c.model.landmark(std::string(info.point));
    if (!l)
        return;
    const glm::vec3 centre = c.point(l->id);
    const float w0 = ownWeight(falloffWeight(c, f, centre, std::uint32_t(l->vertex), centre));
    const glm::vec3 d = c.amount(info) * info.direction / w0;
    TargetDraft t{f.fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) { return falloffWeight(c, f, centre, v, p) * d; });
    out.push_back(std::move(t));
}

// A brow FAP's weight: along the brow, the inner, middle and outer FAPs of a side share the skin between their
// points (each rises from 0 at its neighbour's point to 1 at its own), the two inner ones share the glabella, so
// raising a whole brow lifts it evenly instead of piling the falloffs up; up the forehead it fades over 4 cm, down
// towards the eye it fades out on the upper lid, whose opening and lower lid stay.
struct Brow {
    float side = 1.0f;               // +1 the left brow (+x), -1 the right
    glm::vec3 inner, middle, outer;  // 4.1, 4.3, 4.5 or 4.2, 4.4, 4.6
};

float browWeight(const MotionContext& c, const Brow& b, int index, std::uint32_t v, const glm::vec3& p)
{
    if (isEar(c.part(v)))
        return 0.0f;
    const float side = b.side;
    const glm::vec3& inner = b.inner;
    const glm::vec3& middle = b.middle;
    const glm::vec3& outer = b.outer;
    const glm::vec3& own = index == 0 ? inner : (index == 1 ? middle : outer);
    const float x = side * p.x;
    const float x1 = side * inner.x, x3 = side * middle.x, x5 = side * outer.x;
    float along = 0.0f;
    if (index == 0)
        along = x < x1 ? smoothstep(-x1, x1, x) : 1.0f - smoothstep(x1, x3, x);
    else if (index == 1)
        along = x < x3 ? smoothstep(x1, x3, x) : 1.0f - smoothstep(x3, x5, x);
    else
        along = x < x5 ? smoothstep(x3, x5, x) : 1.0f - smoothstep(x5, x5 + 2.5f, x);
    if (along <= 0.0f)
        return 0.0f;
    const float eyeY = c.eyeCentre(0).y;
    const float up = p.y < own.y ? smoothstep(eyeY + 0.2f * c.a.eyeRadius, own.y, p.y)
                                 : 1.0f - smoothstep(own.y + 0.5f, own.y + 4.5f, p.y);
    const float front = smoothstep(own.z - 5.0f, own.z - 3.0f, p.z);
    return along * up * front;
}

void addBrowFap(const MotionContext& c, int fap, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    // 31-36 raise inner, middle, outer, left before right; 37 and 38 squeeze the whole brow.
    const float side = fap % 2 == 1 ? 1.0f : -1.0f;
    const int index = fap <= 36 ? (fap - 31) / 2 : 0;
    const bool left = side > 0.0f;
    const Brow brow{side, c.point(left ? "4.1" : "4.2"), c.point(left ? "4.3" : "4.4"), c.point(left ? "4.5" : "4.6")};
    const glm::vec3 d = c.amount(info) * info.direction;
    TargetDraft t{fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
        if (fap <= 36)
            return browWeight(c, brow, index, v, p) * d;
        float w = 0.0f;
        for (int i = 0; i < 3; ++i)
            w += browWeight(c, brow, i, v, p);
        return w * d;
    });
    out.push_back(std::move(t));
}

// An ear and the skin within a few centimetres of it, so its buried root stays buried.
void addEarFap(const MotionContext& c, int fap, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const SkinPart ear = fap == 65 || fap == 67 ? SkinPart::LeftEar : SkinPart::RightEar;
    glm::vec3 lo(1e9f), hi(-1e9f);
    const std::vector<glm::vec3>& skin = c.head[kSkin];
    for (std::uint32_t v = 0; v < skin.size(); ++v)
        if (c.part(v) == ear) {
            lo = glm::min(lo, skin[v]);
            hi = glm::max(hi, skin[v]);
        }
    if (lo.x > hi.x)
        return;
    const glm::vec3 centre = 0.5f * (lo + hi);
    const glm::vec3 radii = 0.5f * (hi - lo) + glm::vec3(2.5f);
    const glm::vec3 d = c.amount(info) * info.direction;
    TargetDraft t{fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) {
        const SkinPart part = c.part(v);
        if (part == ear)
            return d;
        if (isEar(part))
            return glm::vec3(0.0f);
        const float r = glm::length((p - centre) / radii);
        return (1.0f - smoothstep(0.55f, 1.0f, r)) * d;
    });
    out.push_back(std::move(t));
}

}  // namespace

void addFaceMotion(const MotionContext& c, std::vector<TargetDraft>& out)
{
    for (int fap = 31; fap <= 38; ++fap)
        addBrowFap(c, fap, out);
    for (int fap = 39; fap <= 42; ++fap)
        addFalloff(c, {fap, {3.0f, 3.0f, 3.0f}, Falloff::OffLids}, out);
    addFalloff(c, {61, {1.1f, 1.2f, 1.4f}}, out);
    addFalloff(c, {62, {1.1f, 1.2f, 1.4f}}, out);
    addFalloff(c, {63, {1.4f, 1.6f, 1.6f}}, out);
    addFalloff(c, {64, {1.4f, 1.6f, 1.6f}}, out);
    for (int fap = 65; fap <= 68; ++fap)
        addEarFap(c, fap, out);
}

}  // namespace fdp::facegen::detail
