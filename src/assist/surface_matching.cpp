#include "surface_matching.h"

#include <algorithm>
#include <map>

namespace fdp::assist {

std::vector<SurfaceMatch> matchSurfaces(const MeshIndex& guide, const MeshIndex& target,
                                        const std::function<glm::dvec3(const glm::dvec3&)>& map,
                                        std::span<const int> wanted, std::size_t samples)
{
    std::vector<SurfaceMatch> matches(guide.model().size());
    for (std::size_t s = 0; s < matches.size(); ++s) {
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), int(s)) == wanted.end())
            continue;
        const std::vector<glm::vec3> points = guide.sampleSurface(int(s), samples);
        if (points.empty())
            continue;
        std::map<int, int> votes;
        for (const glm::vec3& p : points) {
            const VertexRef v = target.nearest(glm::vec3(map(glm::dvec3(p))));
            if (v.surface >= 0)
                ++votes[v.surface];
        }
        const auto best = std::max_element(votes.begin(), votes.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
        if (best != votes.end())
            matches[s] = {best->first, float(best->second) / float(points.size())};
    }
    return matches;
}

}  // namespace fdp::assist
