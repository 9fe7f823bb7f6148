#include "surface_registration.h"

#include "point_tree.h"
#include "surface_matching.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fdp::assist {
namespace {

// Of the affine stage's pairs, the closest this fraction are fitted (as refineAlignment does).
constexpr double kAffineKept = 0.9;
// A Gaussian kernel is taken as 0 beyond this many widths (exp(-4.5) = 0.011).
constexpr double kKernelReach = 3.0;

struct Sample {
    glm::dvec3 position{0.0};  // in its own model's coordinates
    glm::dvec3 normal{0.0};    // 0 when the model has no triangles
    int surface = -1;
    bool border = false;  // on an open border of its surface (MeshIndex::onBorder)
};

// About `count` vertices spread over the model's `surfaces` (all when empty), every k-th one from `phase` (0..1) of
// the first step.
std::vector<Sample> sampleModel(const MeshIndex& model, std::size_t count, const std::vector<int>& surfaces,
                                double phase)
{
    std::vector<std::size_t> eligible;
    for (std::size_t i = 0; i < model.refs().size(); ++i)
        if (surfaces.empty() || std::find(surfaces.begin(), surfaces.end(), model.refs()[i].surface) != surfaces.end())
            eligible.push_back(i);
    std::vector<Sample> out;
    const double step = std::max(1.0, double(eligible.size()) / double(std::max<std::size_t>(1, count)));
    for (double at = std::clamp(phase, 0.0, 0.999) * step; at < double(eligible.size()); at += step) {
        const std::size_t i = eligible[std::size_t(at)];
        const VertexRef v = model.refs()[i];
        out.push_back({glm::dvec3(model.positions()[i]), glm::dvec3(model.normal(v)), v.surface, model.onBorder(v)});
    }
    return out;
}

// A correspondence: guide sample `guide` should land on `to` (target coordinates).
struct Pair {
    int guide = -1;
    glm::dvec3 to{0.0};
    double distance = 0.0;
    bool fromGuide = true;  // false: a target sample's nearest guide sample (a distance to a sample, not a surface)
};

struct Mapped {
    std::vector<glm::dvec3> positions;  // the guide samples where the current map puts them
    std::vector<glm::dvec3> normals;    // their normals, carried by the affine part only
};

bool normalsAgree(const glm::dvec3& a, const glm::dvec3& b, double orientation, double cosine)
{
    if (glm::dot(a, a) == 0.0 || glm::dot(b, b) == 0.0)
        return true;  // a model without triangles: nothing to check
    return orientation * glm::dot(a, b) >= cosine;
}

// Both ways: every guide sample to the closest point of the target (of its matched surface when `matched` is
// given, else of any surface), every target sample to the nearest mapped guide sample (of the guide surface
// matched to its surface, when given). Pairs whose normals disagree are left out, and so are pairs from inside
// the guide's surface to the target's open border (Amberg, Romdhani and Vetter's rule): where the guide goes on
// and the target stops (a face mask's cut edge), the edge is not where the guide belongs, and the smoothness
// carries it on instead. (The same rule the other way round, target samples against the guide's border, made
// Suggest fail with roughly clicked anchors on the demo face: UserGuideTour.)
std::vector<Pair> pairUp(const MeshIndex& target, const std::vector<Sample>& guide, const Mapped& mapped,
                         const std::vector<Sample>& targetSamples, const std::vector<int>* matched, double orientation,
                         double cosine)
{
    std::vector<Pair> pairs;
    pairs.reserve(guide.size() + targetSamples.size());
    for (std::size_t i = 0; i < guide.size(); ++i) {
        const glm::vec3 p(mapped.positions[i]);
        VertexRef v;
        if (matched) {
            const int surface = (*matched)[std::size_t(guide[i].surface)];
            if (surface < 0)
                continue;
            v = target.nearestOn(surface, p);
        } else {
            v = target.nearest(p);
        }
        if (v.surface < 0)
            continue;
        if (!guide[i].border && target.onBorder(v))
            continue;
        const glm::dvec3 q(target.closestPoint(v.surface, v.vertex, p));
        if (!normalsAgree(mapped.normals[i], glm::dvec3(target.normal(v)), orientation, cosine))
            continue;
        pairs.push_back({int(i), q, glm::length(q - mapped.positions[i])});
    }
    std::vector<glm::vec3> points(mapped.positions.begin(), mapped.positions.end());
    const PointTree tree(points);
    for (const Sample& t : targetSamples) {
        int wanted = -1;
        if (matched) {
            const auto it = std::find(matched->begin(), matched->end(), t.surface);
            if (it == matched->end())
                continue;
            wanted = int(it - matched->begin());
        }
        const PointTree::Hit hit = tree.nearest(
            glm::vec3(t.position), [&](int i) { return wanted < 0 || guide[std::size_t(i)].surface == wanted; });
        if (!hit.found() || !normalsAgree(mapped.normals[std::size_t(hit.index)], t.normal, orientation, cosine))
            continue;

        pairs.push_back({hit.index, t.position, double(hit.distance), false});
    }
    return pairs;
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
    return values[values.size() / 2];
}

// +1 when the two models' normals agree as wound, -1 when one is wound the other way round: the sign of most
// pairs' normal products.
double orientationOf(const MeshIndex& target, const std::vector<Sample>& guide, const Mapped& mapped)
{
    double votes = 0.0;
    for (std::size_t i = 0; i < guide.size(); i += 4) {
        const VertexRef v = target.nearest(glm::vec3(mapped.positions[i]));
        if (v.surface >= 0)
            votes += glm::dot(mapped.normals[i], glm::dvec3(target.normal(v))) >= 0.0 ? 1.0 : -1.0;
    }
    return votes >= 0.0 ? 1.0 : -1.0;
}

struct Affine {
    glm::dmat3 linear{1.0};
    glm::dvec3 translation{0.0};
    glm::dvec3 apply(const glm::dvec3& p) const { return linear * p + translation; }
};

Mapped mapAffine(const std::vector<Sample>& guide, const Affine& a)
{
    Mapped m;
    const glm::dmat3 normalMap = glm::transpose(glm::inverse(a.linear));
    for (const Sample& s : guide) {
        m.positions.push_back(a.apply(s.position));
        const glm::dvec3 n = normalMap * s.normal;
        m.normals.push_back(glm::dot(n, n) > 0.0 ? glm::normalize(n) : n);
    }
    return m;
}

// The affine map that fits the weighted pairs (from: guide, to: target) in the least-squares sense, its linear
// part pulled toward `prior` by `stiffness` times the data's spread.
Affine fitAffine(const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to,
                 const std::vector<double>& weights, const glm::dmat3& prior, double stiffness)
{
    double total = 0.0;
    glm::dvec3 cf(0.0), ct(0.0);
    for (std::size_t i = 0; i < from.size(); ++i) {
        total += weights[i];
        cf += weights[i] * from[i];
        ct += weights[i] * to[i];
    }
    cf /= total;
    ct /= total;
    glm::dmat3 cross(0.0), spread(0.0);  // sum w (t - ct)(f - cf)^T and sum w (f - cf)(f - cf)^T
    double trace = 0.0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        const glm::dvec3 f = from[i] - cf, t = to[i] - ct;
        cross += weights[i] * glm::outerProduct(t, f);
        spread += weights[i] * glm::outerProduct(f, f);
        trace += weights[i] * glm::dot(f, f);
    }
    const double lambda = stiffness * trace / 3.0;
    Affine a;
    a.linear = (cross + lambda * prior) * glm::inverse(spread + lambda * glm::dmat3(1.0));
    a.translation = ct - a.linear * cf;
    return a;
}

// Adds the anchors to a round's pairs, with `share` of the total weight at weight 1 each.
void addAnchors(std::span<const WeightedPair> anchors, double share, std::vector<glm::dvec3>& from,
                std::vector<glm::dvec3>& to, std::vector<double>& weights)
{
    if (anchors.empty() || share <= 0.0 || share >= 1.0)
        return;
    const double kept = std::accumulate(weights.begin(), weights.end(), 0.0);
    const double each = kept * share / (1.0 - share) / double(anchors.size());
    for (const WeightedPair& a : anchors) {
        from.push_back(a.from);
        to.push_back(a.to);
        weights.push_back(each * a.weight);
    }
}

Affine affineStage(const MeshIndex& target, const std::vector<Sample>& guide, const std::vector<Sample>& targetSamples,
                   const Similarity& start, std::span<const WeightedPair> anchors, const RegistrationOptions& options,
                   double& orientation)
{
    const Affine prior{start.scale * start.rotation, start.translation};
    Affine a = prior;
    orientation = orientationOf(target, guide, mapAffine(guide, a));
    for (int round = 0; round < options.affineIterations; ++round) {
        const std::vector<Pair> pairs =
            pairUp(target, guide, mapAffine(guide, a), targetSamples, nullptr, orientation, options.normalCosine);
        if (pairs.size() < 4)
            break;
        std::vector<double> distances;
        for (const Pair& p : pairs)
            distances.push_back(p.distance);
        std::vector<double> sorted = distances;
        const std::size_t keep = std::size_t(double(sorted.size()) * kAffineKept);
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(keep), sorted.end());
        const double limit = sorted[keep];
        std::vector<glm::dvec3> from, to;
        std::vector<double> weights;
        for (const Pair& p : pairs)
            if (p.distance <= limit) {
                from.push_back(guide[std::size_t(p.guide)].position);
                to.push_back(p.to);
                weights.push_back(1.0);
            }
        addAnchors(anchors, options.anchorShare, from, to, weights);
        a = fitAffine(from, to, weights, prior.linear, options.affineStiffness);
    }
    return a;
}

// Cholesky solve of the symmetric positive definite n x n system a x = b for 3 right-hand sides (b[i] is row i).
bool solveSpd(std::vector<double>& a, std::vector<glm::dvec3>& b, std::size_t n)
{
    for (std::size_t j = 0; j < n; ++j) {
        double d = a[j * n + j];
        for (std::size_t k = 0; k < j; ++k)
            d -= a[j * n + k] * a[j * n + k];
        if (!(d > 0.0))
            return false;
        d = std::sqrt(d);
        a[j * n + j] = d;
        for (std::size_t i = j + 1; i < n; ++i) {
            double s = a[i * n + j];
            for (std::size_t k = 0; k < j; ++k)
                s -= a[i * n + k] * a[j * n + k];
            a[i * n + j] = s / d;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < i; ++k)
            b[i] -= a[i * n + k] * b[k];
        b[i] /= a[i * n + i];
    }
    for (std::size_t i = n; i-- > 0;) {
        for (std::size_t k = i + 1; k < n; ++k)
            b[i] -= a[k * n + i] * b[k];
        b[i] /= a[i * n + i];
    }
    return true;
}

// Farthest-point sampling: `count` of `points`, each the farthest from those chosen before.
std::vector<glm::dvec3> farthestPoints(const std::vector<glm::dvec3>& points, std::size_t count)
{
    std::vector<glm::dvec3> chosen;
    if (points.empty())
        return chosen;
    std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
    std::size_t next = 0;
    while (chosen.size() < std::min(count, points.size())) {
        chosen.push_back(points[next]);
        std::size_t far = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const glm::dvec3 d = points[i] - chosen.back();
            nearest[i] = std::min(nearest[i], glm::dot(d, d));
            if (nearest[i] > nearest[far])
                far = i;
        }
        next = far;
    }
    return chosen;
}

}  // namespace

namespace {

using Field = SurfaceRegistration::Field;

double kernel(double distance2, double width) { return std::exp(-0.5 * distance2 / (width * width)); }

// The kernel values of a point against the nodes, only those within reach.
struct SparseRow {
    std::vector<std::pair<int, double>> entries;
};

SparseRow kernelRow(const glm::dvec3& p, const std::vector<glm::dvec3>& nodes, double width)
{
    SparseRow row;
    const double reach2 = (kKernelReach * width) * (kKernelReach * width);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
        const glm::dvec3 d = p - nodes[j];
        const double d2 = glm::dot(d, d);
        if (d2 < reach2)
            row.entries.push_back({int(j), kernel(d2, width)});
    }
    return row;
}

// What one level fits to: the guide samples and anchors where the coarser stages put them, and the data.
struct LevelData {
    const MeshIndex& target;
    const std::vector<Sample>& guide;
    const std::vector<Sample>& targetSamples;
    const std::vector<int>& matched;
    std::span<const WeightedPair> anchors;
    Mapped base;                         // guide samples after the coarser stages
    std::vector<glm::dvec3> anchorBase;  // anchors' guide positions after the coarser stages
    double faceSize = 1.0, orientation = 1.0;
};

// The rows of one round's pairs (kept by distance) and anchors, accumulated into the normal equations.
double accumulate(const LevelData& d, const std::vector<Pair>& pairs, const std::vector<SparseRow>& rows,
                  const std::vector<SparseRow>& anchorRows, const RegistrationOptions& options, double rejectFar,
                  std::size_t m, std::vector<double>& h, std::vector<glm::dvec3>& rhs)
{
    std::vector<double> distances;
    for (const Pair& p : pairs)
        distances.push_back(p.distance);
    const double limit = std::max(rejectFar * d.faceSize, options.rejectMedian * median(distances));
    const auto add = [&](const SparseRow& row, const glm::dvec3& r, double w) {
        for (const auto& [j, vj] : row.entries) {
            rhs[std::size_t(j)] += w * vj * r;
            for (const auto& [k, vk] : row.entries)
                h[std::size_t(j) * m + std::size_t(k)] += w * vj * vk;
        }
    };
    double total = 0.0;
    for (const Pair& p : pairs)
        if (p.distance <= limit) {
            add(rows[std::size_t(p.guide)], p.to - d.base.positions[std::size_t(p.guide)], 1.0);
            total += 1.0;
        }
    const double share = options.nonRigidAnchorShare;
    if (!d.anchors.empty() && share > 0.0 && share < 1.0) {
        const double each = total * share / (1.0 - share) / double(d.anchors.size());
        for (std::size_t a = 0; a < d.anchors.size(); ++a)
            add(anchorRows[a], d.anchors[a].to - d.anchorBase[a],
                each * (d.anchors[a].weight < 1.0 ? d.anchors[a].weight : options.heldAnchorFactor));
    }
    return total;
}

Field fitLevel(const LevelData& d, const RegistrationOptions::Level& level, const RegistrationOptions& options)
{
    Field field;
    field.width = level.width * d.faceSize;
    field.nodes = farthestPoints(d.base.positions, std::size_t(std::max(1, level.nodes)));
    const std::size_t m = field.nodes.size();
    field.weights.assign(m, glm::dvec3(0.0));
    std::vector<SparseRow> rows, anchorRows;
    for (const glm::dvec3& p : d.base.positions)
        rows.push_back(kernelRow(p, field.nodes, field.width));
    for (const glm::dvec3& p : d.anchorBase)
        anchorRows.push_back(kernelRow(p, field.nodes, field.width));
    std::vector<double> gram(m * m);
    for (std::size_t j = 0; j < m; ++j)
        for (std::size_t k = 0; k < m; ++k) {
            const glm::dvec3 v = field.nodes[j] - field.nodes[k];
            gram[j * m + k] = kernel(glm::dot(v, v), field.width);
        }
    Mapped current = d.base;
    const int iterations = std::max(1, options.iterationsPerLevel);
    for (int it = 0; it < iterations; ++it) {
        const double t = iterations > 1 ? double(it) / double(iterations - 1) : 1.0;
        const double stiffness = options.stiffStart * std::pow(options.stiffEnd / options.stiffStart, t);
        const std::vector<Pair> pairs =
            pairUp(d.target, d.guide, current, d.targetSamples, &d.matched, d.orientation, options.normalCosine);
        std::vector<double> h(m * m, 0.0);
        std::vector<glm::dvec3> rhs(m, glm::dvec3(0.0));
        const double total = accumulate(d, pairs, rows, anchorRows, options, level.rejectFar, m, h, rhs);
        if (total < double(m) * 0.1)
            break;
        const double lambda = stiffness * total / double(m);
        for (std::size_t i = 0; i < m * m; ++i)
            h[i] += lambda * gram[i];
        for (std::size_t j = 0; j < m; ++j)
            h[j * m + j] += 1e-9 * total;
        if (!solveSpd(h, rhs, m))
            break;
        field.weights = rhs;
        for (std::size_t i = 0; i < current.positions.size(); ++i)
            current.positions[i] = d.base.positions[i] + field.apply(d.base.positions[i]);
    }
    return field;
}

}  // namespace

glm::dvec3 SurfaceRegistration::Field::apply(const glm::dvec3& p) const
{
    glm::dvec3 shift(0.0);
    const double reach2 = (kKernelReach * width) * (kKernelReach * width);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
        const glm::dvec3 d = p - nodes[j];
        const double d2 = glm::dot(d, d);
        if (d2 < reach2)
            shift += weights[j] * kernel(d2, width);
    }
    return shift;
}

glm::dvec3 SurfaceRegistration::apply(const glm::dvec3& guidePoint) const
{
    glm::dvec3 p = applyAffine(guidePoint);
    for (const Field& f : m_fields)
        p += f.apply(p);
    return p;
}

double SurfaceRegistration::residualNear(const glm::dvec3& registered, double radius) const
{
    double sum = 0.0;
    int count = 0;
    const float r2 = float(radius * radius);
    for (std::size_t i = 0; i < m_residualAt.size(); ++i) {
        const glm::vec3 d = m_residualAt[i] - glm::vec3(registered);
        if (glm::dot(d, d) <= r2) {
            sum += double(m_residualOf[i]) * double(m_residualOf[i]);
            ++count;
        }
    }
    return count > 0 ? std::sqrt(sum / count) : -1.0;
}

SurfaceRegistration registerSurfaces(const MeshIndex& guide, const MeshIndex& target, const Similarity& start,
                                     double faceSize, std::span<const WeightedPair> anchors,
                                     const RegistrationOptions& options)
{
    SurfaceRegistration r;
    r.m_linear = start.scale * start.rotation;
    r.m_translation = start.translation;
    const std::vector<Sample> guideSamples =
        sampleModel(guide, options.samples, options.guideSurfaces, options.samplePhase);
    const std::vector<Sample> targetSamples = sampleModel(target, options.samples, {}, options.samplePhase);
    if (guideSamples.size() < 8 || targetSamples.size() < 8 || !(faceSize > 0.0))
        return r;
    std::vector<WeightedPair> held;
    for (const WeightedPair& a : anchors)
        if (a.weight > 0.0 && std::isfinite(glm::dot(a.from, a.from)) && std::isfinite(glm::dot(a.to, a.to)))
            held.push_back({a.from, a.to, std::min(1.0, a.weight)});
    double orientation = 1.0;
    const Affine affine = affineStage(target, guideSamples, targetSamples, start, held, options, orientation);
    r.m_linear = affine.linear;
    r.m_translation = affine.translation;
    r.m_orientation = orientation;
    const std::vector<SurfaceMatch> matches = matchSurfaces(
        guide, target, [&](const glm::dvec3& p) { return affine.apply(p); }, options.guideSurfaces);
    for (const SurfaceMatch& m : matches)
        r.m_matched.push_back(m.target);

    LevelData data{target, guideSamples, targetSamples, r.m_matched, held, mapAffine(guideSamples, affine),
                   {},     faceSize,     orientation};
    for (const WeightedPair& a : held)
        data.anchorBase.push_back(affine.apply(a.from));
    for (const RegistrationOptions::Level& level : options.levels) {
        Field field = fitLevel(data, level, options);
        for (glm::dvec3& p : data.base.positions)
            p += field.apply(p);
        for (glm::dvec3& p : data.anchorBase)
            p += field.apply(p);
        r.m_fields.push_back(std::move(field));
    }
    const std::vector<Pair> last =
        pairUp(target, guideSamples, data.base, targetSamples, &r.m_matched, orientation, options.normalCosine);
    double sum = 0.0;
    for (const Pair& p : last) {
        if (!p.fromGuide)
            continue;
        r.m_residualAt.push_back(glm::vec3(data.base.positions[std::size_t(p.guide)]));
        r.m_residualOf.push_back(float(std::min(p.distance, 0.2 * faceSize)));
        sum += r.m_residualOf.back() * r.m_residualOf.back();
    }
    r.m_residual = r.m_residualOf.empty() ? 0.0 : std::sqrt(sum / double(r.m_residualOf.size()));
    r.m_ok = true;
    return r;
}

}  // namespace fdp::assist
