#include "pose_stretch.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace fdp::motion {

namespace {

float longestEdge(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return std::max({glm::distance(a, b), glm::distance(b, c), glm::distance(c, a)});
}

}  // namespace

std::vector<PoseStretch> stretchedTriangles(const ModelGeometry& model, std::span<const std::vector<glm::vec3>> posed,
                                            float maxStretch, const OpeningMask* mask, int fap)
{
    std::vector<PoseStretch> out;
    for (std::size_t s = 0; s < model.size() && s < posed.size(); ++s) {
        const SurfaceGeometry& surface = model[s];
        const std::vector<glm::vec3>& moved = posed[s];
        const std::size_t n = surface.positions.size();
        if (moved.size() != n)
            continue;
        for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
            const TriangleView::Triangle v = surface.triangles[t];
            if (v[0] >= n || v[1] >= n || v[2] >= n)
                continue;
            const float before = longestEdge(surface.positions[v[0]], surface.positions[v[1]], surface.positions[v[2]]);
            if (before <= 0.0f)
                continue;
            const float stretch = longestEdge(moved[v[0]], moved[v[1]], moved[v[2]]) / before;
            if (stretch <= maxStretch || (mask && mask->acrossOpening(int(s), v[0], v[1], v[2])))
                continue;
            PoseStretch found;
            found.triangle = {fap, int(s), std::uint32_t(t), stretch};
            found.centroid = (moved[v[0]] + moved[v[1]] + moved[v[2]]) / 3.0f;
            out.push_back(found);
        }
    }
    return out;
}

}  // namespace fdp::motion
