#include "texture_coordinates.h"

#include "builder_support.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

namespace fdp::vrml {

std::vector<glm::vec2> defaultTexCoords(const std::vector<float>& points)
{
    const std::size_t n = points.size() / 3;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < n; ++i) {
        lo = glm::min(lo, vec3At(points, i));
        hi = glm::max(hi, vec3At(points, i));
    }
    const glm::vec3 size = hi - lo;
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] > size[b]; });
    const float scale = size[axes[0]] > 0.0f ? 1.0f / size[axes[0]] : 1.0f;
    std::vector<glm::vec2> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = vec3At(points, i) - lo;
        out[i] = {p[axes[0]] * scale, p[axes[1]] * scale};
    }
    return out;
}

// Tc' = -C * S * R * C * T * Tc (6.48): translate, move the centre to the origin, rotate, scale, move back.
void applyTextureTransform(const Node* tt, std::vector<glm::vec2>& uv)
{
    if (!tt || tt->type != "TextureTransform")
        return;
    auto vec2Of = [&](std::string_view name, glm::vec2 fallback) {
        const std::vector<float>* f = tt->getFloats(name);
        return f && f->size() == 2 ? glm::vec2((*f)[0], (*f)[1]) : fallback;
    };
    const glm::vec2 c = vec2Of("center", {0, 0});
    const glm::vec2 s = vec2Of("scale", {1, 1});
    const glm::vec2 t = vec2Of("translation", {0, 0});
    const float r = tt->getFloat("rotation", 0.0f);
    const float cr = std::cos(r), sr = std::sin(r);
    for (glm::vec2& p : uv) {
        glm::vec2 q = p + t + c;
        q = {cr * q.x - sr * q.y, sr * q.x + cr * q.y};
        q *= s;
        p = q - c;
    }
}

}  // namespace fdp::vrml
