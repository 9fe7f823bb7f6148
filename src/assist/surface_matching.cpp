#include "surface_matching.h"

#include <algorithm>
#include <map>

namespace fdp::assist {
namespace {

// The least share of its votes for which a guide surface is given a free target surface over a taken one.
constexpr float kFairShare = 0.2f;

}  // namespace

std::vector<SurfaceMatch> matchSurfaces(const MeshIndex& guide, const MeshIndex& target,
                                        const std::function<glm::dvec3(const glm::dvec3&)>& map,
                                        std::span<const int> wanted, std::size_t samples)
{
    std::vector<SurfaceMatch> matches(guide.model().size());
    struct Share {
        int guide, target;
        float share;
    };
    std::vector<Share> shares;
    for (std::size_t s = 0; s < matches.size(); ++s) {
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), int(s)) == wanted.end())
            continue;
        const std::vector<glm::vec3> points = guide.sampleSurface(int(s), samples);
        if (points.empty())
            continue;
        std::map<int, int> votes;
        for (const glm::vec3& g : points) {
            // The nearest vertex is not enough: a hair cap floating just over a denser skin has skin vertices
            // nearer than its own. The distance to each nearby surface decides.
            const glm::vec3 p(map(glm::dvec3(g)));
            float bound = 0.0f;
            const VertexRef nearest = target.nearest(p, &bound);
            if (nearest.surface < 0)
                continue;
            int best = nearest.surface;
            float bestDistance = target.surfaceDistance(nearest.surface, nearest.vertex, p);
            for (int t : target.surfacesWithin(p, bound)) {
                if (t == nearest.surface)
                    continue;
                float d = 0.0f;
                const VertexRef v = target.nearestOn(t, p, {}, &d);
                if (v.surface < 0)
                    continue;
                d = target.surfaceDistance(t, v.vertex, p);
                if (d < bestDistance) {
                    bestDistance = d;
                    best = t;
                }
            }
            ++votes[best];
        }
        for (const auto& [t, count] : votes)
            shares.push_back({int(s), t, float(count) / float(points.size())});
    }
    // One to one where the votes allow: the surest pairs first; a guide surface whose first choice is taken
    // by a surer one takes its best free choice when that has a fair share (a hair cap whose samples half land
    // on the skin below it).
    std::sort(shares.begin(), shares.end(), [](const Share& a, const Share& b) { return a.share > b.share; });
    std::vector<bool> claimed(target.model().size(), false);
    for (const Share& first : shares) {
        if (matches[std::size_t(first.guide)].target >= 0)
            continue;
        Share chosen = first;
        if (claimed[std::size_t(first.target)])
            for (const Share& other : shares)
                if (other.guide == first.guide && !claimed[std::size_t(other.target)] && other.share >= kFairShare) {
                    chosen = other;
                    break;
                }
        matches[std::size_t(chosen.guide)] = {chosen.target, chosen.share};
        claimed[std::size_t(chosen.target)] = true;
    }
    return matches;
}

}  // namespace fdp::assist
