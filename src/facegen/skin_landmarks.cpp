#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace fdp::facegen::detail {

namespace {

using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

// Finds parameter t in [lo, hi] where g(t) = target, g monotonic there.
float bisect(const std::function<float(float)>& g, float target, float lo, float hi)
{
    const bool rising = g(hi) > g(lo);
    for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (lo + hi);
        if ((g(mid) < target) == rising)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5f * (lo + hi);
}

class Locator {
public:
    explicit Locator(const SkinShape& s) : m_s(s) {}

    vec3 at(float theta, float phi, int lipSide = 0) const { return m_s.point(theta, phi, lipSide); }

    // Samples the midline profile (theta 0) between two polar angles.
    std::vector<std::pair<float, vec3>> profile(float theta, float phi0, float phi1, int n = 1500) const
    {
        std::vector<std::pair<float, vec3>> out;
        for (int i = 0; i <= n; ++i) {
            const float phi = phi0 + (phi1 - phi0) * float(i) / float(n);
            out.emplace_back(phi, at(theta, phi));
        }
        return out;
    }

    // The skin point at height y on the ray column theta, looking for it within phi0 -+ span.
    vec3 atHeight(float theta, float y, float phi0, float span = 0.4f) const
    {
        const float phi = bisect([&](float p) { return at(theta, p).y; }, y, phi0 - span, phi0 + span);
        return at(theta, phi);
    }

    // The skin point whose (x, y) is `target`, on the sheet of the surface facing the ray from the origin to
    // `hint` (Newton's method on the design parameters).
    vec3 atXY(float x, float y, const vec3& hint) const { return solve(0, 1, {x, y}, hint); }
    vec3 atYZ(float y, float z, const vec3& hint) const { return solve(1, 2, {y, z}, hint); }
    vec3 atXZ(float x, float z, const vec3& hint) const { return solve(0, 2, {x, z}, hint); }

private:
    vec3 solve(int c0, int c1, glm::vec2 target, const vec3& hint) const
    {
        const vec3 d = glm::normalize(hint - m_s.anatomy().rayOrigin);
        float theta = std::atan2(d.x, d.z);
        float phi = std::acos(std::clamp(d.y, -1.0f, 1.0f));
        const float h = 1e-3f;
        for (int i = 0; i < 30; ++i) {
            const vec3 p = at(theta, phi);
            const vec3 pt = (at(theta + h, phi) - at(theta - h, phi)) / (2.0f * h);
            const vec3 pp = (at(theta, phi + h) - at(theta, phi - h)) / (2.0f * h);
            const float r0 = target[0] - p[c0];
            const float r1 = target[1] - p[c1];
            const float det = pt[c0] * pp[c1] - pp[c0] * pt[c1];
            if (std::abs(det) < 1e-9f)
                break;
            const float dt = (r0 * pp[c1] - pp[c0] * r1) / det;
            const float dp = (pt[c0] * r1 - r0 * pt[c1]) / det;
            const float limit = 0.1f;
            theta += std::clamp(dt, -limit, limit);
            phi += std::clamp(dp, -limit, limit);
            if (std::abs(dt) < 1e-6f && std::abs(dp) < 1e-6f)
                break;
        }
        return at(theta, phi);
    }

    const SkinShape& m_s;
};

// Places the skin's landmarks region by region. `out` keeps the order the regions are placed in (the vertex
// matching takes the points in that order), so keep it.
class SkinLandmarkPlacer {
public:
    SkinLandmarkPlacer(const SkinShape& s, std::vector<RawLandmark>& out)
        : m_s(s), m_loc(s), m_a(s.anatomy()), m_out(out), m_pm(s.mouthPhi()), m_eye(s.eyeCenter(0)), m_c(m_a.rayOrigin),
          m_eyePhi(std::acos(glm::normalize(vec3(0.0f, m_eye.y, m_eye.z) - m_c).y)),
          m_pupil(m_eye + vec3(0.0f, 0.0f, m_a.eyeRadius))
    {}

    void addLips();
    void addChin();
    void addJawAngles();
    void addNose();
    void addEyelids();
    void addBrows();
    void addCheeks();
    void addHairLineAndSkull();
    void addSpineTop();

private:
    void add(const char* id, const vec3& p, int lipSide = 0) { m_out.push_back({id, p, kSkin, lipSide}); }
    vec3 border(float sParam, bool upper) const
    {
        return m_loc.at(sParam * m_s.cornerTheta(), m_s.lipBorderPhi(sParam, upper));
    }
    void addVermilionBorder();
    void addMouthCut();
    vec3 nostrilWing(float y, float phi0) const;

    const SkinShape& m_s;
    const Locator m_loc;
    const Anatomy& m_a;
    std::vector<RawLandmark>& m_out;
    const float m_pm;
    const vec3 m_eye;
    const vec3 m_c;
    const float m_eyePhi;
    const vec3 m_pupil;
    // Placed by one region, used by a later one.
    vec3 m_p82{0.0f}, m_p83{0.0f}, m_p912{0.0f}, m_p915{0.0f};
};

// The outer contour is the vermilion border, the inner one the mouth cut (each lip its own copy).
void SkinLandmarkPlacer::addLips()
{
    addVermilionBorder();
    addMouthCut();
}

void SkinLandmarkPlacer::addVermilionBorder()
{
    const vec3 p81 = border(0.0f, true);
    m_p82 = border(0.0f, false);
    m_p83 = m_loc.at(m_s.cornerTheta(), m_pm);
    const vec3 p84 = m_loc.at(-m_s.cornerTheta(), m_pm);
    add("8.1", p81);
    add("8.2", m_p82);
    add("8.3", m_p83);
    add("8.4", p84);
    const auto borderAtX = [&](float x, bool upper) {
        const float sx = bisect([&](float t) { return border(t, upper).x; }, x, -1.0f, 1.0f);
        return border(sx, upper);
    };
    add("8.5", borderAtX(0.5f * (m_p83.x + p81.x), true));
    add("8.6", borderAtX(0.5f * (p84.x + p81.x), true));
    add("8.7", borderAtX(0.5f * (m_p83.x + m_p82.x), false));
    add("8.8", borderAtX(0.5f * (p84.x + m_p82.x), false));
    // Cupid's bow: the highest points of the upper border on either side of the middle.
    for (float side : {1.0f, -1.0f}) {
        float best = 0.3f;
        for (float t = 0.1f; t <= 0.7f; t += 0.002f)
            if (border(side * t, true).y > border(side * best, true).y)
                best = t;
        add(side > 0 ? "8.10" : "8.9", border(side * best, true));
    }
}

void SkinLandmarkPlacer::addMouthCut()
{
    const vec3 p22 = m_loc.at(0.0f, m_pm, 1);
    const vec3 p23 = m_loc.at(0.0f, m_pm, -1);
    const vec3 p24 = m_loc.at(m_s.innerTheta(), m_pm);
    const vec3 p25 = m_loc.at(-m_s.innerTheta(), m_pm);
    add("2.2", p22, 1);
    add("2.3", p23, -1);
    add("2.4", p24);
    add("2.5", p25);
    const auto cutAtX = [&](float x, int lipSide) {
        const float th =
            bisect([&](float t) { return m_loc.at(t, m_pm, lipSide).x; }, x, -m_s.innerTheta(), m_s.innerTheta());
        return m_loc.at(th, m_pm, lipSide);
    };
    add("2.6", cutAtX(0.5f * (p22.x + p24.x), 1), 1);
    add("2.7", cutAtX(0.5f * (p22.x + p25.x), 1), 1);
    add("2.8", cutAtX(0.5f * (p23.x + p24.x), -1), -1);
    add("2.9", cutAtX(0.5f * (p23.x + p25.x), -1), -1);
}

// On the midline below the lower lip: the chin boss is the most protruding point (forward and a little down, so
// a receding chin has one too); further down, where the profile stops descending, the bottom of the chin (seen
// from the front, the lowest point of the face's outline).
void SkinLandmarkPlacer::addChin()
{
    const float start = m_s.lipBorderPhi(0.0f, false) + 1.0f / glm::length(m_p82 - m_c);
    const auto prof = m_loc.profile(0.0f, start, m_a.neckPhi - 0.05f);
    const vec3 forward{0.0f, -0.34f, 0.94f};
    std::size_t lowest = 0;
    while (lowest + 1 < prof.size() && prof[lowest + 1].second.y < prof[lowest].second.y)
        ++lowest;
    std::size_t boss = 0;
    for (std::size_t i = 0; i < lowest; ++i)
        if (glm::dot(prof[i].second, forward) > glm::dot(prof[boss].second, forward))
            boss = i;
    const vec3 p210 = prof[boss].second;
    const vec3 p21 = prof[lowest].second;
    add("2.10", p210);
    add("2.1", p21);
    // Chin corners: between the lower lip's side midpoints and the lip corners, halfway down the chin.
    const float cx = 0.5f * (0.5f * (m_p83.x + m_p82.x) + m_p83.x);
    const float cy = 0.5f * (p210.y + p21.y);
    // On the chin's front. A narrower chin has no front at (cx, cy): the skin point there is on its underside,
    // 4 cm further back (variants 1, 3, 7, 8). Then the front point at cx level with the bottom of the chin's
    // depth is taken.
    const auto front = [&](float x) {
        const vec3 p = m_loc.atXY(x, cy, {x, cy, p210.z});
        return p.z >= p21.z - 0.1f * (p210.z - p21.z) ? p : m_loc.atXZ(x, p21.z, {x, cy, p21.z});
    };
    add("2.11", front(cx));
    add("2.12", front(-cx));
}

// The gonion, on the sides below the ears.
void SkinLandmarkPlacer::addJawAngles()
{
    for (float side : {1.0f, -1.0f}) {
        const vec3 guess{side * 5.0f * m_a.jawWidth * m_a.faceWidth, m_a.mouthY - 1.6f * m_a.faceHeight, 0.0f};
        add(side > 0 ? "2.13" : "2.14", m_loc.atYZ(guess.y, guess.z, guess));
    }
}

// The tip is the most forward point of the midline between the eyes and the mouth; going down from it the
// profile turns back under the nose, and where it turns down again (the lip) is 9.15.
void SkinLandmarkPlacer::addNose()
{
    const auto prof = m_loc.profile(0.0f, m_eyePhi, m_pm);
    std::size_t tip = 0;
    for (std::size_t i = 1; i < prof.size(); ++i)
        if (prof[i].second.z > prof[tip].second.z)
            tip = i;
    const vec3 p93 = prof[tip].second;
    // The deepest point between the tip and the upper lip's border.
    std::size_t sub = tip;
    const float lipPhi = m_s.lipBorderPhi(0.0f, true);
    for (std::size_t i = tip; i < prof.size() && prof[i].first < lipPhi; ++i)
        if (prof[i].second.z < prof[sub].second.z)
            sub = i;
    m_p915 = prof[sub].second;
    add("9.3", p93);
    add("9.15", m_p915);
    const vec3 p97 = m_loc.atXY(0.55f * m_a.faceWidth, m_eye.y + 0.3f, {0.55f, m_eye.y + 0.3f, m_eye.z + 2.0f});
    const vec3 p96 = m_loc.atXY(-p97.x, p97.y, {-p97.x, p97.y, p97.z});
    add("9.6", p96);
    add("9.7", p97);
    m_p912 = m_loc.atHeight(0.0f, 0.5f * (p97.y + p93.y), 0.5f * (m_eyePhi + m_pm));
    add("9.12", m_p912);
    add("9.13", m_loc.atXY(0.75f * m_a.faceWidth, m_p912.y, m_p912));
    add("9.14", m_loc.atXY(-0.75f * m_a.faceWidth, m_p912.y, m_p912));
    // The nostril wings: on the horizontal section through them, the first outward bulge from the middle.
    const float y = p93.y - 0.9f * m_a.noseLength * m_a.faceHeight;
    const float phi0 = std::acos(glm::normalize(vec3(0.0f, y, p93.z - 1.5f) - m_c).y);
    const vec3 wing = nostrilWing(y, phi0);
    add("9.1", wing);
    add("9.2", m_loc.atXY(-wing.x, wing.y, {-wing.x, wing.y, wing.z}));
    // The bottom edges of the nose, where the wings meet the lip.
    const vec3 base{wing.x - 0.3f, wing.y - 0.55f * m_a.faceHeight, wing.z};
    add("9.5", m_loc.atXY(base.x, base.y, base));
    add("9.4", m_loc.atXY(-base.x, base.y, {-base.x, base.y, base.z}));
}

// The wing's outer face on the section at height y: past the side of the tip's bulb (steep, then flat again),
// where the section's outline runs most nearly straight back.
vec3 SkinLandmarkPlacer::nostrilWing(float y, float phi0) const
{
    vec3 best = m_loc.atHeight(0.0f, y, phi0);
    float steepest = 0.0f;
    int phase = 0;  // 0: on the bulb's front, 1: on its side, 2: past it
    vec3 previous = best;
    for (float t = 0.004f; t < 0.35f; t += 0.004f) {
        const vec3 p = m_loc.atHeight(t, y, phi0);
        const vec3 d = p - previous;
        const float steep = -d.z / (std::abs(d.x) + 1e-6f);
        if ((phase == 0 && steep > 1.5f) || (phase == 1 && steep < 1.0f))
            ++phase;
        if (phase == 2 && steep > steepest) {
            steepest = steep;
            best = p;
        }
        previous = p;
    }
    return best;
}

// Eyelids and eye corners, from each eyeball's centre (eye-local angles, see SkinShape::eyePoint).
void SkinLandmarkPlacer::addEyelids()
{
    const SkinShape::Fissure& f = m_s.fissure();
    const float m = m_s.marginOffset();
    for (int e = 0; e < 2; ++e) {
        const bool left = e == 0;
        const vec3 outer = m_s.eyePoint(e, f.alpha0 + f.halfWidth + m, f.tilt);
        const vec3 inner = m_s.eyePoint(e, f.alpha0 - f.halfWidth - m, -f.tilt);
        const float midX = 0.5f * (outer.x + inner.x);
        const auto onLid = [&](bool upper, float extra) {
            const auto lid = [&](float al) {
                const float beta = upper ? m_s.upperLidBeta(al) + m + extra : m_s.lowerLidBeta(al) - m - extra;
                return m_s.eyePoint(e, al, beta);
            };
            const float al = bisect([&](float t) { return lid(t).x; }, midX, f.alpha0 - 0.8f * f.halfWidth,
                                    f.alpha0 + 0.8f * f.halfWidth);
            return lid(al);
        };
        add(left ? "3.7" : "3.12", outer);
        add(left ? "3.11" : "3.8", inner);
        // Each lid point takes a vertex of its own lid (above or below the eyeball's centre).
        const float centreY = m_s.eyeCenter(e).y;
        add(left ? "3.1" : "3.2", onLid(true, 0.0f));
        m_out.back().minY = centreY;
        add(left ? "3.3" : "3.4", onLid(false, 0.0f));
        m_out.back().maxY = centreY;
        add(left ? "3.13" : "3.14", onLid(true, 0.3f));
        m_out.back().minY = centreY;
        add(left ? "3.9" : "3.10", onLid(false, 0.28f));
        m_out.back().maxY = centreY;
    }
}

// Inner end, top and outer end of the brow ridge over each eye.
void SkinLandmarkPlacer::addBrows()
{
    for (float side : {1.0f, -1.0f}) {
        const float ex = std::abs(m_eye.x);
        const float fh = m_a.faceHeight;
        const vec3 innerEnd{side * (ex - 1.3f), m_eye.y + 1.85f * fh, m_eye.z + 2.0f};
        const vec3 top{side * (ex + 0.25f), m_eye.y + 2.45f * fh, m_eye.z + 2.0f};
        const vec3 outerEnd{side * (ex + 2.1f), m_eye.y + 1.95f * fh, m_eye.z + 0.5f};
        add(side > 0 ? "4.1" : "4.2", m_loc.atXY(innerEnd.x, innerEnd.y, innerEnd));
        add(side > 0 ? "4.3" : "4.4", m_loc.atXY(top.x, top.y, top));
        add(side > 0 ? "4.5" : "4.6", m_loc.atXY(outerEnd.x, outerEnd.y, outerEnd));
    }
}

// The centre at lip-corner height, the cheek bone between pupil and outer eye corner.
void SkinLandmarkPlacer::addCheeks()
{
    const SkinShape::Fissure& f = m_s.fissure();
    for (float side : {1.0f, -1.0f}) {
        const vec3 centre{side * (std::abs(m_p83.x) + 1.5f * m_a.faceWidth), m_p83.y, m_p83.z - 1.0f};
        add(side > 0 ? "5.1" : "5.2", m_loc.atXY(centre.x, centre.y, centre));
        const vec3 outerCorner = m_s.eyePoint(side > 0 ? 0 : 1, f.alpha0 + f.halfWidth, f.tilt);
        const vec3 bone{side * 0.5f * (std::abs(m_pupil.x) + std::abs(outerCorner.x)), 0.5f * (m_p915.y + m_p912.y),
                        m_eye.z + 0.5f};
        add(side > 0 ? "5.3" : "5.4", m_loc.atXY(bone.x, bone.y, bone));
    }
}

// The hair line (on a bald head: where a typical one would run) and the skull.
void SkinLandmarkPlacer::addHairLineAndSkull()
{
    const float fh = m_a.faceHeight;
    add("11.1", m_loc.atHeight(0.0f, m_eye.y + 6.8f * fh, 0.6f));
    for (float side : {1.0f, -1.0f}) {
        const vec3 corner{side * 4.6f * m_a.faceWidth, m_eye.y + 5.6f * fh, 5.0f};
        add(side > 0 ? "11.3" : "11.2", m_loc.atXY(corner.x, corner.y, corner));
    }
    vec3 top = m_loc.at(0.0f, 0.0f);
    for (float theta : {0.0f, kPi})
        for (const auto& [phi, p] : m_loc.profile(theta, 0.0f, 0.6f, 600))
            if (p.y > top.y)
                top = p;
    add("11.4", top);
    add("11.6", m_loc.atHeight(kPi, m_pupil.y, 1.5f, 0.6f));
}

// 7.1, the top of the spine, lies inside the neck; a .fdp point needs a vertex, so it takes the skin straight
// behind it: the back of the neck on the midline, at the spine top's height.
void SkinLandmarkPlacer::addSpineTop() { add("7.1", m_loc.atHeight(kPi, m_a.spineTop.y, 2.2f, 0.5f)); }

}  // namespace

void addSkinLandmarks(const SkinShape& s, std::vector<RawLandmark>& out)
{
    SkinLandmarkPlacer placer(s, out);
    placer.addLips();
    placer.addChin();
    placer.addJawAngles();
    placer.addNose();
    placer.addEyelids();
    placer.addBrows();
    placer.addCheeks();
    placer.addHairLineAndSkull();
    placer.addSpineTop();
}

}  // namespace fdp::facegen::detail
