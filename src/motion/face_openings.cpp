#include "face_openings.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdp::motion::detail {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

const glm::vec3* find(const std::map<FeaturePointId, glm::vec3>& points, int group, int index)
{
    auto it = points.find({group, index});
    return it == points.end() ? nullptr : &it->second;
}

// The middle of a pair, or the one that is there.
std::optional<glm::vec3> middle(const std::map<FeaturePointId, glm::vec3>& points, FeaturePointId a, FeaturePointId b)
{
    const glm::vec3* pa = find(points, a.group, a.index);
    const glm::vec3* pb = find(points, b.group, b.index);
    if (pa && pb)
        return 0.5f * (*pa + *pb);
    if (pa)
        return *pa;
    if (pb)
        return *pb;
    return std::nullopt;
}

OpeningLine line(const std::map<FeaturePointId, glm::vec3>& points, FeaturePointId start, FeaturePointId end,
                 std::initializer_list<std::pair<FeaturePointId, FeaturePointId>> knotPairs, const glm::vec3& up)
{
    const glm::vec3* a = find(points, start.group, start.index);
    const glm::vec3* b = find(points, end.group, end.index);
    if (!a || !b)
        return {};
    std::vector<glm::vec3> knots;
    for (const auto& [p, q] : knotPairs)
        if (const std::optional<glm::vec3> m = middle(points, p, q))
            knots.push_back(*m);
    return OpeningLine(*a, *b, knots, up);
}

}  // namespace

std::map<FeaturePointId, glm::vec3> pointPositions(const FdpFile& points, const ModelGeometry& model)
{
    std::map<FeaturePointId, glm::vec3> out;
    for (const FeaturePoint& p : points.points) {
        glm::vec3 at(p.position.x, p.position.y, p.position.z);
        if (p.surface >= 0 && std::size_t(p.surface) < model.size() && p.vertex >= 0 &&
            std::size_t(p.vertex) < model[std::size_t(p.surface)].positions.size())
            at = model[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        if (finite(at))
            out[p.id()] = at;
    }
    return out;
}

OpeningLine::OpeningLine(const glm::vec3& start, const glm::vec3& end, const std::vector<glm::vec3>& knots,
                         const glm::vec3& up)
{
    const glm::vec3 span = end - start;
    m_length = glm::length(span);
    if (!(m_length > 0.0f) || !finite(up))
        return;
    m_axis = span / m_length;
    m_up = up - glm::dot(up, m_axis) * m_axis;
    const float upLength = glm::length(m_up);
    if (!(upLength > 1e-3f))
        return;
    m_up /= upLength;
    m_forward = glm::cross(m_axis, m_up);
    m_start = start;
    m_valid = true;
    std::vector<std::pair<float, glm::vec3>> path{{0.0f, start}, {1.0f, end}};
    for (const glm::vec3& k : knots) {
        const float s = along(k);
        if (s > 0.0f && s < 1.0f)
            path.push_back({s, k});
    }
    std::sort(path.begin(), path.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [s, k] : path) {
        m_knots.push_back({s, s > 0.0f && s < 1.0f ? glm::dot(k - m_start, m_up) : 0.0f});
        m_path.push_back(k);
    }
}

float OpeningLine::distance(const glm::vec3& p) const
{
    float best = std::numeric_limits<float>::infinity();
    for (std::size_t i = 1; i < m_path.size(); ++i) {
        const glm::vec3 a = m_path[i - 1], ab = m_path[i] - a;
        const float len2 = glm::dot(ab, ab);
        const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
        best = std::min(best, glm::length(p - (a + t * ab)));
    }
    return best;
}

float OpeningLine::along(const glm::vec3& p) const { return glm::dot(p - m_start, m_axis) / m_length; }

float OpeningLine::height(const glm::vec3& p) const
{
    const float s = std::clamp(along(p), 0.0f, 1.0f);
    float offset = 0.0f;
    for (std::size_t i = 1; i < m_knots.size(); ++i) {
        if (s <= m_knots[i].x) {
            const glm::vec2 a = m_knots[i - 1], b = m_knots[i];
            const float t = b.x > a.x ? (s - a.x) / (b.x - a.x) : 0.0f;
            offset = a.y + t * (b.y - a.y);
            break;
        }
    }
    return glm::dot(p - m_start, m_up) - offset;
}

float OpeningLine::depth(const glm::vec3& p) const { return glm::dot(p - m_start, m_forward); }

FaceOpenings faceOpenings(const std::map<FeaturePointId, glm::vec3>& points)
{
    FaceOpenings o;
    o.frame = buildFaceFrame(points).frame;
    if (!o.frame)
        return o;
    const glm::vec3 up = o.frame->up;
    o.mouth = line(points, {2, 5}, {2, 4}, {{{2, 7}, {2, 9}}, {{2, 2}, {2, 3}}, {{2, 6}, {2, 8}}}, up);
    o.eyes[0] = line(points, {3, 11}, {3, 7}, {{{3, 1}, {3, 3}}}, up);
    o.eyes[1] = line(points, {3, 12}, {3, 8}, {{{3, 2}, {3, 4}}}, up);
    const glm::vec3* l = find(points, 8, 3);
    const glm::vec3* r = find(points, 8, 4);
    o.mouthWidth = l && r ? glm::length(*l - *r) : o.mouth.length();
    for (const auto& [a, b] : {std::pair{FeaturePointId{9, 10}, FeaturePointId{9, 11}},
                               std::pair{FeaturePointId{9, 8}, FeaturePointId{9, 9}},
                               std::pair{FeaturePointId{2, 2}, FeaturePointId{2, 3}}}) {
        const glm::vec3* pa = find(points, a.group, a.index);
        const glm::vec3* pb = find(points, b.group, b.index);
        if (pa && pb) {
            o.occlusal = 0.5f * (*pa + *pb);
            o.hasOcclusal = true;
            break;
        }
    }
    return o;
}

std::uint8_t lidLabel(const FaceOpenings& openings, const glm::vec3& p)
{
    for (const OpeningLine& eye : openings.eyes) {
        if (!eye.valid())
            continue;
        const float s = eye.along(p);
        if (s < -0.25f || s > 1.25f)
            continue;
        const float h = eye.height(p);
        if (std::abs(h) > 0.7f * eye.length() || std::abs(eye.depth(p)) > 0.6f * eye.length())
            continue;
        return h >= 0.0f ? kUpperLid : kLowerLid;
    }
    return 0;
}

}  // namespace fdp::motion::detail
