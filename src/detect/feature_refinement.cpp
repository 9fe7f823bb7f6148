#include "feature_refinement.h"

#include "assist/mirror.h"
#include "detect/refinement_context.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace fdp::detect {

namespace refinement {

float Frame::across(const glm::vec3& p) const { return glm::dot(p - mid, left); }

Context::Context(const assist::MeshIndex& target, const Frame& frame, Placement& placement,
                 std::vector<FeaturePointId>& moved)
    : m_target(target), m_frame(frame), m_placement(placement), m_moved(moved)
{
    for (const PlacedPoint& p : placement.points)
        if (p.point.vertex >= 0)
            m_used.insert({p.point.surface, p.point.vertex});
}

PlacedPoint* Context::find(FeaturePointId id)
{
    const auto it = std::find_if(m_placement.points.begin(), m_placement.points.end(),
                                 [&](const PlacedPoint& p) { return p.point.id() == id; });
    return it == m_placement.points.end() ? nullptr : &*it;
}

std::optional<glm::vec3> Context::position(FeaturePointId id) const
{
    const PlacedPoint* p = m_placement.find(id);
    if (!p)
        return std::nullopt;
    return glm::vec3(p->point.position.x, p->point.position.y, p->point.position.z);
}

int Context::surfaceOf(FeaturePointId id) const
{
    const PlacedPoint* p = m_placement.find(id);
    return p && p->point.vertex >= 0 && m_target.contains({p->point.surface, p->point.vertex}) ? p->point.surface : -1;
}

bool Context::movable(FeaturePointId id) const
{
    const PlacedPoint* p = m_placement.find(id);
    return p && p->source != PointSource::Given;
}

bool Context::isFree(const VertexRef& v, FeaturePointId id) const
{
    const PlacedPoint* own = m_placement.find(id);
    return (own && VertexRef{own->point.surface, own->point.vertex} == v) || !m_used.contains(v);
}

VertexRef Context::freeVertexNear(int surface, const glm::vec3& p, FeaturePointId id) const
{
    return m_target.nearestOn(surface, p, [&](int v) { return isFree({surface, v}, id); });
}

void Context::move(FeaturePointId id, const VertexRef& v, float confidence, const std::string& reason)
{
    PlacedPoint* p = find(id);
    if (!p || p->source == PointSource::Given || !m_target.contains(v))
        return;
    const VertexRef old{p->point.surface, p->point.vertex};
    const glm::vec3 at = m_target.position(v);
    p->point.surface = v.surface;
    p->point.vertex = v.vertex;
    p->point.position = {at.x, at.y, at.z};
    p->source = PointSource::Geometry;
    p->confidence = confidence;
    p->lowConfidence = confidence < 0.5f;
    p->reason = reason;
    if (old != v) {
        m_used.erase(old);
        m_used.insert(v);
        m_moved.push_back(id);
    }
}

namespace {

// The mirror plane: from the placed points (left/right pairs and midline points), then refined by the mesh's own
// symmetry (its reflection matched to itself). The placed points alone tilt it by a degree or two on the
// realistic head, which takes the midline off its vertices 10 cm below the eyes.
bool mirrorPlane(const assist::MeshIndex& target, const Placement& placement, const glm::vec3& left, glm::vec3& normal,
                 glm::vec3& mid)
{
    std::map<FeaturePointId, glm::dvec3> points;
    for (const PlacedPoint& p : placement.points)
        points[p.point.id()] = {p.point.position.x, p.point.position.y, p.point.position.z};
    const std::optional<assist::MirrorPlane> start = assist::mirrorPlaneFromPoints(points, glm::dvec3(left));
    if (!start)
        return false;
    const assist::MirrorPlane plane = assist::refineMirrorPlane(target, *start);
    normal = glm::vec3(plane.normal);
    mid = glm::vec3(plane.normal * plane.offset);
    return glm::dot(normal, left) > 0.8f;
}

}  // namespace

std::optional<Frame> makeFrame(const assist::MeshIndex& target, const FaceFrame& face, const Placement& placement,
                               float faceSize)
{
    if (!(faceSize > 0.0f) || glm::length(face.left) < 1e-6f || glm::length(face.up) < 1e-6f)
        return std::nullopt;
    Frame f;
    f.size = faceSize;
    if (!mirrorPlane(target, placement, glm::normalize(face.left), f.left, f.mid))
        return std::nullopt;
    const glm::vec3 up = face.up - glm::dot(face.up, f.left) * f.left;
    if (glm::length(up) < 1e-6f)
        return std::nullopt;
    f.up = glm::normalize(up);
    f.front = glm::cross(f.left, f.up);
    if (glm::dot(f.front, face.front) < 0.0f)
        return std::nullopt;  // a frame that is not right-handed: leave everything as it is
    return f;
}

}  // namespace refinement

std::vector<FeaturePointId> refineFeatures(const assist::MeshIndex& target, const FaceFrame& frame, float faceSize,
                                           Placement& placement, const RefinementOptions& options)
{
    std::vector<FeaturePointId> moved;
    const std::optional<refinement::Frame> f = refinement::makeFrame(target, frame, placement, faceSize);
    if (!f)
        return moved;
    refinement::Context context(target, *f, placement, moved);
    if (options.brows)
        refinement::refineBrows(context, options);
    if (options.chin)
        refinement::refineChin(context, options);
    if (options.chinCorners)
        refinement::refineChinCorners(context, options);
    if (options.ears)
        refinement::refineEars(context, options);
    if (options.tongueDepth > 0.0f)
        refinement::refineTongue(context, options);
    return moved;
}

}  // namespace fdp::detect
