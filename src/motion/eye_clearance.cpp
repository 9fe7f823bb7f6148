#include "eye_clearance.h"

#include "assist/linear_algebra.h"
#include "assist/point_tree.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace fdp::motion::detail {
namespace {

// Of the neutral distance above the eye a vertex keeps, at least this fraction of the eye's mean radius.
constexpr float kMargin = 0.04f;
// Vertices further above the eye at rest than this fraction of its radius are not near it: only their own
// clearance up to this much is kept (a brow far above the eye is never pushed by the cornea's bulge).
constexpr float kNear = 0.35f;
// Vertices inside the eye at rest (skin sunk round the eyeball into the socket, which the eyeball hides) by more
// than the depth of its facets and this fraction of its radius are left as they move.
constexpr float kHidden = 0.005f;

// How far from the nearest moved skin vertex an accessory's vertex (a lash) takes its correction, in eye radii.
constexpr float kReach = 0.5f;

// Moller and Trumbore: the distance along the ray from `o` in direction `u` to triangle `t`, if it hits.
std::optional<float> rayHit(const glm::vec3& o, const glm::vec3& u, const std::array<glm::vec3, 3>& t)
{
    const glm::vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const glm::vec3 p = glm::cross(u, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-20f)
        return std::nullopt;
    const float inv = 1.0f / det;
    const glm::vec3 s = o - t[0];
    const float a = glm::dot(s, p) * inv;
    if (a < -1e-5f || a > 1.0f + 1e-5f)
        return std::nullopt;
    const glm::vec3 q = glm::cross(s, e1);
    const float b = glm::dot(u, q) * inv;
    if (b < -1e-5f || a + b > 1.0f + 1e-5f)
        return std::nullopt;
    const float d = glm::dot(e2, q) * inv;
    return d > 0.0f ? std::optional<float>(d) : std::nullopt;
}

glm::vec3 centroid(const std::vector<glm::vec3>& positions)
{
    glm::dvec3 sum(0.0);
    for (const glm::vec3& p : positions)
        sum += glm::dvec3(p);
    return positions.empty() ? glm::vec3(0.0f) : glm::vec3(sum / double(positions.size()));
}

struct Eye {
    std::size_t surface = 0;
    EyeShape neutral, posed;
};

std::vector<Eye> eyesOf(const MorphTarget& target, const FaceParts& face)
{
    std::vector<Eye> eyes;
    const ModelGeometry& model = *face.model;
    for (std::size_t s = 0; s < model.size(); ++s) {
        if (face.parts[s] != Part::Eye || model[s].positions.empty())
            continue;
        std::vector<glm::vec3> positions(model[s].positions.begin(), model[s].positions.end());
        const glm::vec3 centre = eyeCentre(positions);
        Eye eye{s, EyeShape(face, s, positions, centre), {}};
        for (const SurfaceDisplacement& d : target.surfaces)
            if (d.surface == int(s))
                for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i)
                    if (d.vertices[i] < positions.size())
                        positions[d.vertices[i]] += d.offsets[i];
        eye.posed = EyeShape(face, s, positions, centre);
        if (!eye.neutral.empty())
            eyes.push_back(std::move(eye));
    }
    return eyes;
}

// The new offset of a skin vertex at neutral `p` moved by `offset`, kept outside `eye`; `offset` itself where it
// already is.
glm::vec3 keptOutside(const Eye& eye, const glm::vec3& p, const glm::vec3& offset)
{
    const glm::vec3 c = eye.neutral.centre();
    const float scale = eye.neutral.meanRadius();
    const glm::vec3 posed = p + offset;
    const float d = glm::length(posed - c), d0 = glm::length(p - c);
    if (d >= eye.posed.maxRadius() + kNear * scale || d <= 0.0f || d0 <= 0.0f)
        return offset;
    const std::optional<EyeShape::Hit> r0 = eye.neutral.outermost((p - c) / d0);
    const glm::vec3 u = (posed - c) / d;
    const std::optional<EyeShape::Hit> r = eye.posed.outermost(u);
    if (!r0 || !r || d0 - r0->radius < -(r0->facetDepth + kHidden * scale))
        return offset;
    // The nearest the vertex may come to the eye's surface: as near as at rest, up to the margin. The lid carried
    // over at a constant distance from the centre passes a triangulated eye's corners and flat middles alternately:
    // no change within that depth, so a face cloned onto itself keeps its motion.
    const float rest = d0 - r0->radius;
    const float allowed = std::clamp(rest, 0.0f, kMargin * scale) - std::max(r0->facetDepth, r->facetDepth);
    if (d - r->radius >= allowed)
        return offset;
    // Pushed out to the clearance it had at rest, at least the margin.
    return c + (r->radius + std::clamp(rest, kMargin * scale, kNear * scale)) * u - p;
}

// The moved skin vertices of one morph target at rest and what keeping them outside the eyes added to their offsets.
struct Moved {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> corrections;
};

// The accessories that move with the skin (eyelashes, brows: surfaces of no part, mapped onto the source's skin)
// take the correction of the nearest moved skin vertex within `reach` of the eye's radius, so lashes rooted on a
// pushed lid stay on it. Returns the number of vertices changed.
int carryToAccessories(MorphTarget& target, const FaceParts& face, const Moved& skin, float eyeRadius)
{
    if (std::all_of(skin.corrections.begin(), skin.corrections.end(),
                    [](const glm::vec3& c) { return c == glm::vec3(0.0f); }))
        return 0;
    const assist::PointTree tree(skin.positions);
    int changed = 0;
    for (SurfaceDisplacement& d : target.surfaces) {
        const std::size_t s = std::size_t(d.surface);
        if (d.surface < 0 || s >= face.parts.size() || face.parts[s] != Part::Other)
            continue;
        const auto& positions = (*face.model)[s].positions;
        for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i) {
            if (d.vertices[i] >= positions.size())
                continue;
            const assist::PointTree::Hit hit = tree.nearest(positions[d.vertices[i]]);
            if (!hit.found() || hit.distance > kReach * eyeRadius)
                continue;
            const glm::vec3 correction = skin.corrections[std::size_t(hit.index)];
            if (correction != glm::vec3(0.0f)) {
                d.offsets[i] += correction;
                ++changed;
            }
        }
    }
    return changed;
}

}  // namespace

glm::vec3 eyeCentre(const std::vector<glm::vec3>& positions)
{
    const glm::vec3 mean = centroid(positions);
    std::vector<double> normal(16, 0.0), rhs(4, 0.0), x;
    for (const glm::vec3& p : positions) {
        const glm::dvec3 q(p - mean);
        const double row[4] = {2.0 * q.x, 2.0 * q.y, 2.0 * q.z, 1.0};
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c)
                normal[std::size_t(r * 4 + c)] += row[r] * row[c];
            rhs[std::size_t(r)] += row[r] * glm::dot(q, q);
        }
    }
    if (positions.size() < 4 || !assist::solveLinear(normal, rhs, 4, x))
        return mean;
    const glm::vec3 c = mean + glm::vec3(float(x[0]), float(x[1]), float(x[2]));
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) ? c : mean;
}

bool keepsLidsOutsideEyes(int fap) { return (fap >= 19 && fap <= 22) || fap == 25 || fap == 26; }

EyeShape::EyeShape(const FaceParts& face, std::size_t s, const std::vector<glm::vec3>& positions,
                   const glm::vec3& centre)
    : m_centre(centre)
{
    double sum = 0.0;
    for (const glm::vec3& p : positions) {
        const float r = glm::length(p - centre);
        sum += r;
        m_maxRadius = std::max(m_maxRadius, r);
    }
    m_meanRadius = positions.empty() ? 0.0f : float(sum / double(positions.size()));
    for (const auto& tri : face.triangles[s]) {
        const std::array<glm::vec3, 3> t = {positions[tri[0]], positions[tri[1]], positions[tri[2]]};
        glm::vec3 dirs[3];
        float outer = 0.0f;  // the farthest corner's distance
        for (int k = 0; k < 3; ++k) {
            const float len = glm::length(t[std::size_t(k)] - centre);
            dirs[k] = len > 0.0f ? (t[std::size_t(k)] - centre) / len : glm::vec3(0.0f);
            outer = std::max(outer, len);
        }
        const glm::vec3 mean = dirs[0] + dirs[1] + dirs[2];
        const float len = glm::length(mean);
        glm::vec4 cap(0.0f, 0.0f, 0.0f, -2.0f);  // always tested when the corners' directions cancel
        if (len > 1e-3f) {
            const glm::vec3 m = mean / len;
            cap = glm::vec4(m, std::min({glm::dot(m, dirs[0]), glm::dot(m, dirs[1]), glm::dot(m, dirs[2])}) - 1e-4f);
        }
        const glm::vec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
        const float area = glm::length(n);
        if (area <= 0.0f)
            continue;
        // The sagitta of a sphere through the corners at the plane's distance: how much a round eye's surface
        // stands out of this flat triangle (a slanted one, at a cornea's rim, stands for a real step, not this).
        const glm::vec3 middle = (t[0] + t[1] + t[2]) / 3.0f;
        const float spread =
            std::max({glm::length(t[0] - middle), glm::length(t[1] - middle), glm::length(t[2] - middle)});
        const float plane = std::abs(glm::dot(t[0] - centre, n / area));
        m_depths.push_back(plane > 0.0f ? std::min(outer, spread * spread / (2.0f * plane)) : outer);
        m_triangles.push_back(t);
        m_caps.push_back(cap);
    }
}

std::optional<EyeShape::Hit> EyeShape::outermost(const glm::vec3& u) const
{
    std::optional<Hit> best;
    for (std::size_t i = 0; i < m_triangles.size(); ++i) {
        const glm::vec4& cap = m_caps[i];
        if (glm::dot(glm::vec3(cap), u) < cap.w)
            continue;
        if (const std::optional<float> t = rayHit(m_centre, u, m_triangles[i]); t && (!best || *t > best->radius))
            best = Hit{*t, m_depths[i]};
    }
    return best;
}

int keepOutsideEyes(MorphTarget& target, const FaceParts& face)
{
    if (!keepsLidsOutsideEyes(target.fap))
        return 0;
    const std::vector<Eye> eyes = eyesOf(target, face);
    if (eyes.empty())
        return 0;
    int changed = 0;
    Moved skin;
    for (SurfaceDisplacement& d : target.surfaces) {
        const std::size_t s = std::size_t(d.surface);
        if (d.surface < 0 || s >= face.parts.size() || face.parts[s] != Part::Skin)
            continue;
        const auto& positions = (*face.model)[s].positions;
        for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i) {
            if (d.vertices[i] >= positions.size())
                continue;
            const glm::vec3 p = positions[d.vertices[i]];
            const Eye* nearest = &eyes[0];
            for (const Eye& e : eyes)
                if (glm::length(p - e.neutral.centre()) < glm::length(p - nearest->neutral.centre()))
                    nearest = &e;
            const glm::vec3 kept = keptOutside(*nearest, p, d.offsets[i]);
            skin.positions.push_back(p);
            skin.corrections.push_back(kept - d.offsets[i]);
            if (kept != d.offsets[i]) {
                d.offsets[i] = kept;
                ++changed;
            }
        }
    }
    return changed + carryToAccessories(target, face, skin, eyes[0].neutral.meanRadius());
}

}  // namespace fdp::motion::detail
