#include "motion_check.h"

#include "clone_mapping.h"
#include "face_openings.h"
#include "fap_table.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace fdp::motion {

struct OpeningMask::Impl {
    ModelGeometry model;
    detail::FaceOpenings openings;
};

OpeningMask::OpeningMask(const ModelGeometry& model, const FdpFile& points)
{
    auto impl = std::make_shared<Impl>();
    impl->model = model;
    impl->openings = detail::faceOpenings(detail::pointPositions(points, model));
    m_impl = std::move(impl);
}

namespace {

// Corners within the line's span (widened by `margin` of its length), within `radius` of it in space, and on both
// sides of it. A corner within a tolerance of the line counts for both sides; the tolerance grows towards the
// line's ends, where the lips (or lids) meet and the fan of triangles around the corner opens with the mouth.
bool across(const detail::OpeningLine& line, const std::array<glm::vec3, 3>& p, float margin, float radius)
{
    if (!line.valid())
        return false;
    float lo = 0.0f, hi = 0.0f, eps = 0.0f;
    for (int k = 0; k < 3; ++k) {
        const float s = line.along(p[std::size_t(k)]);
        if (s < -margin || s > 1.0f + margin || line.distance(p[std::size_t(k)]) > radius)
            return false;
        const float h = line.height(p[std::size_t(k)]);
        const float toCorner = std::min(std::abs(s), std::abs(1.0f - s));
        eps = std::max(eps, line.length() * std::max(0.02f, 0.12f - 0.4f * toCorner));
        lo = k ? std::min(lo, h) : h;
        hi = k ? std::max(hi, h) : h;
    }
    return lo <= eps && hi >= -eps;
}

}  // namespace

bool OpeningMask::acrossOpening(int surface, std::uint32_t a, std::uint32_t b, std::uint32_t c) const
{
    if (surface < 0 || std::size_t(surface) >= m_impl->model.size())
        return false;
    const auto& pos = m_impl->model[std::size_t(surface)].positions;
    if (a >= pos.size() || b >= pos.size() || c >= pos.size())
        return false;
    const std::array<glm::vec3, 3> p{pos[a], pos[b], pos[c]};
    const detail::FaceOpenings& o = m_impl->openings;
    // A quarter of the mouth's width round the line: the lips' inner lining behind the corners (a mouth bag, as
    // the realistic head has) opens with the mouth too.
    const float mouthRadius = 0.25f * o.mouthWidth;
    return across(o.mouth, p, 0.15f, mouthRadius) || across(o.eyes[0], p, 0.2f, 0.3f * o.eyes[0].length()) ||
           across(o.eyes[1], p, 0.2f, 0.3f * o.eyes[1].length());
}

namespace {

float longestEdge(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
}

struct FapFinding {
    int count = 0;
    StretchedTriangle worst;
};

// The stretched triangles of one skin surface under one morph target at its own value.
void checkSurface(const SurfaceGeometry& surface, int index, const SurfaceDisplacement& d, int fap,
                  const OpeningMask& mask, float maxStretch, std::vector<glm::vec3>& posed,
                  std::vector<std::uint8_t>& moved, std::vector<StretchedTriangle>& out)
{
    const auto& neutral = surface.positions;
    posed.assign(neutral.begin(), neutral.end());
    moved.assign(neutral.size(), 0);
    for (std::size_t i = 0; i < std::min(d.vertices.size(), d.offsets.size()); ++i)
        if (d.vertices[i] < posed.size()) {
            posed[d.vertices[i]] += d.offsets[i];
            moved[d.vertices[i]] = 1;
        }
    for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
        const TriangleView::Triangle tri = surface.triangles[t];
        if (tri[0] >= posed.size() || tri[1] >= posed.size() || tri[2] >= posed.size())
            continue;
        if (!moved[tri[0]] && !moved[tri[1]] && !moved[tri[2]])
            continue;
        const float before = longestEdge(neutral[tri[0]], neutral[tri[1]], neutral[tri[2]]);
        const float after = longestEdge(posed[tri[0]], posed[tri[1]], posed[tri[2]]);
        if (!(before > 0.0f) || !(after > maxStretch * before))
            continue;
        if (mask.acrossOpening(index, tri[0], tri[1], tri[2]))
            continue;
        out.push_back({fap, index, std::uint32_t(t), after / before});
    }
}

std::string nearestPointName(const std::map<FeaturePointId, glm::vec3>& points, const glm::vec3& p)
{
    const FeaturePointId* best = nullptr;
    float bestDistance = 0.0f;
    for (const auto& [id, q] : points) {
        const float d = glm::length(p - q);
        if (!best || d < bestDistance) {
            best = &id;
            bestDistance = d;
        }
    }
    if (!best)
        return "on the skin";
    const FeaturePointInfo* info = findFeaturePoint(*best);
    std::string out = "near " + formatFeaturePointId(*best);
    if (info)
        out += " (" + std::string(info->description) + ")";
    return out;
}

std::string message(const ModelGeometry& model, const std::map<FeaturePointId, glm::vec3>& points,
                    const FapFinding& finding)
{
    const FapInfo* info = findFap(finding.worst.fap);
    const SurfaceGeometry& s = model[std::size_t(finding.worst.surface)];
    const TriangleView::Triangle t = s.triangles[finding.worst.triangle];
    const glm::vec3 centre = (s.positions[t[0]] + s.positions[t[1]] + s.positions[t[2]]) / 3.0f;
    char worst[64];
    std::snprintf(worst, sizeof worst, "%.1f", double(finding.worst.stretch));
    return "FAP " + std::to_string(finding.worst.fap) + " " + std::string(info ? info->name : "") + " tears " +
           std::to_string(finding.count) + (finding.count == 1 ? " triangle " : " triangles ") +
           nearestPointName(points, centre) + ": worst " + worst + "x its neutral length, at " + std::string(s.name) +
           " vertex " + std::to_string(t[0]) + ".";
}

}  // namespace

MotionCheckResult checkMotion(const ModelGeometry& model, const FdpFile& points, const MotionSet& motion,
                              const MotionCheckOptions& options)
{
    MotionCheckResult result;
    const std::vector<detail::Part> parts = detail::surfaceParts(model, points);
    const OpeningMask mask(model, points);
    const auto positions = detail::pointPositions(points, model);
    std::vector<glm::vec3> posed;
    std::vector<std::uint8_t> moved;
    std::map<std::pair<int, std::uint32_t>, StretchedTriangle> worst;
    for (const MorphTarget& target : motion.targets) {
        std::vector<StretchedTriangle> found;
        for (const SurfaceDisplacement& d : target.surfaces)
            if (d.surface >= 0 && std::size_t(d.surface) < model.size() &&
                parts[std::size_t(d.surface)] == detail::Part::Skin)
                checkSurface(model[std::size_t(d.surface)], d.surface, d, target.fap, mask, options.maxStretch, posed,
                             moved, found);
        if (found.empty())
            continue;
        FapFinding finding;
        finding.count = int(found.size());
        finding.worst = *std::max_element(found.begin(), found.end(),
                                          [](const auto& a, const auto& b) { return a.stretch < b.stretch; });
        result.messages.push_back(message(model, positions, finding));
        for (const StretchedTriangle& t : found) {
            StretchedTriangle& w = worst[{t.surface, t.triangle}];
            if (t.stretch > w.stretch)
                w = t;
        }
    }
    for (const auto& [key, t] : worst) {
        result.stretched.push_back(t);
        const TriangleView::Triangle tri = model[std::size_t(t.surface)].triangles[t.triangle];
        for (std::uint32_t v : tri)
            result.tornVertices.push_back({t.surface, int(v)});
    }
    std::sort(result.tornVertices.begin(), result.tornVertices.end());
    result.tornVertices.erase(std::unique(result.tornVertices.begin(), result.tornVertices.end()),
                              result.tornVertices.end());
    return result;
}

}  // namespace fdp::motion
