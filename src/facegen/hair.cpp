#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fdp::facegen::detail {

namespace {

using glm::vec2;
using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

float smoothstep(float e0, float e1, float x)
{
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// The hair line's height (cm over the eye line, before the face height factor) by ray azimuth |theta|: the
// forehead's middle (11.1), the temple corners (11.2/11.3, whose azimuth is filled in), a short sideburn in
// front of the ear, a clear arc over the ear, and the nape.
struct EdgeKey {
    float theta;
    float height;
};

float edgeHeight(float theta, float cornerTheta)
{
    const std::array<EdgeKey, 10> keys{{{0.0f, 6.8f},
                                        {cornerTheta, 5.6f},
                                        {cornerTheta + 0.25f, 4.5f},
                                        {1.08f, 1.4f},
                                        {1.2f, 3.2f},
                                        {1.45f, 3.9f},
                                        {1.72f, 3.4f},
                                        {1.98f, 0.6f},
                                        {2.35f, -3.0f},
                                        {kPi, -4.6f}}};
    const float t = std::abs(theta);
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
        if (t <= keys[k + 1].theta)
            return keys[k].height +
                   (keys[k + 1].height - keys[k].height) * smoothstep(keys[k].theta, keys[k + 1].theta, t);
    return keys.back().height;
}

// The hair cap's shape over the skin, by ray column theta (azimuth) and polar angle from the ray origin.
class HairCap {
public:
    explicit HairCap(const SkinShape& shape)
        : m_shape(shape), m_a(shape.anatomy()), m_c(m_a.rayOrigin), m_eyeY(m_a.leftEye.y)
    {
        const vec3 corner{4.6f * m_a.faceWidth, m_eyeY + 5.6f * m_a.faceHeight, 5.0f};  // as 11.3 is placed
        m_cornerTheta = std::atan2(corner.x - m_c.x, corner.z - m_c.z);
    }

    const vec3& rayOrigin() const { return m_c; }

    // The polar angle of the hair line in column theta.
    float edgePhi(float theta) const
    {
        const float y = m_eyeY + m_a.faceHeight * edgeHeight(theta, m_cornerTheta);
        float lo = 0.05f, hi = 2.6f;
        for (int i = 0; i < 36; ++i) {
            const float mid = 0.5f * (lo + hi);
            if (skinAt(theta, mid).y > y)
                lo = mid;
            else
                hi = mid;
        }
        return 0.5f * (lo + hi);
    }

    // The cap's point in column theta, a fraction w of the way from the crown (0) to the hair line (1, at polar
    // angle phiEdge).
    vec3 hairAt(float theta, float w, float phiEdge) const
    {
        const float phi = w * phiEdge;
        const vec3 d = rayDir(theta, phi);
        return m_c + (m_shape.castRay(m_c, d) + thickness(w, phiEdge, theta)) * d;
    }

private:
    static vec3 rayDir(float theta, float phi)
    {
        return vec3(std::sin(phi) * std::sin(theta), std::cos(phi), std::sin(phi) * std::cos(theta));
    }
    vec3 skinAt(float theta, float phi) const
    {
        return m_c + m_shape.castRay(m_c, rayDir(theta, phi)) * rayDir(theta, phi);
    }
    // Thickness over the skin along the ray: full a centimetre or so in from the edge, a little under the skin
    // a hair above it at the edge itself (a cap cut into the skin would show the skin mesh's steps); fuller over
    // the crown.
    static float thickness(float w, float phiEdge, float theta)
    {
        const float fromEdge = (1.0f - w) * phiEdge * 9.0f;  // about cm
        const float crown = 0.18f * (1.0f - smoothstep(0.3f, 1.0f, w)) * (0.6f + 0.4f * std::cos(theta));
        return 0.08f + (0.45f + crown) * smoothstep(0.0f, 1.1f, fromEdge);
    }

    const SkinShape& m_shape;
    const Anatomy& m_a;
    const vec3 m_c;
    const float m_eyeY;
    float m_cornerTheta = 0.0f;
};

// The cap as a polar grid: a pole at the crown, rows out to the hair line, columns all around.
FaceSurface capSurface(const HairCap& cap, std::size_t vertexBudget, bool texCoords)
{
    const double n = double(std::max<std::size_t>(vertexBudget, 80));
    const int rows = std::max(6, int(std::lround(std::sqrt(n / 2.4))));
    const int halfColumns = std::max(6, int(std::lround(n / rows / 2.0)));
    std::vector<float> theta;
    for (int k = -halfColumns + 1; k <= halfColumns; ++k)
        theta.push_back(kPi * float(k) / float(halfColumns));
    const std::size_t nu = theta.size();
    std::vector<float> phiEdge(nu);
    for (std::size_t i = 0; i < nu; ++i)
        phiEdge[i] = i + 1 < nu ? cap.edgePhi(theta[i]) : cap.edgePhi(kPi);
    // Rows closer together near the edge, where the cap turns down to the skin.
    const auto rowW = [&](int j) {
        const float t = float(j) / float(rows);
        return t + 0.12f * std::sin(kPi * t);
    };

    FaceSurface s;
    s.name = "Hair";
    s.diffuseColor = {0.13f, 0.09f, 0.07f};
    s.closed = false;
    s.positions.push_back(cap.hairAt(0.0f, 0.0f, phiEdge[0]));
    for (int j = 1; j <= rows; ++j)
        for (std::size_t i = 0; i < nu; ++i)
            s.positions.push_back(cap.hairAt(theta[i], rowW(j), phiEdge[i]));
    const auto index = [&](std::size_t i, int j) {
        return std::uint32_t(j == 0 ? 0 : 1 + std::size_t(j - 1) * nu + i % nu);
    };
    for (std::size_t i = 0; i < nu; ++i)
        s.faces.push_back({0, index(i, 1), index(i + 1, 1)});
    for (int j = 1; j < rows; ++j)
        for (std::size_t i = 0; i < nu; ++i)
            s.faces.push_back({index(i, j), index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
    if (texCoords) {
        // Planar from above: a hair texture painted on a square covers the cap.
        for (const vec3& p : s.positions)
            s.texCoords.push_back({0.5f + p.x / 20.0f, 0.5f - (p.z + 1.0f) / 24.0f});
    }
    return s;
}

// 11.5: on the cap straight above the top of the skull (11.4, found as the skin landmarks find it).
vec3 hairOverSkullTop(const HairCap& cap, const SkinShape& shape)
{
    vec3 top = shape.point(0.0f, 0.0f);
    for (float th : {0.0f, kPi})
        for (int i = 0; i <= 600; ++i) {
            const vec3 p = shape.point(th, 0.6f * float(i) / float(600));
            if (p.y > top.y)
                top = p;
        }
    const float topTheta = top.z >= cap.rayOrigin().z ? 0.0f : kPi;
    const float edge = cap.edgePhi(topTheta);
    float lo = 0.0f, hi = 0.5f;
    const auto zAt = [&](float w) { return cap.hairAt(topTheta, w, edge).z; };
    const bool rising = zAt(hi) > zAt(lo);
    for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (lo + hi);
        if ((zAt(mid) < top.z) == rising)
            lo = mid;
        else
            hi = mid;
    }
    vec3 over = cap.hairAt(topTheta, 0.5f * (lo + hi), edge);
    over.x = 0.0f;
    over.z = top.z;
    return over;
}

}  // namespace

FaceSurface buildHair(const SkinShape& shape, std::size_t vertexBudget, bool texCoords,
                      std::vector<RawLandmark>& landmarks)
{
    const HairCap cap(shape);
    FaceSurface s = capSurface(cap, vertexBudget, texCoords);
    landmarks.push_back({"11.5", hairOverSkullTop(cap, shape), kHair});
    return s;
}

}  // namespace fdp::facegen::detail
