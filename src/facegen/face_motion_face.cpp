// Brows (31-38), cheeks (39-42), nose (61-64) and ears (65-68): the skin round each point by a compact
// ellipsoidal falloff; the brows and cheeks leave the lids to the eyelid FAPs, the ears move rigidly with the skin
// round their roots.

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
    enum Keep { Anywhere, OffLids, AboveLids } keep = Anywhere;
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
        case Falloff::AboveLids: {
            // The upper lid rises a little with the brow; the opening and the lower lid stay.
            const float eyeY = c.eyeCentre(0).y;
            return w * smoothstep(eyeY + 0.2f * c.a.eyeRadius, eyeY + 1.8f * c.a.eyeRadius, p.y);
        }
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
    const float w0 = std::max(falloffWeight(c, f, centre, std::uint32_t(l->vertex), centre), 1e-3f);
    const glm::vec3 d = c.amount(info) * info.direction / w0;
    TargetDraft t{f.fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) { return falloffWeight(c, f, centre, v, p) * d; });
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
    const glm::vec3 brow{1.9f, 3.5f, 2.5f};
    for (int fap = 31; fap <= 38; ++fap)
        addFalloff(c, {fap, brow, Falloff::AboveLids}, out);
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
