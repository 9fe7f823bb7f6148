#include "marker_depth.h"

#include "camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdp::render {

namespace {

// How much the centre of rotation counts in the reference depth against markers: as much as a marker at 0.7 of
// the view's half-height from its centre, so it only decides when no marker is anywhere near the middle.
constexpr float kTargetWeight = 0.02f;
// The spread of the weights: markers half the view's half-height from the centre count e^-2 of one at it.
constexpr float kWeightFalloff = 8.0f;
// A marker this far behind the front one (a fraction of the reference depth, about the depth of a nose on a
// framed face) is dimmed fully; nearer ones from half on.
constexpr float kDimDepthFraction = 0.05f;

bool perspective(const glm::mat4& projection) { return projection[3][3] == 0.0f; }

bool inCluster(MarkerKind kind)
{
    return kind == MarkerKind::Defined || kind == MarkerKind::Attention || kind == MarkerKind::Ghost ||
           kind == MarkerKind::Current;
}

bool inReference(MarkerKind kind)
{
    return kind != MarkerKind::Hover && kind != MarkerKind::Candidate && kind != MarkerKind::Selected;
}

struct Projected {
    glm::vec2 pixel{0.0f};  // device pixels, y up
    float depth = 0.0f;     // eye depth; <= 0 behind the eye
};

Projected project(const glm::vec3& p, const MarkerView& v, const Viewport& viewport)
{
    const glm::vec4 eye = v.view * glm::vec4(p, 1.0f);
    const glm::vec4 clip = v.projection * eye;
    Projected r;
    r.depth = -eye.z;
    if (clip.w > 1e-9f)
        r.pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(float(viewport.width), float(viewport.height));
    return r;
}

}  // namespace

float markerReach(MarkerKind kind, float radius, float dpr)
{
    const float outline = 1.25f * dpr;
    switch (kind) {
        case MarkerKind::Current: return radius * 1.25f * 1.12f + 3.5f * dpr + 1.0f * dpr + outline;
        case MarkerKind::Candidate: return radius * 1.25f + 1.1f * dpr + outline;
        case MarkerKind::Attention: return radius * 1.4f * 0.866f + outline;
        case MarkerKind::Hover: return radius * 1.5f + 0.75f * dpr + outline;
        case MarkerKind::LipUpper:
        case MarkerKind::LipLower: return radius * 0.55f + outline;
        case MarkerKind::LipDoubtful: return radius * 0.8f + outline;
        case MarkerKind::Selected: return radius * 1.0f + 1.0f * dpr + outline;
        default: return radius + outline;
    }
}

float markerReferenceDepth(std::span<const Marker> markers, const MarkerView& view, const Viewport& viewport)
{
    const glm::vec2 centre(0.5f * float(viewport.width), 0.5f * float(viewport.height));
    const float unit = std::max(0.5f * float(viewport.height), 1.0f);
    double weighted = kTargetWeight * double(view.targetDepth), total = kTargetWeight;
    for (const Marker& m : markers) {
        if (!inReference(m.kind))
            continue;
        const Projected p = project(m.position, view, viewport);
        if (!(p.depth > 0.0f) || !std::isfinite(p.depth))
            continue;
        const float u = glm::length(p.pixel - centre) / unit;
        const double w = std::exp(-double(kWeightFalloff * u * u));
        weighted += w * double(p.depth);
        total += w;
    }
    const float depth = float(weighted / total);
    return depth > 0.0f && std::isfinite(depth) ? depth : std::max(view.targetDepth, 1e-6f);
}

std::vector<MarkerLook> markerLooks(std::span<const Marker> markers, const MarkerView& view, const Viewport& viewport,
                                    const MarkerStyle& style)
{
    std::vector<MarkerLook> looks(markers.size());
    if (markers.empty())
        return looks;
    const float dpr = std::max(viewport.devicePixelRatio, 0.25f);
    const float radius = 0.5f * std::max(style.size, 1.0f) * dpr;
    const bool scaled = style.depthScaling && perspective(view.projection);
    const float reference = markerReferenceDepth(markers, view, viewport);
    // Limits the artist may have entered the wrong way round still bound the size from both sides.
    const float lo = std::min(style.farthestScale, style.nearestScale),
                hi = std::max(style.farthestScale, style.nearestScale);

    std::vector<Projected> at(markers.size());
    int hover = -1;
    for (std::size_t i = 0; i < markers.size(); ++i) {
        at[i] = project(markers[i].position, view, viewport);
        if (scaled) {
            const float s = at[i].depth > 0.0f ? reference / at[i].depth : hi;
            looks[i].scale = std::clamp(std::isfinite(s) ? s : 1.0f, lo, hi);
            if (markers[i].kind == MarkerKind::Current)
                looks[i].scale = std::max(looks[i].scale, 1.0f);
        }
        if (markers[i].kind == MarkerKind::Hover && at[i].depth > 0.0f)
            hover = int(i);
    }
    if (hover < 0)
        return looks;

    // The cluster: markers whose shape overlaps the hover ring's, and those overlapping one of them (the ring on
    // one of two touching markers still sorts out the pair), the nearest of them in front. One step only, so a
    // dense row of lip markers does not all join in.
    const Projected& h = at[std::size_t(hover)];
    const float ring = markerReach(MarkerKind::Hover, radius * looks[std::size_t(hover)].scale, dpr);
    std::vector<float> reach(markers.size(), -1.0f);
    for (std::size_t i = 0; i < markers.size(); ++i)
        if (inCluster(markers[i].kind) && at[i].depth > 0.0f)
            reach[i] = markerReach(markers[i].kind, radius * looks[i].scale, dpr);
    std::vector<std::size_t> cluster;
    for (std::size_t i = 0; i < markers.size(); ++i)
        if (reach[i] >= 0.0f && glm::length(at[i].pixel - h.pixel) < ring + reach[i])
            cluster.push_back(i);
    const std::size_t touching = cluster.size();
    for (std::size_t i = 0; i < markers.size(); ++i) {
        if (reach[i] < 0.0f || std::find(cluster.begin(), cluster.begin() + std::ptrdiff_t(touching), i) !=
                                   cluster.begin() + std::ptrdiff_t(touching))
            continue;
        for (std::size_t k = 0; k < touching; ++k)
            if (glm::length(at[i].pixel - at[cluster[k]].pixel) < reach[i] + reach[cluster[k]]) {
                cluster.push_back(i);
                break;
            }
    }
    std::size_t front = 0;
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t i : cluster)
        if (at[i].depth < nearest) {
            nearest = at[i].depth;
            front = i;
        }
    if (cluster.size() < 2)
        return looks;
    if (markers[front].kind != MarkerKind::Current) {
        looks[front].front = true;
        // On the hovered vertex the ring already marks it; a halo would only blur the ring.
        looks[front].halo = glm::length(at[front].pixel - h.pixel) > 0.5f * radius * looks[front].scale;
    }
    const float dimDepth = kDimDepthFraction * reference;
    for (std::size_t i : cluster) {
        const float behind = at[i].depth - nearest;
        // Markers at the front one's depth (a ghost on a defined point) are not behind it.
        if (i == front || markers[i].kind == MarkerKind::Current || !(behind > 1e-3f * dimDepth))
            continue;
        looks[i].dim = 0.5f + 0.5f * std::clamp(behind / dimDepth, 0.0f, 1.0f);
    }
    return looks;
}

}  // namespace fdp::render
