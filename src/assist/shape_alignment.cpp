#include "shape_alignment.h"

#include "linear_algebra.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace fdp::assist {
namespace {

// Of each ICP round's pairs, the closest this fraction are fitted: the rest are parts one model has and the
// other lacks (a neck cut lower, a hair cap, a collar).
constexpr double kKeptFraction = 0.9;

struct Frame {
    glm::dvec3 centre{0.0};
    glm::dmat3 axes{1.0};  // rows are the principal axes, largest first: axes * (p - centre) is p in the frame
    double radius = 0.0;   // root mean square distance from the centre
};

Frame principalFrame(const std::vector<glm::vec3>& points)
{
    Frame f;
    for (const glm::vec3& p : points)
        f.centre += glm::dvec3(p);
    f.centre /= double(points.size());
    std::vector<double> cov(9, 0.0);
    for (const glm::vec3& p : points) {
        const glm::dvec3 d = glm::dvec3(p) - f.centre;
        f.radius += glm::dot(d, d);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                cov[std::size_t(r * 3 + c)] += d[r] * d[c];
    }
    f.radius = std::sqrt(f.radius / double(points.size()));
    std::vector<double> vectors;
    symmetricEigen(cov, 3, &vectors);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            f.axes[c][r] = vectors[std::size_t(r * 3 + c)];  // row r of the matrix is eigenvector r
    return f;
}

// All 48 signed permutation matrices; the caller keeps those that give a proper rotation.
std::vector<glm::dmat3> signedPermutations()
{
    std::vector<glm::dmat3> out;
    const std::array<std::array<int, 3>, 6> perms = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& perm : perms)
        for (int signs = 0; signs < 8; ++signs) {
            glm::dmat3 m(0.0);
            for (int r = 0; r < 3; ++r)
                m[perm[std::size_t(r)]][r] = (signs >> r) & 1 ? -1.0 : 1.0;
            out.push_back(m);
        }
    return out;
}

struct Round {
    std::vector<glm::dvec3> from, to;
    std::vector<double> distances;
};

// One ICP round's pairs: guide samples to their nearest target vertex and target samples to their nearest guide
// vertex (through the inverse transform, which keeps nearest-ness under a similarity), both in target units.
Round pairUp(const MeshIndex& guide, const MeshIndex& target, const std::vector<glm::vec3>& guideSamples,
             const std::vector<glm::vec3>& targetSamples, const Similarity& t)
{
    Round round;
    const Similarity inv = t.inverse();
    for (const glm::vec3& g : guideSamples) {
        float d = 0.0f;
        const VertexRef v = target.nearest(t.apply(g), &d);
        if (v.surface < 0)
            continue;
        round.from.push_back(glm::dvec3(g));
        round.to.push_back(glm::dvec3(target.position(v)));
        round.distances.push_back(d);
    }
    for (const glm::vec3& p : targetSamples) {
        float d = 0.0f;
        const VertexRef v = guide.nearest(inv.apply(p), &d);
        if (v.surface < 0)
            continue;
        round.from.push_back(glm::dvec3(guide.position(v)));
        round.to.push_back(glm::dvec3(p));
        round.distances.push_back(d * t.scale);
    }
    return round;
}

// Trims the round to its closest pairs; returns their root mean square distance.
double trim(Round& round, std::vector<double>& weights)
{
    std::vector<double> sorted = round.distances;
    const std::size_t keep = std::max<std::size_t>(3, std::size_t(double(sorted.size()) * kKeptFraction));
    if (sorted.size() <= keep) {
        weights.assign(sorted.size(), 1.0);
    } else {
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(keep), sorted.end());
        const double limit = sorted[keep];
        weights.resize(round.distances.size());
        for (std::size_t i = 0; i < weights.size(); ++i)
            weights[i] = round.distances[i] < limit ? 1.0 : 0.0;
    }
    double sum = 0.0, count = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        sum += weights[i] * round.distances[i] * round.distances[i];
        count += weights[i];
    }
    return count > 0.0 ? std::sqrt(sum / count) : 0.0;
}

ShapeAlignment icp(const MeshIndex& guide, const MeshIndex& target, const std::vector<glm::vec3>& guideSamples,
                   const std::vector<glm::vec3>& targetSamples, Similarity t, int iterations, const Anchors& anchors)
{
    ShapeAlignment result;
    std::vector<double> weights;
    double residual = 0.0;
    for (int i = 0; i < iterations; ++i) {
        Round round = pairUp(guide, target, guideSamples, targetSamples, t);
        residual = trim(round, weights);
        if (!anchors.from.empty() && anchors.from.size() == anchors.to.size() && anchors.share > 0.0 &&
            anchors.share < 1.0) {
            double kept = 0.0;
            for (double w : weights)
                kept += w;
            const double each = kept * anchors.share / (1.0 - anchors.share) / double(anchors.from.size());
            round.from.insert(round.from.end(), anchors.from.begin(), anchors.from.end());
            round.to.insert(round.to.end(), anchors.to.begin(), anchors.to.end());
            weights.insert(weights.end(), anchors.from.size(), each);
        }
        const std::optional<Similarity> next = fitSimilarity(round.from, round.to, weights);
        if (!next)
            break;
        t = *next;
    }
    Round last = pairUp(guide, target, guideSamples, targetSamples, t);
    residual = trim(last, weights);
    result.transform = t;
    result.residual = residual;
    result.ok = true;
    return result;
}

}  // namespace

ShapeAlignment refineAlignment(const MeshIndex& guide, const MeshIndex& target,
                               const std::vector<glm::vec3>& guideSamples, const std::vector<glm::vec3>& targetSamples,
                               const Similarity& start, int iterations, const Anchors& anchors)
{
    if (guideSamples.size() < 4 || targetSamples.size() < 4)
        return {};
    return icp(guide, target, guideSamples, targetSamples, start, iterations, anchors);
}

ShapeAlignment alignShapes(const MeshIndex& guide, const MeshIndex& target)
{
    if (guide.vertexCount() < 4 || target.vertexCount() < 4)
        return {};
    const std::vector<glm::vec3> guideCoarse = guide.sample(200), targetCoarse = target.sample(200);
    const Frame g = principalFrame(guide.sample(4000)), t = principalFrame(target.sample(4000));
    const double scale = g.radius > 0.0 ? t.radius / g.radius : 1.0;
    std::vector<ShapeAlignment> candidates;
    for (const glm::dmat3& p : signedPermutations()) {
        // Guide axes onto target axes: x -> T^T P G (x - cg); keep only proper rotations.
        const glm::dmat3 rotation = glm::transpose(t.axes) * p * g.axes;
        if (glm::determinant(rotation) < 0.0)
            continue;
        Similarity start;
        start.scale = scale;
        start.rotation = rotation;
        start.translation = t.centre - scale * (rotation * g.centre);
        candidates.push_back(icp(guide, target, guideCoarse, targetCoarse, start, 8, {}));
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const ShapeAlignment& a, const ShapeAlignment& b) { return a.residual < b.residual; });
    const std::vector<glm::vec3> guideFine = guide.sample(1000), targetFine = target.sample(1000);
    ShapeAlignment best;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, candidates.size()); ++i) {
        const ShapeAlignment refined = icp(guide, target, guideFine, targetFine, candidates[i].transform, 20, {});
        if (!best.ok || refined.residual < best.residual)
            best = refined;
    }
    return best;
}

}  // namespace fdp::assist
