#include "eyeball_pupil.h"

#include "assist/connected_parts.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <set>

namespace fdp::detect {

namespace {

// A part crosses the axis where it has a vertex within this many vertex spacings of it.
constexpr float kAxisReach = 1.5f;

struct Crossing {
    int vertex = -1;
    float off = INFINITY;  // from the axis
    float depth = 0.0f;    // along the axis, from the eye's centre
};

}  // namespace

VertexRef eyeballPupil(const assist::MeshIndex& target, int eyeSurface, const glm::vec3& near, const glm::vec3& front,
                       float radius)
{
    const ModelGeometry& model = target.model();
    if (eyeSurface < 0 || std::size_t(eyeSurface) >= model.size() || model[std::size_t(eyeSurface)].positions.empty())
        return {-1, -1};
    const auto positions = model[std::size_t(eyeSurface)].positions;
    const std::vector<int> parts = assist::connectedParts({model[std::size_t(eyeSurface)]})[0];
    std::set<int> eye;  // the parts near `near`
    for (std::size_t v = 0; v < positions.size(); ++v)
        if (glm::length(positions[v] - near) <= radius)
            eye.insert(parts[v]);
    glm::dvec3 sum(0.0);
    int count = 0;
    for (std::size_t v = 0; v < positions.size(); ++v)
        if (eye.contains(parts[v])) {
            sum += glm::dvec3(positions[v]);
            ++count;
        }
    if (count == 0)
        return {-1, -1};
    const glm::vec3 centre(sum / double(count));
    const float reach = kAxisReach * std::max(target.spacing(eyeSurface), 1e-6f);
    // Per part, its vertex in front of the centre nearest the axis (the centre of an iris dish, not its rim).
    std::map<int, Crossing> crossings;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3 d = positions[v] - centre;
        const float depth = glm::dot(d, front);
        const float off = glm::length(d - depth * front);
        if (!eye.contains(parts[v]) || depth <= 0.0f || off > reach)
            continue;
        Crossing& c = crossings[parts[v]];
        if (off < c.off)
            c = {int(v), off, depth};
    }
    Crossing deepest{-1, INFINITY, INFINITY};
    for (const auto& [part, c] : crossings)
        if (c.depth < deepest.depth)
            deepest = c;
    if (deepest.vertex < 0 || glm::length(positions[std::size_t(deepest.vertex)] - near) > radius)
        return {-1, -1};
    return {eyeSurface, deepest.vertex};
}

}  // namespace fdp::detect
