#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace fdp::facegen::detail {

namespace {

using glm::vec3;

float smoothstep(float e0, float e1, float x)
{
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Polynomial smooth minimum: a union whose seam is rounded over about k.
float smin(float a, float b, float k)
{
    const float h = std::max(k - std::abs(a - b), 0.0f) / k;
    return std::min(a, b) - h * h * k * 0.25f;
}

// The usual first-order estimate of the distance to an ellipsoid; good enough for sphere tracing.
float ellipsoid(const vec3& p, const vec3& c, const vec3& r)
{
    const vec3 q = (p - c) / r;
    const float k0 = glm::length(q);
    const float k1 = glm::length(q / r);
    if (k1 < 1e-9f)
        return -std::min({r.x, r.y, r.z});
    return k0 * (k0 - 1.0f) / k1;
}

// A capsule whose radius goes from r1 at a to r2 at b (exact distance).
float roundCone(const vec3& p, const vec3& a, const vec3& b, float r1, float r2)
{
    const vec3 ba = b - a;
    const float l2 = glm::dot(ba, ba);
    const float rr = r1 - r2;
    const float a2 = l2 - rr * rr;
    const float il2 = 1.0f / l2;
    const vec3 pa = p - a;
    const float y = glm::dot(pa, ba);
    const float z = y - l2;
    const vec3 xv = pa * l2 - ba * y;
    const float x2 = glm::dot(xv, xv);
    const float y2 = y * y * l2;
    const float z2 = z * z * l2;
    const float k = (rr > 0.0f ? 1.0f : -1.0f) * rr * rr * x2;
    if ((z > 0.0f ? 1.0f : -1.0f) * a2 * z2 > k)
        return std::sqrt(x2 + z2) * il2 - r2;
    if ((y > 0.0f ? 1.0f : -1.0f) * a2 * y2 < k)
        return std::sqrt(x2 + y2) * il2 - r1;
    return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

float gauss(float x, float sigma) { return std::exp(-(x * x) / (sigma * sigma)); }

// The vermilion heights (cm, at the middle of the mouth) of the upper and lower lip.
constexpr float kUpperLipHeight = 0.85f;
constexpr float kLowerLipHeight = 1.0f;
constexpr float kInnerCorner = 0.88f;  // inner lip corners as a fraction of the outer ones
// Inside the eye opening the skin sinks this far (cm) under the eyeball; the lid margin is a band this wide
// (eye-local radians) on either side of the opening's outline.
constexpr float kFissureDepth = 0.2f;
constexpr float kLidMargin = 0.1f;
constexpr float kMoundScale = 1.2f;  // the base surface keeps this far (over the eyeball radius) from its centre

}  // namespace

SkinShape::SkinShape(const Anatomy& anatomy) : m_a(anatomy)
{
    // The mouth row: the ray row through the lip line at the midline...
    auto solvePhiForY = [this](float theta, float y, float lo, float hi) {
        for (int i = 0; i < 40; ++i) {
            const float mid = 0.5f * (lo + hi);
            if (rawBasePoint(theta, mid).y > y)
                lo = mid;
            else
                hi = mid;
        }
        return 0.5f * (lo + hi);
    };
    m_mouthPhi = solvePhiForY(0.0f, m_a.mouthY, 1.7f, 2.6f);
    const vec3 mid = rawBasePoint(0.0f, m_mouthPhi);
    m_mouthRadius = glm::length(mid - m_a.rayOrigin);

    // ...bent so that it stays at the lip line's height out to the corners and beyond: the lip line is
    // horizontal in the neutral face, while a row of rays from one point would curve.
    m_warpTheta = 2.2f * std::atan2(m_a.mouthCornerX, mid.z - m_a.rayOrigin.z);
    for (std::size_t i = 0; i < m_warp.size(); ++i) {
        const float theta = m_warpTheta * float(i) / float(m_warp.size() - 1);
        const float phi = solvePhiForY(theta, m_a.mouthY, m_mouthPhi - 0.4f, m_mouthPhi + 0.4f);
        m_warp[i] = (phi - m_mouthPhi) * (1.0f - smoothstep(0.55f, 1.0f, theta / m_warpTheta));
    }

    float lo = 0.0f;
    float hi = m_warpTheta;
    for (int i = 0; i < 40; ++i) {
        const float t = 0.5f * (lo + hi);
        const vec3 p = m_a.rayOrigin + castRay(m_a.rayOrigin, rayDir(t, m_mouthPhi)) * rayDir(t, m_mouthPhi);
        if (p.x < m_a.mouthCornerX)
            lo = t;
        else
            hi = t;
    }
    m_cornerTheta = 0.5f * (lo + hi);
    m_innerTheta = kInnerCorner * m_cornerTheta;

    // Eye opening, eye-local radians: corners at alpha0 -+ halfWidth (inner, outer), lids tangent to the iris.
    m_fissure = {0.3f, 1.0f, 0.06f, 0.50f, 0.47f};
    // Where the lid margin (see lidRadius) is halfway up from the eyeball: the middle of the lid's visible rim.
    const float target = (kFissureDepth + 0.5f * m_a.lidThickness) / (m_a.lidThickness + kFissureDepth);
    float a0 = -kLidMargin;
    float a1 = kLidMargin;
    for (int i = 0; i < 40; ++i) {
        const float am = 0.5f * (a0 + a1);
        if (smoothstep(-kLidMargin, kLidMargin, am) < target)
            a0 = am;
        else
            a1 = am;
    }
    m_marginOffset = 0.5f * (a0 + a1);
}

float SkinShape::field(const vec3& p) const
{
    const vec3 q = m_a.toCanonical(p);
    const float jw = m_a.jawWidth;
    const float nl = m_a.noseLength;
    const float es = m_a.eyeSpacing;
    const float mw = m_a.mouthWidth;

    float d = ellipsoid(q, {0.0f, 2.6f, -0.8f}, {7.6f, 8.9f, 9.5f});                                 // cranium
    d = smin(d, ellipsoid(q, {0.0f, -3.0f, 2.2f}, {6.1f, 8.0f, 6.6f}), 3.0f);                        // face
    d = smin(d, ellipsoid(q, {0.0f, -7.7f, 1.6f}, {5.3f * jw, 3.6f, 7.0f}), 2.0f);                   // jaw
    d = smin(d, ellipsoid(q, {0.0f, -10.1f, 7.2f}, {2.4f * (0.6f + 0.4f * jw), 1.8f, 2.3f}), 1.2f);  // chin

    {
        // Neck: a vertical capsule reaching far below the cut.
        vec3 n = q - vec3(0.0f, 0.0f, -2.0f);
        n.y -= std::clamp(n.y, -60.0f, -7.0f);
        d = smin(d, glm::length(n) - 4.9f, 2.2f);
    }
    for (float s : {-1.0f, 1.0f}) {
        d = smin(d, ellipsoid(q, {s * 4.7f, -1.6f, 5.2f}, {2.0f, 1.4f, 2.4f}), 2.5f);        // cheek bone
        d = smin(d, ellipsoid(q, {s * 3.7f, -5.3f, 5.3f}, {2.1f, 2.3f, 2.6f}), 2.0f);        // cheek
        d = smin(d, ellipsoid(q, {s * 2.9f * es, 2.55f, 7.2f}, {2.7f, 1.0f, 1.75f}), 1.5f);  // brow ridge
    }
    d = smin(d, ellipsoid(q, {0.0f, 1.6f, 8.2f}, {1.6f, 1.4f, 1.2f}), 1.0f);        // glabella
    d = smin(d, ellipsoid(q, {0.0f, -7.0f, 6.0f}, {3.3f * mw, 3.3f, 3.4f}), 2.0f);  // muzzle

    const vec3 tip{0.0f, 0.5f - 3.8f * nl, 8.8f + 1.75f * nl};
    float nose = roundCone(q, {0.0f, 0.6f, 8.75f}, tip, 0.5f, 0.95f);
    nose = smin(nose, ellipsoid(q, tip, {1.05f, 0.95f, 1.0f}), 0.5f);
    for (float s : {-1.0f, 1.0f})
        nose = smin(nose, ellipsoid(q, tip + vec3(s * 1.2f, -0.9f, -1.6f), {0.7f, 0.68f, 0.95f}), 0.6f);  // ala
    nose = smin(nose, ellipsoid(q, tip + vec3(0.0f, -0.8f, -1.2f), {0.9f, 0.55f, 1.2f}), 0.5f);           // base
    d = smin(d, nose, 1.1f);

    // A mound that keeps each eyeball under the skin; applyEye shapes the lids on top of it.
    for (float s : {-1.0f, 1.0f}) {
        const vec3 e = m_a.toCanonical({s * m_a.leftEye.x, m_a.leftEye.y, m_a.leftEye.z});
        d = smin(d, glm::length(q - e) - kMoundScale * m_a.eyeRadius, 0.4f);
    }
    return d;
}

namespace {

// Illinois false position between a (inside, fa < 0) and b (outside, fb > 0).
template <typename F>
float refineCrossing(const F& f, float a, float fa, float b, float fb)
{
    int side = 0;
    for (int i = 0; i < 24 && std::abs(b - a) > 1e-5f; ++i) {
        const float c = (a * fb - b * fa) / (fb - fa);
        const float fc = f(c);
        if (fc < 0.0f) {
            a = c;
            fa = fc;
            if (side == -1)
                fb *= 0.5f;
            side = -1;
        } else {
            b = c;
            fb = fc;
            if (side == 1)
                fa *= 0.5f;
            side = 1;
        }
    }
    return (a * fb - b * fa) / (fb - fa);
}

}  // namespace

float SkinShape::castRay(const vec3& origin, const vec3& dir) const
{
    // Sphere-trace inward from far outside, so the crossing found is the outermost one.
    const auto f = [&](float t) { return field(origin + t * dir); };
    float t = 45.0f;
    float ft = f(t);
    while (t > 0.0f) {
        const float tn = std::max(t - std::max(0.6f * ft, 0.03f), 0.0f);
        const float fn = f(tn);
        if (fn < 0.0f)
            return refineCrossing(f, tn, fn, t, ft);
        t = tn;
        ft = fn;
    }
    return 0.0f;
}

float SkinShape::castRayFromInside(const vec3& origin, const vec3& dir) const
{
    const auto f = [&](float t) { return field(origin + t * dir); };
    float t = 0.0f;
    float ft = f(t);
    while (t < 45.0f) {
        const float tn = t + std::max(0.6f * -ft, 0.02f);
        const float fn = f(tn);
        if (fn >= 0.0f)
            return refineCrossing(f, t, ft, tn, fn);
        t = tn;
        ft = fn;
    }
    return t;
}

vec3 SkinShape::rayDir(float theta, float phi) const
{
    const float p = phi + warp(theta) * gauss(phi - m_mouthPhi, 0.35f);
    const float sp = std::sin(p);
    return {sp * std::sin(theta), std::cos(p), sp * std::cos(theta)};
}

vec3 SkinShape::rawBasePoint(float theta, float phi) const
{
    const float sp = std::sin(phi);
    const vec3 dir{sp * std::sin(theta), std::cos(phi), sp * std::cos(theta)};
    return m_a.rayOrigin + castRay(m_a.rayOrigin, dir) * dir;
}

float SkinShape::warp(float theta) const
{
    const float t = std::abs(theta) / m_warpTheta;
    if (m_warpTheta <= 0.0f || t >= 1.0f)
        return 0.0f;
    const float x = t * float(m_warp.size() - 1);
    const std::size_t i = std::min(std::size_t(x), m_warp.size() - 2);
    const float f = x - float(i);
    return m_warp[i] * (1.0f - f) + m_warp[i + 1] * f;
}

float SkinShape::lipBorderPhi(float s, bool upper) const
{
    const float as = std::min(std::abs(s), 1.0f);
    float h;
    if (upper) {
        // Cupid's bow: high points at about a third of the way to the corners, a dip in the middle.
        h = kUpperLipHeight * std::pow(1.0f - as * as, 0.55f) *
            (1.0f + 0.16f * gauss(as - 0.32f, 0.15f) - 0.07f * gauss(as, 0.09f));
    } else {
        h = kLowerLipHeight * std::pow(1.0f - as * as, 0.5f);
    }
    h *= m_a.faceHeight;
    return m_mouthPhi + (upper ? -h : h) / m_mouthRadius;
}

float SkinShape::lipOffset(float theta, float phi) const
{
    const float s = theta / m_cornerTheta;
    const float as = std::abs(s);
    const float v = (phi - m_mouthPhi) * m_mouthRadius;  // cm below the lip line
    if (as > 1.8f || std::abs(v) > 5.0f)
        return 0.0f;

    const float envelope = as < 1.0f ? std::pow(1.0f - as * as, 0.45f) : 0.0f;
    // The lips roll inward where they meet; the crease runs a little past the corners.
    const float grooveEnvelope = as < 1.0f ? 1.0f - 0.4f * std::pow(as, 6.0f) : 0.6f * gauss(as - 1.0f, 0.12f);
    float offset = -0.25f * grooveEnvelope * gauss(v, 0.12f);

    if (v <= 0.0f) {
        const float h = std::max(m_mouthPhi - lipBorderPhi(s, true), 0.02f / m_mouthRadius) * m_mouthRadius;
        const float u = -v / h;
        const float lip = 0.5f * gauss(u - 0.5f, 0.45f) + 0.1f * gauss(u - 1.0f, 0.12f);
        offset += envelope * lip * (1.0f - gauss(u, 0.25f));
    } else {
        const float h = std::max(lipBorderPhi(s, false) - m_mouthPhi, 0.02f / m_mouthRadius) * m_mouthRadius;
        const float u = v / h;
        const float lip = 0.45f * gauss(u - 0.48f, 0.45f) + 0.04f * gauss(u - 1.0f, 0.1f);
        offset += envelope * lip * (1.0f - gauss(u, 0.25f));
        // The mentolabial sulcus, the hollow between lower lip and chin.
        const float sulcusEnvelope = as < 1.3f ? std::pow(1.0f - (as / 1.3f) * (as / 1.3f), 0.7f) : 0.0f;
        offset -= 0.3f * sulcusEnvelope * gauss(v - 1.8f * kLowerLipHeight, 0.6f);
    }
    return offset;
}

float SkinShape::lipGapShift(float theta, float phi, int lipSide) const
{
    const float s = theta / m_innerTheta;
    if (std::abs(s) >= 1.0f || m_a.lipGap <= 0.0f)
        return 0.0f;
    const float v = (phi - m_mouthPhi) * m_mouthRadius;
    int side = v < 0.0f ? 1 : (v > 0.0f ? -1 : lipSide);
    if (side == 0)
        return 0.0f;
    // Half the gap on each lip, fading out over a few millimetres so dense grids do not fold.
    return float(side) * 0.5f * m_a.lipGap * (1.0f - s * s) * gauss(v, 0.3f);
}

vec3 SkinShape::point(float theta, float phi, int lipSide) const
{
    const vec3 dir = rayDir(theta, phi);
    const float r = castRay(m_a.rayOrigin, dir) + lipOffset(theta, phi);
    vec3 p = m_a.rayOrigin + r * dir;
    p.y += lipGapShift(theta, phi, lipSide);
    if (m_a.mouthDip > 0.0f) {
        // Both lips move together, so the cut and the gap stay as they are; gentle enough never to fold the rows.
        const float s = theta / m_innerTheta;
        const float v = (phi - m_mouthPhi) * m_mouthRadius;
        if (std::abs(s) < 1.0f)
            p.y -= m_a.mouthDip * (1.0f - s * s) * (1.0f - s * s) * gauss(v, 0.6f);
    }
    p = applyEye(0, p);
    return applyEye(1, p);
}

vec3 SkinShape::eyeCenter(int eye) const
{
    return eye == 0 ? m_a.leftEye : vec3(-m_a.leftEye.x, m_a.leftEye.y, m_a.leftEye.z);
}

vec3 SkinShape::eyePoint(int eye, float alpha, float beta) const
{
    const float side = eye == 0 ? 1.0f : -1.0f;
    const vec3 u{side * std::cos(beta) * std::sin(alpha), std::sin(beta), std::cos(beta) * std::cos(alpha)};
    const vec3 e = eyeCenter(eye);
    return applyEye(eye, e + castRayFromInside(e, u) * u);
}

float SkinShape::upperLidBeta(float alpha) const
{
    const Fissure& f = m_fissure;
    const float t = std::clamp((alpha - f.alpha0) / f.halfWidth, -1.0f, 1.0f);
    return f.tilt * t + f.upper * std::pow(1.0f - t * t, 0.75f);
}

float SkinShape::lowerLidBeta(float alpha) const
{
    const Fissure& f = m_fissure;
    const float t = std::clamp((alpha - f.alpha0) / f.halfWidth, -1.0f, 1.0f);
    return f.tilt * t - f.lower * std::pow(1.0f - t * t, 0.85f);
}

float SkinShape::lidRadius(float alpha, float beta) const
{
    const Fissure& f = m_fissure;
    const float up = upperLidBeta(alpha);
    const float lo = lowerLidBeta(alpha);
    const float a = std::max({beta - up, lo - beta, std::abs(alpha - f.alpha0) - f.halfWidth});
    float rho =
        m_a.eyeRadius - kFissureDepth + (m_a.lidThickness + kFissureDepth) * smoothstep(-kLidMargin, kLidMargin, a);
    const float t = std::clamp((alpha - f.alpha0) / f.halfWidth, -1.0f, 1.0f);
    rho -= 0.1f * (1.0f - t * t) * gauss(beta - up - 0.42f, 0.1f);   // upper lid crease
    rho += 0.04f * (1.0f - t * t) * gauss(lo - beta - 0.15f, 0.1f);  // lower lid edge
    return rho;
}

vec3 SkinShape::applyEye(int eye, const vec3& p) const
{
    const vec3 e = eyeCenter(eye);
    const vec3 d = p - e;
    const float dist = glm::length(d);
    const float r = m_a.eyeRadius;
    constexpr float kInner = 1.45f;  // within kInner * r the skin lies on the lids
    constexpr float kOuter = 2.4f;   // beyond kOuter * r it is the base surface
    if (dist < 1e-6f || dist > kOuter * r)
        return p;
    const vec3 u = d / dist;
    const float w = (1.0f - smoothstep(kInner * r, kOuter * r, dist)) * smoothstep(-0.2f, 0.2f, u.z);
    if (w <= 0.0f)
        return p;
    const float side = eye == 0 ? 1.0f : -1.0f;
    const float alpha = std::atan2(side * u.x, u.z);
    const float beta = std::asin(std::clamp(u.y, -1.0f, 1.0f));
    return e + ((1.0f - w) * dist + w * lidRadius(alpha, beta)) * u;
}

}  // namespace fdp::facegen::detail
