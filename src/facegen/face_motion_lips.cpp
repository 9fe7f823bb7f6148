// The lips: each inner and outer contour FAP moves its point with a falloff along its own lip only (the skin's
// parts say which side of the mouth cut a vertex is on), the corners stretch and rise on both lips alike, and
// push_t_lip / push_b_lip thrust a whole lip forward.

#include "face_motion_parts.h"

namespace fdp::facegen::detail {

namespace {

enum class Contour { Inner, Outer, Whole };

struct LipFap {
    int fap;
    bool upper;
    Contour contour;
};

// 2.2-2.9 and 8.1-8.8 less the corners, and the two pushes.
constexpr LipFap kLipFaps[] = {
    {4, true, Contour::Inner},   {5, false, Contour::Inner},  {8, true, Contour::Inner},   {9, true, Contour::Inner},
    {10, false, Contour::Inner}, {11, false, Contour::Inner}, {51, true, Contour::Outer},  {52, false, Contour::Outer},
    {55, true, Contour::Outer},  {56, true, Contour::Outer},  {57, false, Contour::Outer}, {58, false, Contour::Outer},
    {16, false, Contour::Whole}, {17, true, Contour::Whole},
};

// Up the lip from the mouth line (u = 0) past its border (u = 1): the inner contour moves the lip's edge most,
// the outer one its border, a push the whole lip; all fade out on the skin beyond the border.
float acrossLip(Contour contour, float u)
{
    u = std::max(u, 0.0f);
    switch (contour) {
        case Contour::Inner:
            return u <= 1.0f ? 1.0f - 0.6f * smoothstep(0.0f, 1.0f, u) : 0.4f * (1.0f - smoothstep(1.0f, 2.2f, u));
        case Contour::Outer:
            return u <= 1.0f ? 0.6f + 0.4f * smoothstep(0.0f, 1.0f, u) : 1.0f - smoothstep(1.0f, 2.5f, u);
        case Contour::Whole: return u <= 1.0f ? 1.0f : 1.0f - smoothstep(1.0f, 2.2f, u);
    }
    return 0.0f;
}

// The lip's height (cm) at s = x / corner x: the vermilion narrows to the corners.
float lipHeight(const MotionContext& c, bool upper, float s)
{
    const float q = std::max(1.0f - s * s, 0.0f);
    const float h = upper ? c.upperLipHeight * std::pow(q, 0.55f) : c.lowerLipHeight * std::sqrt(q);
    return std::max(h, 0.15f);
}

float frontOfMouth(const MotionContext& c, const glm::vec3& p)
{
    return smoothstep(c.mouthZ - 4.0f, c.mouthZ - 2.5f, p.z);
}

// Where a contour FAP's point is: along the lip (s0 = x / corner x) and how the lip's height there compares with
// lipHeight (an outer contour point is on its lip's border, whatever shape the mouth has).
struct LipPoint {
    float s0 = 0.0f;
    float heightScale = 1.0f;
};

// A contour FAP's weight at a skin vertex, before normalising to 1 at the FAP's point.
float lipWeight(const MotionContext& c, const LipFap& f, const LipPoint& at, std::uint32_t v, const glm::vec3& p)
{
    const float s0 = at.s0;
    if (c.part(v) != (f.upper ? SkinPart::Upper : SkinPart::Lower))
        return 0.0f;
    const float s = p.x / c.cornerX;
    const float inner = c.innerX / c.cornerX;
    // Along the lip: around the point, gone by the inner corners (a point in the middle reaches 3/4 of the way).
    const float reach = std::abs(s0) < 0.2f ? 0.75f * inner : inner - std::abs(s0);
    const float along = 1.0f - smoothstep(0.0f, 1.0f, std::abs(s - s0) / std::max(reach, 0.05f));
    if (along <= 0.0f)
        return 0.0f;
    const float height = f.upper ? p.y - c.mouthLineY(p.x) : c.mouthLineY(p.x) - p.y;
    return along * acrossLip(f.contour, height / (at.heightScale * lipHeight(c, f.upper, s))) * frontOfMouth(c, p);
}

void addContourFap(const MotionContext& c, const LipFap& f, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(f.fap);
    const Landmark* l = c.model.landmark(std::string(info.point));
    if (!l)
        return;
    const glm::vec3 p0 = c.point(l->id);
    LipPoint at;
    at.s0 = p0.x / c.cornerX;
    if (f.contour == Contour::Outer) {
        const float height = f.upper ? p0.y - c.mouthLineY(p0.x) : c.mouthLineY(p0.x) - p0.y;
        at.heightScale = std::clamp(height / lipHeight(c, f.upper, at.s0), 0.3f, 3.0f);
    }
    const float w0 = ownWeight(lipWeight(c, f, at, std::uint32_t(l->vertex), p0));
    const glm::vec3 d = c.amount(info) * info.direction / w0;
    TargetDraft t{f.fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) { return lipWeight(c, f, at, v, p) * d; });
    out.push_back(std::move(t));
}

// A corner FAP (stretch or raise, inner or outer corner): both lips alike round the corner, out into the cheek.
void addCornerFap(const MotionContext& c, int fap, std::vector<TargetDraft>& out)
{
    const motion::FapInfo& info = *motion::findFap(fap);
    const Landmark* l = c.model.landmark(std::string(info.point));
    if (!l)
        return;
    const glm::vec3 at = c.point(l->id);
    const float side = at.x >= 0.0f ? 1.0f : -1.0f;
    const float sc = std::abs(at.x) / c.cornerX;
    const auto weight = [&](std::uint32_t v, const glm::vec3& p) {
        const SkinPart part = c.part(v);
        if (part == SkinPart::LeftEar || part == SkinPart::RightEar)
            return 0.0f;
        const float s = side * p.x / c.cornerX;
        const float along = s <= sc ? smoothstep(0.05f, sc, s) : 1.0f - smoothstep(sc, sc + 1.1f, s);
        const float off = std::abs(p.y - c.mouthLineY(p.x));
        return along * (1.0f - smoothstep(0.0f, 2.0f, off)) * frontOfMouth(c, p);
    };
    const float w0 = ownWeight(weight(std::uint32_t(l->vertex), at));
    const glm::vec3 d = c.amount(info) * info.direction / w0;
    TargetDraft t{fap, {}};
    t.add(c, kSkin, [&](std::uint32_t v, const glm::vec3& p) { return weight(v, p) * d; });
    out.push_back(std::move(t));
}

}  // namespace

void addLipMotion(const MotionContext& c, std::vector<TargetDraft>& out)
{
    for (const LipFap& f : kLipFaps)
        addContourFap(c, f, out);
    for (int fap : {6, 7, 12, 13, 53, 54, 59, 60})
        addCornerFap(c, fap, out);
}

}  // namespace fdp::facegen::detail
