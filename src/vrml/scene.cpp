#include "scene.h"

#include <glm/common.hpp>

#include <cmath>

namespace fdp::vrml {

void Bounds::extend(const glm::vec3& p)
{
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return;
    if (empty) {
        min = max = p;
        empty = false;
        return;
    }
    min = glm::min(min, p);
    max = glm::max(max, p);
}

std::size_t Scene::vertexCount() const
{
    std::size_t n = 0;
    for (const Surface& s : surfaces)
        n += s.positions.size();
    return n;
}

std::size_t Scene::triangleCount() const
{
    std::size_t n = 0;
    for (const Surface& s : surfaces)
        n += s.triangles.size();
    return n;
}

Bounds Scene::bounds(bool withDecorations) const
{
    Bounds b;
    for (const Surface& s : surfaces)
        for (const glm::vec3& p : s.positions)
            b.extend(p);
    if (withDecorations)
        for (const Decoration& d : decorations)
            for (const glm::vec3& p : d.positions)
                b.extend(p);
    return b;
}

}  // namespace fdp::vrml
