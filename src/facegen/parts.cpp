#include "parts.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace fdp::facegen::detail {

namespace {

using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

float gauss(float x, float sigma) { return std::exp(-(x * x) / (sigma * sigma)); }

// Six times the signed volume enclosed by a closed surface; positive when its faces wind outward.
double signedVolume6(const FaceSurface& s)
{
    double v = 0.0;
    for (const std::vector<std::uint32_t>& f : s.faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            v += double(glm::dot(s.positions[f[0]], glm::cross(s.positions[f[k]], s.positions[f[k + 1]])));
    return v;
}

void windOutward(FaceSurface& s)
{
    if (signedVolume6(s) < 0.0)
        for (std::vector<std::uint32_t>& f : s.faces)
            std::reverse(f.begin(), f.end());
}

// A closed surface of `rings` rings of `columns` vertices between two poles: vertex 0 is the pole at polar
// angle 0, then the rings, then the other pole. `at(polar, azimuth)` gives the position.
FaceSurface polarSurface(int rings, int columns, const std::function<vec3(float, float)>& at)
{
    FaceSurface s;
    s.positions.push_back(at(0.0f, 0.0f));
    for (int k = 1; k <= rings; ++k)
        for (int i = 0; i < columns; ++i)
            s.positions.push_back(at(kPi * float(k) / float(rings + 1), 2.0f * kPi * float(i) / float(columns)));
    s.positions.push_back(at(kPi, 0.0f));
    const auto ring = [&](int k, int i) { return std::uint32_t(1 + (k - 1) * columns + (i % columns)); };
    const std::uint32_t last = std::uint32_t(s.positions.size() - 1);
    for (int i = 0; i < columns; ++i)
        s.faces.push_back({0, ring(1, i), ring(1, i + 1)});
    for (int k = 1; k < rings; ++k)
        for (int i = 0; i < columns; ++i)
            s.faces.push_back({ring(k, i), ring(k + 1, i), ring(k + 1, i + 1), ring(k, i + 1)});
    for (int i = 0; i < columns; ++i)
        s.faces.push_back({last, ring(rings, i + 1), ring(rings, i)});
    s.closed = true;
    windOutward(s);
    return s;
}

// Rings and columns (twice as many) for about `budget` vertices.
std::pair<int, int> polarResolution(std::size_t budget, int minRings)
{
    const int rings = std::max(minRings, int(std::lround(std::sqrt(double(budget) / 2.0))));
    const int columns = std::max(8, int(std::lround(double(budget) / rings)) & ~1);
    return {rings, columns};
}

// One dental arch. The labial (outer) face follows x = ax sin(psi), z = z0 + bz cos(psi). The lower incisors sit
// just behind the upper ones and reach a little above their edge (overbite), as in a closed bite.
class ToothArch {
public:
    static constexpr float kPsiMax = 1.75f;

    ToothArch(const Anatomy& a, bool upper)
        : m_upper(upper), m_z0(a.incisorZ - 3.6f), m_bz((upper ? a.incisorZ : a.incisorZ - 0.68f) - m_z0),
          m_ax(a.archHalfWidth / std::sin(kPsiMax)), m_edgeY(upper ? a.occlusalY : a.occlusalY + 0.18f)
    {
        measureArc();
    }

    // The cross-section: a rounded rectangle (a superellipse) in the plane of the outward arch normal n and y,
    // from the labial face (n offset 0) inward by the tooth's thickness, and from the biting edge toward the gum
    // by its height. tau 0 is the middle of the labial face, -1/4 the biting edge, +1/4 the gum side.
    vec3 at(float psi, float tau) const
    {
        const auto [tooth, f] = toothAt(psi);
        const float molar = std::clamp((float(tooth) - 2.0f) / 4.0f, 0.0f, 1.0f);
        const float thick = 0.68f + 0.35f * molar;
        const float height = (m_upper ? 1.05f : 0.95f) - 0.25f * molar;
        const float bump = std::sin(kPi * f);                     // 0 between teeth, 1 mid-tooth
        const float notch = 0.12f * std::pow(1.0f - bump, 3.0f);  // the biting edge dips between teeth
        const vec3 labial{m_ax * std::sin(psi), 0.0f, m_z0 + m_bz * std::cos(psi)};
        const vec3 n = glm::normalize(vec3(std::sin(psi) * m_bz, 0.0f, std::cos(psi) * m_ax));
        const float t = 2.0f * kPi * tau;
        const auto squircle = [](float c) { return std::copysign(std::sqrt(std::abs(c)), c); };
        const float half = 0.5f * (thick + 0.1f * bump);  // each crown bulges a little
        const float dn = -0.5f * thick + half * squircle(std::cos(t));
        const float dv = notch + (0.5f * (height - notch)) * (1.0f + squircle(std::sin(t)));
        const float y = m_upper ? m_edgeY + dv : m_edgeY - dv;
        return labial + dn * n + vec3(0.0f, y, 0.0f);
    }

private:
    // Tooth boundaries by arc length from the midline: incisors, canine, premolars, molars.
    static constexpr float kWidths[] = {0.85f, 0.68f, 0.78f, 0.7f, 0.68f, 1.0f, 0.95f};
    static constexpr int kSteps = 512;

    void measureArc()
    {
        m_arcAt.assign(kSteps + 1, 0.0f);
        for (int i = 1; i <= kSteps; ++i) {
            const float p0 = kPsiMax * float(i - 1) / kSteps;
            const float p1 = kPsiMax * float(i) / kSteps;
            m_arcAt[std::size_t(i)] = m_arcAt[std::size_t(i - 1)] + std::hypot(m_ax * (std::sin(p1) - std::sin(p0)),
                                                                               m_bz * (std::cos(p1) - std::cos(p0)));
        }
        float widthSum = 0.0f;
        for (float w : kWidths)
            widthSum += w;
        m_stretch = m_arcAt.back() / widthSum;
    }

    // Which tooth (0 = central incisor) and where in it (0..1) the arch parameter psi falls.
    std::pair<int, float> toothAt(float psi) const
    {
        const float x = std::min(std::abs(psi) / kPsiMax, 1.0f) * kSteps;
        const std::size_t i = std::min(std::size_t(x), std::size_t(kSteps - 1));
        float arc = m_arcAt[i] + (m_arcAt[i + 1] - m_arcAt[i]) * (x - float(i));
        int k = 0;
        while (k < 6 && arc > kWidths[k] * m_stretch) {
            arc -= kWidths[k] * m_stretch;
            ++k;
        }
        return std::pair<int, float>(k, std::clamp(arc / (kWidths[k] * m_stretch), 0.0f, 1.0f));
    }

    const bool m_upper;
    const float m_z0;
    const float m_bz;
    const float m_ax;
    const float m_edgeY;
    std::vector<float> m_arcAt;
    float m_stretch = 1.0f;
};

// The arch as a closed tube: `along` cross-sections of `ring` vertices from one end (psi = -kPsiMax) to the
// other, capped at both ends.
FaceSurface archSurface(const ToothArch& arch, int ring, int along)
{
    FaceSurface s;
    for (int i = 0; i < along; ++i) {
        const float psi = ToothArch::kPsiMax * (2.0f * float(i) / float(along - 1) - 1.0f);
        for (int k = 0; k < ring; ++k)
            s.positions.push_back(arch.at(psi, float(k) / float(ring)));
    }
    const auto v = [&](int i, int k) { return std::uint32_t(i * ring + (k % ring)); };
    for (int i = 0; i + 1 < along; ++i)
        for (int k = 0; k < ring; ++k)
            s.faces.push_back({v(i, k), v(i + 1, k), v(i + 1, k + 1), v(i, k + 1)});
    std::vector<std::uint32_t> capA, capB;
    for (int k = 0; k < ring; ++k) {
        capA.push_back(v(0, k));
        capB.push_back(v(along - 1, ring - 1 - k));
    }
    s.faces.push_back(capA);
    s.faces.push_back(capB);
    s.closed = true;
    windOutward(s);
    return s;
}

}  // namespace

FaceSurface buildEye(const Anatomy& a, bool left, std::size_t vertexBudget, bool texCoords,
                     std::vector<RawLandmark>& landmarks)
{
    const vec3 c = left ? a.leftEye : vec3(-a.leftEye.x, a.leftEye.y, a.leftEye.z);
    const float r = a.eyeRadius;
    // Polar angle from the gaze (+z); the cornea bulges over the front 35 degrees.
    const auto at = [&](float polar, float azimuth) {
        const float cornea = polar < 0.62f ? 0.07f * std::pow(1.0f - (polar / 0.62f) * (polar / 0.62f), 2.0f) : 0.0f;
        const float rr = r + cornea;
        return c + rr * vec3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    };
    const auto [rings, columns] = polarResolution(vertexBudget, 6);
    FaceSurface s = polarSurface(rings, columns, at);
    s.name = left ? "LeftEye" : "RightEye";
    s.diffuseColor = {0.94f, 0.94f, 0.92f};
    if (texCoords) {
        // Planar along the gaze: an iris texture centred on (0.5, 0.5) lands on the cornea.
        for (const vec3& p : s.positions)
            s.texCoords.push_back({0.5f + 0.5f * (p.x - c.x) / r, 0.5f + 0.5f * (p.y - c.y) / r});
    }
    landmarks.push_back({left ? "3.5" : "3.6", at(0.0f, 0.0f), left ? kLeftEye : kRightEye});
    return s;
}

FaceSurface buildTeeth(const Anatomy& a, bool upper, std::size_t vertexBudget, bool texCoords,
                       std::vector<RawLandmark>& landmarks)
{
    const ToothArch arch(a, upper);
    // A multiple of 4 around, so that tau = -1/4 and +1/4 (the landmarks) fall on vertices.
    const int ring = 4 * std::clamp(int(std::lround(std::sqrt(double(vertexBudget) / 6.0) / 4.0)), 2, 10);
    int along = std::max(15, int(vertexBudget / std::size_t(ring)));
    along |= 1;  // odd: a sample on the midline
    FaceSurface s = archSurface(arch, ring, along);
    s.name = upper ? "UpperTeeth" : "LowerTeeth";
    s.diffuseColor = {0.95f, 0.93f, 0.85f};
    if (texCoords) {
        // Planar from the front, like a dental texture.
        for (const vec3& p : s.positions)
            s.texCoords.push_back({0.5f + p.x / (4.0f * a.archHalfWidth), (p.y - a.occlusalY) / 2.4f + 0.5f});
    }
    const int surface = upper ? kUpperTeeth : kLowerTeeth;
    landmarks.push_back({upper ? "9.8" : "9.9", arch.at(0.0f, 0.25f), surface});
    landmarks.push_back({upper ? "9.10" : "9.11", arch.at(0.0f, -0.25f), surface});
    return s;
}

FaceSurface buildTongue(const Anatomy& a, std::size_t vertexBudget, bool texCoords, std::vector<RawLandmark>& landmarks)
{
    // A flattened, forward-tapering ellipsoid lying on the floor of the mouth; its tip (the front pole) rests
    // behind the lower incisors at about the height where the teeth meet.
    const float halfLength = 2.7f;
    const float zc = a.incisorZ - 1.25f - halfLength;
    const float width = 1.35f * (0.6f + 0.4f * a.faceWidth);
    const float yc = a.occlusalY - 0.7f;
    const auto at = [&](float polar, float azimuth) {
        const float z = std::cos(polar);
        const float x = std::sin(polar) * std::cos(azimuth);
        const float y = std::sin(polar) * std::sin(azimuth);
        const float lift = 0.4f * std::max(z, 0.0f) * std::max(z, 0.0f);
        const float top = y > 0.0f ? 0.45f : 0.8f;
        const float groove = y > 0.0f ? 0.08f * y * gauss(x * width, 0.35f) : 0.0f;
        return vec3(width * x, yc + lift + top * y - groove, zc + halfLength * z);
    };
    const auto [rings, columns] = polarResolution(vertexBudget, 6);
    FaceSurface s = polarSurface(rings, columns, at);
    s.name = "Tongue";
    s.diffuseColor = {0.78f, 0.38f, 0.38f};
    if (texCoords) {
        for (const vec3& p : s.positions)
            s.texCoords.push_back({0.5f + 0.5f * p.x / width, (p.z - (zc - halfLength)) / (2.0f * halfLength)});
    }
    landmarks.push_back({"6.1", at(0.0f, 0.0f), kTongue});
    landmarks.push_back({"6.2", at(0.5f * kPi, 0.5f * kPi), kTongue});
    landmarks.push_back({"6.3", at(0.5f * kPi, 0.0f), kTongue});
    landmarks.push_back({"6.4", at(0.5f * kPi, kPi), kTongue});
    return s;
}

}  // namespace fdp::facegen::detail
