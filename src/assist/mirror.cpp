#include "mirror.h"

#include "linear_algebra.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace fdp::assist {
namespace {

// Of the mesh's reflect-and-match pairs, the closest this fraction refit the plane: the rest are parts without
// a mirror image (a parting in the hair, a one-sided scan hole).
constexpr double kKeptFraction = 0.8;

struct Constraints {
    std::vector<glm::dvec3> directions;  // left minus right, one per pair
    std::vector<glm::dvec3> onPlane;     // midline points and pair midpoints
};

// The unit normal closest to parallel to every pair direction and to perpendicular to the spread of the
// on-plane points: the smallest eigenvector of sum(I - u u^T) + C / spread. Zero when undetermined.
glm::dvec3 fitNormal(const Constraints& c, glm::dvec3& centre)
{
    std::vector<double> m(9, 0.0);
    for (const glm::dvec3& d : c.directions) {
        const double length = glm::length(d);
        if (!(length > 0.0))
            continue;
        const glm::dvec3 u = d / length;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                m[std::size_t(r * 3 + k)] += (r == k ? 1.0 : 0.0) - u[r] * u[k];
    }
    centre = glm::dvec3(0.0);
    for (const glm::dvec3& p : c.onPlane)
        centre += p;
    if (!c.onPlane.empty())
        centre /= double(c.onPlane.size());
    std::vector<double> cov(9, 0.0);
    double spread = 0.0;
    for (const glm::dvec3& p : c.onPlane) {
        const glm::dvec3 d = p - centre;
        spread += glm::dot(d, d);
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                cov[std::size_t(r * 3 + k)] += d[r] * d[k];
    }
    if (spread > 0.0)
        for (int i = 0; i < 9; ++i)
            m[std::size_t(i)] += cov[std::size_t(i)] * double(c.onPlane.size()) / spread;
    std::vector<double> vectors;
    const std::vector<double> values = symmetricEigen(m, 3, &vectors);
    // Determined when the smallest eigenvalue stands clear of the middle one.
    if (!(values[1] > 1e-6) || !(values[2] < 0.5 * values[1]))
        return glm::dvec3(0.0);
    return {vectors[6], vectors[7], vectors[8]};
}

std::map<FeaturePointId, glm::dvec3> positionsOf(const MeshIndex& model, const FdpFile& file)
{
    std::map<FeaturePointId, glm::dvec3> out;
    for (const FeaturePoint& p : file.points) {
        const VertexRef v{p.surface, p.vertex};
        const glm::dvec3 position =
            model.contains(v) ? glm::dvec3(model.position(v)) : glm::dvec3(p.position.x, p.position.y, p.position.z);
        if (std::isfinite(position.x) && std::isfinite(position.y) && std::isfinite(position.z))
            out[p.id()] = position;
    }
    return out;
}

}  // namespace

std::optional<MirrorPlane> mirrorPlaneFromPoints(const std::map<FeaturePointId, glm::dvec3>& points,
                                                 const glm::dvec3& leftHint)
{
    Constraints c;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> pairs;
    std::vector<glm::dvec3> midline;
    glm::dvec3 leftward(0.0);
    for (const auto& [id, p] : points) {
        const FeaturePointInfo* info = findFeaturePoint(id);
        if (!info || !info->standard)
            continue;
        if (info->side == FaceSide::Midline) {
            c.onPlane.push_back(p);
            midline.push_back(p);
        } else if (info->side == FaceSide::Left && info->partner) {
            const auto partner = points.find(*info->partner);
            if (partner == points.end())
                continue;
            c.directions.push_back(p - partner->second);
            c.onPlane.push_back((p + partner->second) * 0.5);
            pairs.emplace_back(p, partner->second);
            leftward += p - partner->second;
        }
    }
    glm::dvec3 centre;
    glm::dvec3 normal = fitNormal(c, centre);
    if (normal == glm::dvec3(0.0))
        return std::nullopt;
    const glm::dvec3 towards = pairs.empty() ? leftHint : leftward;
    if (glm::dot(normal, towards) < 0.0)
        normal = -normal;
    MirrorPlane plane;
    plane.normal = glm::normalize(normal);
    plane.offset = glm::dot(plane.normal, centre);
    plane.source = MirrorPlane::Source::Points;
    double sum = 0.0;
    for (const auto& [left, right] : pairs) {
        const glm::dvec3 d = plane.reflect(left) - right;
        sum += glm::dot(d, d);
    }
    for (const glm::dvec3& p : midline)
        sum += 4.0 * plane.signedDistance(p) * plane.signedDistance(p);
    const std::size_t count = pairs.size() + midline.size();
    plane.residual = count ? std::sqrt(sum / double(count)) : 0.0;
    return plane;
}

MirrorPlane refineMirrorPlane(const MeshIndex& model, const MirrorPlane& start, int iterations)
{
    MirrorPlane plane = start;
    plane.source = MirrorPlane::Source::Mesh;
    const std::vector<glm::vec3> samples = model.sample(2000);
    if (samples.size() < 3)
        return plane;
    // The mirror image M(x) = linear x + shift, first the start's reflection, improved by rigid ICP of the
    // reflected samples onto the model: the nearest vertex of a badly reflected point is no mirror partner, but
    // the best rigid correction of all of them together is.
    glm::dmat3 linear = glm::dmat3(1.0) - 2.0 * glm::outerProduct(start.normal, start.normal);
    glm::dvec3 shift = 2.0 * start.offset * start.normal;
    std::vector<glm::dvec3> from, to;
    std::vector<double> distances, weights;
    for (int i = 0; i <= iterations; ++i) {
        from.clear();
        to.clear();
        distances.clear();
        for (const glm::vec3& p : samples) {
            const glm::dvec3 image = linear * glm::dvec3(p) + shift;
            float d = 0.0f;
            const VertexRef v = model.nearest(glm::vec3(image), &d);
            if (v.surface < 0)
                continue;
            from.push_back(image);
            to.push_back(glm::dvec3(model.position(v)));
            distances.push_back(d);
        }
        std::vector<double> sorted = distances;
        const std::size_t keep = std::max<std::size_t>(3, std::size_t(double(sorted.size()) * kKeptFraction));
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(std::min(keep, sorted.size() - 1)),
                         sorted.end());
        const double limit = sorted[std::min(keep, sorted.size() - 1)];
        weights.assign(distances.size(), 0.0);
        double sum = 0.0, count = 0.0;
        for (std::size_t k = 0; k < distances.size(); ++k)
            if (distances[k] <= limit) {
                weights[k] = 1.0;
                sum += distances[k] * distances[k];
                count += 1.0;
            }
        plane.residual = count > 0.0 ? std::sqrt(sum / count) : 0.0;
        if (i == iterations)
            break;
        const std::optional<Similarity> step = fitRigid(from, to, weights);
        if (!step)
            break;
        linear = step->rotation * linear;
        shift = step->rotation * shift + step->translation;
    }
    // The plane of M: its normal is the direction M reverses (the symmetric part's eigenvalue near -1), and the
    // midpoint of a point and its image lies on it.
    const glm::dmat3 symmetric = 0.5 * (linear + glm::transpose(linear));
    std::vector<double> m(9), vectors;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m[std::size_t(r * 3 + c)] = symmetric[c][r];
    symmetricEigen(m, 3, &vectors);
    glm::dvec3 normal(vectors[6], vectors[7], vectors[8]);
    if (glm::dot(normal, start.normal) < 0.0)
        normal = -normal;
    plane.normal = glm::normalize(normal);
    double offset = 0.0;
    for (const glm::vec3& p : samples)
        offset += glm::dot(plane.normal, (glm::dvec3(p) + linear * glm::dvec3(p) + shift) * 0.5);
    plane.offset = offset / double(samples.size());
    return plane;
}

MirrorPlane estimateMirrorPlane(const MeshIndex& target, const FdpFile& accepted, const FdpFile& guidePoints,
                                const Similarity& guideToTarget)
{
    const std::map<FeaturePointId, glm::dvec3> points = positionsOf(target, accepted);
    int pairs = 0, midline = 0;
    for (const auto& [id, p] : points) {
        const FeaturePointInfo* info = findFeaturePoint(id);
        if (!info || !info->standard)
            continue;
        if (info->side == FaceSide::Midline)
            ++midline;
        else if (info->side == FaceSide::Left && info->partner && points.contains(*info->partner))
            ++pairs;
    }
    const glm::dvec3 guideLeft = guideToTarget.rotation * glm::dvec3(1.0, 0.0, 0.0);
    if (pairs >= 2 || (pairs == 1 && midline >= 2))
        if (std::optional<MirrorPlane> plane = mirrorPlaneFromPoints(points, guideLeft))
            return *plane;

    // The guide's own plane, carried over; its points are read at their stored positions.
    std::map<FeaturePointId, glm::dvec3> guide;
    for (const FeaturePoint& p : guidePoints.points)
        guide[p.id()] = {p.position.x, p.position.y, p.position.z};
    MirrorPlane start;
    if (std::optional<MirrorPlane> g = mirrorPlaneFromPoints(guide, {1.0, 0.0, 0.0})) {
        start.normal = glm::normalize(guideToTarget.rotation * g->normal);
        start.offset = glm::dot(start.normal, guideToTarget.apply(g->normal * g->offset));
    } else {
        start.normal = guideLeft;
        glm::dvec3 centre(0.0);
        for (const glm::vec3& p : target.positions())
            centre += glm::dvec3(p);
        if (!target.positions().empty())
            centre /= double(target.positions().size());
        start.offset = glm::dot(start.normal, centre);
    }
    return refineMirrorPlane(target, start);
}

int mirroredSurface(const MeshIndex& model, const MirrorPlane& plane, int surface)
{
    const std::vector<glm::vec3> samples = model.sampleSurface(surface, 200);
    std::map<int, int> votes;
    for (const glm::vec3& p : samples) {
        const VertexRef v = model.nearest(plane.reflect(p));
        if (v.surface >= 0)
            ++votes[v.surface];
    }
    const auto best =
        std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return best == votes.end() ? -1 : best->first;
}

std::optional<VertexRef> mirrorPoint(const MeshIndex& model, const MirrorPlane& plane, const VertexRef& from,
                                     const std::vector<VertexRef>& used)
{
    if (!model.contains(from))
        return std::nullopt;
    const int surface = mirroredSurface(model, plane, from.surface);
    if (surface < 0)
        return std::nullopt;
    const glm::vec3 target = plane.reflect(model.position(from));
    VertexRef v = model.nearestOn(surface, target, [&](int vertex) {
        return std::find(used.begin(), used.end(), VertexRef{surface, vertex}) == used.end();
    });
    if (v.surface < 0)
        v = model.nearestOn(surface, target);
    if (v.surface < 0)
        return std::nullopt;
    return v;
}

std::vector<FeaturePoint> mirrorSide(const MeshIndex& model, const MirrorPlane& plane, const FdpFile& points,
                                     FaceSide side)
{
    std::vector<FeaturePoint> out;
    std::vector<VertexRef> used;
    for (const FeaturePoint& p : points.points)
        if (model.contains({p.surface, p.vertex}))
            used.push_back({p.surface, p.vertex});
    for (const FeaturePoint& p : points.points) {
        const FeaturePointInfo* info = findFeaturePoint(p.id());
        if (!info || info->side != side || !info->partner || points.find(*info->partner))
            continue;
        const std::optional<VertexRef> v = mirrorPoint(model, plane, {p.surface, p.vertex}, used);
        if (!v)
            continue;
        used.push_back(*v);
        const glm::vec3 position = model.position(*v);
        out.push_back(
            {info->partner->group, info->partner->index, {position.x, position.y, position.z}, v->surface, v->vertex});
    }
    return out;
}

}  // namespace fdp::assist
