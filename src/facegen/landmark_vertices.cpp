#include "parts.h"

#include "fdp/vertex_ref.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace fdp::facegen::detail {

namespace {

// x within this of 0 (cm) counts as the midline; the generator builds midline vertices at exactly 0.
constexpr float kMidline = 1e-5f;
constexpr std::size_t kCandidates = 12;

bool earPoint(const std::string& id) { return id.rfind("10.", 0) == 0; }

struct Candidate {
    float distance2;
    int vertex;
};

// The few nearest allowed free vertices of landmark `r`, nearest first; `strictSide` false drops the side rule.
std::vector<Candidate> nearestAllowed(const FaceSurface& s, const RawLandmark& r,
                                      const std::vector<std::uint8_t>& flags, const std::set<VertexRef>& used,
                                      bool strictSide)
{
    const bool onSkin = r.surface == kSkin;
    std::uint8_t avoid = kUnderEyeball;
    avoid |= r.lipSide > 0 ? kLowerLipCut : (r.lipSide < 0 ? kUpperLipCut : kUpperLipCut | kLowerLipCut);
    if (!earPoint(r.id))
        avoid |= kEar;
    const float x = r.position.x;
    const bool midline = std::abs(x) < kMidline;
    std::vector<Candidate> best;
    for (std::size_t v = 0; v < s.positions.size(); ++v) {
        const glm::vec3& p = s.positions[v];
        if (onSkin && (flags[v] & avoid) != 0)
            continue;
        if (p.y < r.minY || p.y > r.maxY || used.count({r.surface, int(v)}) != 0)
            continue;
        if (strictSide) {
            if (midline ? std::abs(p.x) >= kMidline : (std::abs(p.x) < kMidline || (p.x > 0.0f) != (x > 0.0f)))
                continue;
        }
        const glm::vec3 d = p - r.position;
        const float d2 = glm::dot(d, d);
        if (best.size() < kCandidates || d2 < best.back().distance2) {
            const auto at = std::upper_bound(best.begin(), best.end(), d2,
                                             [](float value, const Candidate& c) { return value < c.distance2; });
            best.insert(at, {d2, int(v)});
            if (best.size() > kCandidates)
                best.pop_back();
        }
    }
    return best;
}

}  // namespace

std::vector<int> assignLandmarkVertices(std::vector<FaceSurface>& surfaces, const std::vector<RawLandmark>& landmarks,
                                        const std::vector<std::uint8_t>& skinFlags)
{
    std::vector<int> vertexOf(landmarks.size(), -1);
    std::set<VertexRef> used;
    for (std::size_t i = 0; i < landmarks.size(); ++i)
        if (landmarks[i].vertex >= 0) {
            vertexOf[i] = landmarks[i].vertex;
            used.insert({landmarks[i].surface, landmarks[i].vertex});
        }

    std::vector<std::vector<Candidate>> candidates(landmarks.size());
    const auto refill = [&](std::size_t i) {
        const RawLandmark& r = landmarks[i];
        const FaceSurface& s = surfaces[std::size_t(r.surface)];
        candidates[i] = nearestAllowed(s, r, skinFlags, used, true);
        if (candidates[i].empty())
            candidates[i] = nearestAllowed(s, r, skinFlags, used, false);
    };
    for (std::size_t i = 0; i < landmarks.size(); ++i)
        if (vertexOf[i] < 0)
            refill(i);

    // Greedy by distance: the landmark whose best free vertex is nearest takes it.
    for (;;) {
        std::size_t pick = landmarks.size();
        float pickDistance = std::numeric_limits<float>::infinity();
        for (std::size_t i = 0; i < landmarks.size(); ++i) {
            if (vertexOf[i] >= 0)
                continue;
            std::vector<Candidate>& c = candidates[i];
            std::erase_if(c, [&](const Candidate& k) { return used.count({landmarks[i].surface, k.vertex}) != 0; });
            if (c.empty())
                refill(i);
            if (!c.empty() && (pick == landmarks.size() || c.front().distance2 < pickDistance)) {
                pick = i;
                pickDistance = c.front().distance2;
            }
        }
        if (pick == landmarks.size())
            break;
        const RawLandmark& r = landmarks[pick];
        const int v = candidates[pick].front().vertex;
        vertexOf[pick] = v;
        used.insert({r.surface, v});
        surfaces[std::size_t(r.surface)].positions[std::size_t(v)] = r.position;
    }
    for (int& v : vertexOf)
        v = std::max(v, 0);  // only a surface with fewer vertices than landmarks gets here
    return vertexOf;
}

}  // namespace fdp::facegen::detail
