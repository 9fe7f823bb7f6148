#include "suggest.h"

#include "assist/connected_parts.h"
#include "assist/ear_fit.h"
#include "assist/part_presence.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <optional>
#include <cmath>
#include <future>
#include <map>
#include <unordered_set>

namespace fdp::assist {
namespace {

// Distances at which a confidence factor has fallen to one half, in units of the face size (|3.5 - 2.1|); the
// snap's is what exceeds the mesh's vertex spacing.
constexpr float kHalfSnap = 0.02f;
constexpr float kHalfWarp = 0.08f;
constexpr float kHalfShapeResidual = 0.03f;
// The registration's local residual (within kResidualRadius of the point) and the distance to the nearest
// anchor beyond kNearAnchor.
constexpr float kHalfResidual = 0.03f;
constexpr float kResidualRadius = 0.15f;
constexpr float kNearAnchor = 0.5f;
constexpr float kHalfAnchor = 1.0f;
// A guide vertex has a counterpart on the target within this distance (face sizes), normals within 60 degrees;
// a point whose connected part of the guide has fewer than kAbsentCoverage of its vertices so is absent.
constexpr float kCoveredWithin = 0.025f;
constexpr double kCoveredCosine = 0.5;
constexpr float kAbsentCoverage = 0.5f;
// ... and then only when it claims less than this share of the target, relative to its share of the guide
// (part_presence.h), target vertices within kClaimReach face sizes.
constexpr float kAbsentClaim = 0.5f;
// A point on the target's open edge is cut away when this share of the guide around it (kEdgeReach face sizes)
// lies off the target: a straight cut through the point leaves about half.
constexpr float kEdgeReach = 0.08f;
constexpr float kCutAwayShare = 0.3f;
constexpr float kClaimReach = 0.05f;
// A surface whose votes are at least this share is matched beyond doubt.
constexpr float kSureSurfaceShare = 0.6f;

// Vertices of each model that refine an alignment from accepted points.
constexpr std::size_t kRefineSamples = 800;

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float falloff(float value, float half) { return 1.0f / (1.0f + (value / half) * (value / half)); }

struct GuidePoint {
    FeaturePointId id;
    glm::dvec3 position{0.0};
    int surface = -1;
    int vertex = -1;
};

// Where a point of a file lies on `model`: at its vertex when the model has it, else at the stored position.
glm::dvec3 positionOn(const MeshIndex& model, const FeaturePoint& p)
{
    const VertexRef v{p.surface, p.vertex};
    if (model.contains(v))
        return glm::dvec3(model.position(v));
    return {p.position.x, p.position.y, p.position.z};
}

float guideFaceSize(const std::vector<GuidePoint>& points, const MeshIndex& guide)
{
    const auto find = [&](FeaturePointId id) {
        return std::find_if(points.begin(), points.end(), [&](const GuidePoint& g) { return g.id == id; });
    };
    const auto pupil = find({3, 5}), chin = find({2, 1});
    if (pupil != points.end() && chin != points.end()) {
        const double d = glm::length(pupil->position - chin->position);
        if (d > 0.0)
            return float(d);
    }
    return 0.5f * guide.diagonal();  // a head's eye-to-chin distance is about half its bounding diagonal
}

}  // namespace

FeaturePoint Suggestion::toFeaturePoint() const
{
    return {id.group, id.index, {position.x, position.y, position.z}, vertex.surface, vertex.vertex};
}

const Suggestion* Suggestions::find(FeaturePointId id) const
{
    const auto it = std::find_if(points.begin(), points.end(), [&](const Suggestion& s) { return s.id == id; });
    return it == points.end() ? nullptr : &*it;
}

std::size_t Suggestions::lowConfidenceCount() const
{
    return std::size_t(
        std::count_if(points.begin(), points.end(), [](const Suggestion& s) { return s.lowConfidence; }));
}

struct SuggestionEngine::State {
    State(const GuideFace& g, const ModelGeometry& t)
        : guide(g), target(t), guideIndex(guide.geometry), targetIndex(target)
    {
        for (const FeaturePoint& p : guide.points.points) {
            const FeaturePointInfo* info = findFeaturePoint(p.id());
            const glm::dvec3 position = positionOn(guideIndex, p);
            if (!info || !info->standard || !finite(position))
                continue;
            const bool onModel = guideIndex.contains({p.surface, p.vertex});
            guidePoints.push_back({p.id(), position, onModel ? p.surface : -1, onModel ? p.vertex : -1});
        }
        std::sort(guidePoints.begin(), guidePoints.end(),
                  [](const GuidePoint& a, const GuidePoint& b) { return a.id < b.id; });
        faceSize = guideFaceSize(guidePoints, guideIndex);
        components = connectedParts(guide.geometry);
        guideSamples = guideIndex.sample(kRefineSamples);
        targetSamples = targetIndex.sample(kRefineSamples);
    }

    // Copies (views and the guide's points), so the caller's GuideFace and ModelGeometry may be temporaries; the
    // indexes below refer to these.
    const GuideFace guide;
    const ModelGeometry target;
    MeshIndex guideIndex;
    MeshIndex targetIndex;
    std::vector<GuidePoint> guidePoints;
    float faceSize = 0.0f;                               // in guide units
    std::vector<glm::vec3> guideSamples, targetSamples;  // for refining an alignment from accepted points
    std::once_flag shapeOnce;
    ShapeAlignment shape;
    // Per guide surface, per vertex, its connected part (an ear is a part of the skin of its own).
    std::vector<std::vector<int>> components;
};

SuggestionEngine::SuggestionEngine(const GuideFace& guide, const ModelGeometry& target)
    : m_state(std::make_unique<State>(guide, target))
{}

SuggestionEngine::~SuggestionEngine() = default;

const MeshIndex& SuggestionEngine::target() const { return m_state->targetIndex; }
const MeshIndex& SuggestionEngine::guide() const { return m_state->guideIndex; }
const GuideFace& SuggestionEngine::guideFace() const { return m_state->guide; }

const ShapeAlignment& SuggestionEngine::shapeAlignment() const
{
    std::call_once(m_state->shapeOnce,
                   [this] { m_state->shape = alignShapes(m_state->guideIndex, m_state->targetIndex); });
    return m_state->shape;
}

Suggestions SuggestionEngine::suggest(const FdpFile& accepted, const SuggestOptions& options) const
{
    return suggest(accepted, {}, options);
}

namespace {

// The anchor pairs of a suggestion (accepted points at weight 1, weighted anchors), and what they hold.
struct AnchorSet {
    std::vector<WeightedPair> pairs;
    std::vector<FeaturePointId> acceptedIds;
    std::unordered_set<VertexRef> used;  // target vertices held by accepted points
};

const GuidePoint* findGuide(const std::vector<GuidePoint>& points, FeaturePointId id)
{
    const auto g = std::lower_bound(points.begin(), points.end(), id,
                                    [](const GuidePoint& p, FeaturePointId i) { return p.id < i; });
    return g != points.end() && g->id == id ? &*g : nullptr;
}

AnchorSet anchorsOf(const MeshIndex& target, const std::vector<GuidePoint>& guide, const FdpFile& accepted,
                    std::span<const WeightedAnchor> weighted)
{
    AnchorSet a;
    for (const FeaturePoint& p : accepted.points) {
        a.acceptedIds.push_back(p.id());
        if (target.contains({p.surface, p.vertex}))
            a.used.insert({p.surface, p.vertex});
        const GuidePoint* g = findGuide(guide, p.id());
        const glm::dvec3 to = positionOn(target, p);
        if (g && finite(to))
            a.pairs.push_back({g->position, to, 1.0});
    }
    for (const WeightedAnchor& w : weighted) {
        const GuidePoint* g = findGuide(guide, w.id);
        const glm::dvec3 to(w.position);
        if (!g || !finite(to) || !(w.weight > 0.0) ||
            std::find(a.acceptedIds.begin(), a.acceptedIds.end(), w.id) != a.acceptedIds.end())
            continue;
        a.pairs.push_back({g->position, to, std::min(1.0, w.weight)});
    }
    return a;
}

// The similarity from the anchors (3 or more, weighted) refined by ICP, else from the shapes alone. False
// when neither can be had.
bool align(const SuggestionEngine& engine, const std::vector<glm::vec3>& guideSamples,
           const std::vector<glm::vec3>& targetSamples, const std::vector<WeightedPair>& pairs,
           const SuggestOptions& options, Suggestions& result, double& shapeResidual)
{
    std::vector<glm::dvec3> from, to;
    std::vector<double> weights;
    double weightSum = 0.0;
    for (const WeightedPair& p : pairs) {
        from.push_back(p.from);
        to.push_back(p.to);
        weights.push_back(p.weight);
        weightSum += p.weight;
    }
    if (std::optional<Similarity> fitted = fitSimilarity(from, to, weights)) {
        result.alignment = *fitted;
        result.alignedFrom = AlignmentSource::AcceptedPoints;
        if (options.refineIterations > 0) {
            // The accepted points say little about the parts far from them (ears, skull): the shapes do.
            const double share = options.acceptedShare * weightSum / double(pairs.size());
            const ShapeAlignment refined = refineAlignment(engine.guide(), engine.target(), guideSamples, targetSamples,
                                                           *fitted, options.refineIterations, {from, to, share});
            if (refined.ok)
                result.alignment = refined.transform;
        }
        return true;
    }
    const ShapeAlignment& shape = engine.shapeAlignment();
    if (!shape.ok)
        return false;
    result.alignment = shape.transform;
    result.alignedFrom = AlignmentSource::Shapes;
    shapeResidual = shape.residual;
    return true;
}

struct Pending {
    const GuidePoint* guide;
    glm::dvec3 aligned, predicted;
    int surface;  // on the target; -1: any
    float match;
    float firstDistance;             // to the nearest vertex not held by an accepted point
    float anchorDistance, residual;  // Suggestion's, in face sizes
};

// The share of a connected part of a guide surface (about 64 of its vertices) that the registration laid onto
// the target: within kCoveredWithin face sizes of a target surface, normals agreeing. An ear of the guide over
// a target without ears lies partly near the side of the head, but facing the wrong way or too far off.
float coverage(const MeshIndex& guide, const std::vector<int>& parts, int surface, int part, const MeshIndex& target,
               const SurfaceRegistration& registration, const std::function<glm::dvec3(const glm::dvec3&)>& map,
               float size)
{
    std::vector<int> vertices;
    for (std::size_t v = 0; v < parts.size(); ++v)
        if (parts[v] == part && guide.contains({surface, int(v)}))
            vertices.push_back(int(v));
    if (vertices.empty())
        return 1.0f;
    const glm::dmat3 normalMap = glm::transpose(glm::inverse(registration.affineLinear()));
    const std::size_t step = std::max<std::size_t>(1, vertices.size() / 64);
    int covered = 0, count = 0;
    for (std::size_t i = step / 2; i < vertices.size(); i += step, ++count) {
        const VertexRef g{surface, vertices[i]};
        const glm::vec3 q(map(glm::dvec3(guide.position(g))));
        const VertexRef t = target.nearest(q);
        if (t.surface < 0 || target.surfaceDistance(t.surface, t.vertex, q) > kCoveredWithin * size)
            continue;
        const glm::dvec3 n = normalMap * glm::dvec3(guide.normal(g)), m(target.normal(t));
        const double lengths = glm::length(n) * glm::length(m);
        if (lengths == 0.0 || registration.orientation() * glm::dot(n, m) >= kCoveredCosine * lengths)
            ++covered;
    }
    return count > 0 ? float(covered) / float(count) : 1.0f;
}

// True (and the point listed in result.absent) when no target surface lies near the registered point, or the
// part of the guide it lies on found no counterpart (`covered` below kAbsentCoverage), or it lies on an open
// edge of the target where the guide's surface goes on (a face mask cut through the point's place; the mouth's
// rim is an edge of both).
bool isAbsent(const Pending& p, const MeshIndex& guide, const MeshIndex& target,
              const std::function<glm::dvec3(const glm::dvec3&)>& map, const SuggestOptions& options, float covered,
              Suggestions& result)
{
    if (covered < kAbsentCoverage) {
        result.absent.push_back(
            {p.guide->id, glm::vec3(p.predicted), -1.0f, "its part of the guide has no counterpart"});
        return true;
    }
    // Where the registration put it, before the warp: a misplaced anchor bends the warp, not the target.
    const glm::vec3 q(p.aligned);
    const VertexRef v = target.nearest(q);
    if (v.surface < 0)
        return false;
    float distance = target.surfaceDistance(v.surface, v.vertex, q);
    // The nearest vertex's surface need not be the nearest surface (a hair cap over the skin).
    for (int t : target.surfacesWithin(q, distance))
        if (t != v.surface)
            if (const VertexRef w = target.nearestOn(t, q); w.surface >= 0)
                distance = std::min(distance, target.surfaceDistance(t, w.vertex, q));
    const float size = result.faceSize > 0.0f ? result.faceSize : 1.0f;
    if (distance / size <= options.absentBeyond) {
        if (!target.onBorder(v) || p.guide->surface < 0 || guide.onBorder({p.guide->surface, p.guide->vertex}) ||
            shareOffTarget(guide, {p.guide->surface, p.guide->vertex}, target, map, kEdgeReach * size,
                           kCoveredWithin * size) < kCutAwayShare)
            return false;
        result.absent.push_back(
            {p.guide->id, q, distance / size, "on the model's open edge, the guide goes on past it"});
        return true;
    }
    result.absent.push_back({p.guide->id, q, distance / size, "no target surface near its place"});
    return true;
}

// The point's target surface, its first snap distance, and what the registration says about it.
void prepare(Pending& p, const MeshIndex& target, const AnchorSet& anchors, const Suggestions& result,
             const SurfaceRegistration& registration)
{
    const GuidePoint* g = p.guide;
    if (g->surface >= 0 && result.surfaces[std::size_t(g->surface)].target >= 0) {
        p.surface = result.surfaces[std::size_t(g->surface)].target;
        p.match = result.surfaces[std::size_t(g->surface)].score;
    } else {
        p.match = 0.5f;  // a point only at a position: its surface is whatever lies nearest
    }
    const auto& used = anchors.used;
    if (p.surface >= 0)
        target.nearestOn(
            p.surface, glm::vec3(p.predicted),
            [&used, &p](int v) {
                return !used.contains({p.surface, v});
            },
            &p.firstDistance);
    else
        target.nearest(glm::vec3(p.predicted), &p.firstDistance);
    const float size = result.faceSize > 0.0f ? result.faceSize : 1.0f;
    for (const WeightedPair& a : anchors.pairs) {
        const float d = float(glm::length(a.to - p.predicted)) / size;
        if (p.anchorDistance < 0.0f || d < p.anchorDistance)
            p.anchorDistance = d;
    }
    if (result.registered) {
        const double r = registration.residualNear(p.predicted, kResidualRadius * size);
        p.residual = r < 0.0 ? -1.0f : float(r) / size;
    }
}

// The confidence of a snapped suggestion, and the factor that lowered it most.
void rate(Suggestion& out, const Pending& p, float excessSnap, float alignFactor, const SuggestOptions& options)
{
    // Far from every anchor is a doubt only as far as the surfaces there do not confirm the fit: where the
    // registered guide lies on the target (residual under a third of its half), it counts at most 0.3 against.
    float far = p.anchorDistance < 0.0f ? 1.0f : falloff(std::max(0.0f, p.anchorDistance - kNearAnchor), kHalfAnchor);
    if (p.residual >= 0.0f && p.residual < kHalfResidual / 3.0f)
        far = std::max(far, 0.7f);
    const std::pair<float, Doubt> factors[] = {
        {std::min(1.0f, p.match / kSureSurfaceShare), Doubt::SurfaceMatch},
        {falloff(excessSnap, kHalfSnap), Doubt::Snap},
        {falloff(out.warpShift, kHalfWarp), Doubt::WarpShift},
        {alignFactor, Doubt::ShapeResidual},
        {far, Doubt::FarFromAnchors},
        {p.residual < 0.0f ? 1.0f : falloff(p.residual, kHalfResidual), Doubt::SurfaceMismatch},
        {out.vertexShared ? 0.5f : 1.0f, Doubt::VertexShared},
    };
    out.confidence = 1.0f;
    float lowest = 2.0f;
    for (const auto& [value, doubt] : factors) {
        out.confidence *= value;
        if (value < lowest) {
            lowest = value;
            out.doubt = doubt;
        }
    }
    out.lowConfidence = out.confidence < options.lowConfidenceBelow;
    if (!out.lowConfidence)
        out.doubt = Doubt::None;
}

// Snaps each point to the nearest free vertex of its surface, the surest first, and rates it.
void snap(std::vector<Pending>& pending, const MeshIndex& target, std::unordered_set<VertexRef>& used,
          const SuggestOptions& options, double shapeResidual, Suggestions& result)
{
    // The surest snaps choose first, so two points that want one vertex leave it to the closer one.
    std::sort(pending.begin(), pending.end(),
              [](const Pending& a, const Pending& b) { return a.firstDistance < b.firstDistance; });
    const float size = result.faceSize > 0.0f ? result.faceSize : 1.0f;
    const float alignFactor =
        result.alignedFrom == AlignmentSource::Shapes ? falloff(float(shapeResidual) / size, kHalfShapeResidual) : 1.0f;
    for (const Pending& p : pending) {
        Suggestion out;
        out.id = p.guide->id;
        out.predicted = glm::vec3(p.predicted);
        const glm::vec3 q(p.predicted);
        float distance = 0.0f;
        VertexRef v;
        if (p.surface >= 0) {
            v = target.nearestOn(
                p.surface, q,
                [&](int vertex) {
                    return !used.contains({p.surface, vertex});
                },
                &distance);
            if (v.surface < 0) {
                v = target.nearestOn(p.surface, q, {}, &distance);
                out.vertexShared = true;
            }
        } else {
            v = target.nearest(q, &distance);
            out.vertexShared = used.contains(v);
        }
        if (v.surface < 0)
            continue;
        used.insert(v);
        out.vertex = v;
        out.position = target.position(v);
        out.warpShift = float(glm::length(p.predicted - p.aligned)) / size;
        out.snapDistance = distance / size;
        out.surfaceMatch = p.match;
        out.anchorDistance = p.anchorDistance;
        out.surfaceResidual = p.residual;
        // Up to one vertex spacing is what any snap costs on that mesh; only the rest speaks against the point.
        const float excessSnap = std::max(0.0f, distance - target.spacing(v.surface)) / size;
        rate(out, p, excessSnap, alignFactor, options);
        result.points.push_back(out);
    }
    std::sort(result.points.begin(), result.points.end(),
              [](const Suggestion& a, const Suggestion& b) { return a.id < b.id; });
}

using PointMap = std::function<glm::dvec3(const glm::dvec3&)>;

// Every surface that holds guide points, in the order of their first point.
std::vector<int> guideSurfacesOf(const std::vector<GuidePoint>& points)
{
    std::vector<int> surfaces;
    for (const GuidePoint& g : points)
        if (g.surface >= 0 && std::find(surfaces.begin(), surfaces.end(), g.surface) == surfaces.end())
            surfaces.push_back(g.surface);
    return surfaces;
}

// The warp that takes the aligned accepted points (weight 1) exactly onto theirs; sets result.warpPairs. After a
// registration the warp only mends what is left at the exact anchors, near them: the registration is right away
// from them (a thin-plate spline carried three given points' leftovers over the whole head).
Warp correctionWarp(const AnchorSet& anchors, const PointMap& aligned, const SuggestOptions& options,
                    Suggestions& result)
{
    std::vector<glm::dvec3> alignedFrom, to;
    for (const WeightedPair& p : anchors.pairs)
        if (p.weight >= 1.0) {
            alignedFrom.push_back(aligned(p.from));
            to.push_back(p.to);
        }
    WarpOptions warpOptions = options.warp;
    if (result.registered && options.correctionWidth > 0.0f)
        warpOptions.localWidth = double(options.correctionWidth * result.faceSize);
    Warp warp(alignedFrom, to, warpOptions);
    result.warpPairs = int(alignedFrom.size());
    return warp;
}

// The coverage of each connected part of the guide that a point lies on, computed once per part.
class PartCoverages {
public:
    PartCoverages(const MeshIndex& guide, const std::vector<std::vector<int>>& components,
                  const std::vector<int>& guideSurfaces, const MeshIndex& target,
                  const SurfaceRegistration& registration, const PointMap& aligned, float faceSize)
        : m_guide(guide), m_components(components), m_guideSurfaces(guideSurfaces), m_target(target),
          m_registration(registration), m_aligned(aligned), m_faceSize(faceSize)
    {}

    // 1 for a point only at a position.
    float of(const GuidePoint& g)
    {
        if (g.surface < 0)
            return 1.0f;
        const std::pair<int, int> part{g.surface, m_components[std::size_t(g.surface)][std::size_t(g.vertex)]};
        auto it = m_coverages.find(part);
        if (it == m_coverages.end())
            it = m_coverages
                     .emplace(part, coverage(m_guide, m_components[std::size_t(part.first)], part.first, part.second,
                                             m_target, m_registration, m_aligned, m_faceSize))
                     .first;
        float covered = it->second;
        // Few of the part's vertices found the target's surface: it may be missing there, or only shaped
        // otherwise (another ear, a tongue fitted loosely). The target's side decides.
        if (covered < kAbsentCoverage) {
            if (!m_presence)
                m_presence.emplace(m_guide, m_components, m_guideSurfaces, m_target, m_aligned,
                                   kClaimReach * m_faceSize);
            if (m_presence->ratio(part.first, part.second) >= kAbsentClaim)
                covered = 1.0f;
        }
        return covered;
    }

private:
    const MeshIndex& m_guide;
    const std::vector<std::vector<int>>& m_components;
    const std::vector<int>& m_guideSurfaces;
    const MeshIndex& m_target;
    const SurfaceRegistration& m_registration;
    const PointMap& m_aligned;
    const float m_faceSize;
    std::map<std::pair<int, int>, float> m_coverages;  // per (guide surface, connected part)
    std::optional<PartPresence> m_presence;            // made when a part's coverage is in doubt
};

bool contains(const std::vector<FeaturePointId>& ids, FeaturePointId id)
{
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

Suggestions SuggestionEngine::suggest(const FdpFile& accepted, std::span<const WeightedAnchor> weighted,
                                      const SuggestOptions& options) const
{
    const State& s = *m_state;
    Suggestions result;
    if (s.targetIndex.vertexCount() == 0 || s.guidePoints.empty())
        return result;
    AnchorSet anchors = anchorsOf(s.targetIndex, s.guidePoints, accepted, weighted);
    double shapeResidual = 0.0;
    if (!align(*this, s.guideSamples, s.targetSamples, anchors.pairs, options, result, shapeResidual))
        return result;
    result.faceSize = float(s.faceSize * result.alignment.scale);

    // Every surface that holds guide points takes part, so one whose points are all accepted still claims its
    // target surface.
    const std::vector<int> guideSurfaces = guideSurfacesOf(s.guidePoints);
    SurfaceRegistration registration;
    std::vector<SurfaceRegistration> more;  // the ensemble's other runs
    if (options.registerSurfaces) {
        RegistrationOptions ro = options.registration;
        ro.guideSurfaces = guideSurfaces;
        const int runs = std::max(1, options.registrationRuns);
        const auto run = [&](int k) {
            RegistrationOptions phased = ro;
            if (runs > 1)
                phased.samplePhase = (double(k) + 0.5) / double(runs);
            return registerSurfaces(s.guideIndex, s.targetIndex, result.alignment, result.faceSize, anchors.pairs,
                                    phased);
        };
        std::vector<std::future<SurfaceRegistration>> others;
        for (int k = 1; k < runs; ++k)
            others.push_back(std::async(std::launch::async, run, k));
        registration = run(0);
        for (auto& f : others)
            if (SurfaceRegistration r = f.get(); r.ok())
                more.push_back(std::move(r));
        result.registered = registration.ok();
    }
    const PointMap aligned = [&](const glm::dvec3& p) {
        if (!result.registered)
            return result.alignment.apply(p);
        glm::dvec3 sum = registration.apply(p);
        for (const SurfaceRegistration& r : more)
            sum += r.apply(p);
        return sum / double(1 + more.size());
    };
    const Warp warp = correctionWarp(anchors, aligned, options, result);
    const auto map = [&](const glm::dvec3& p) { return warp.apply(aligned(p)); };
    result.surfaces = matchSurfaces(s.guideIndex, s.targetIndex, map, guideSurfaces);

    std::vector<Pending> pending;
    PartCoverages coverages(s.guideIndex, s.components, guideSurfaces, s.targetIndex, registration, aligned,
                            result.faceSize);
    const EarFitInput earInput{s.guideIndex, s.guide.points,  s.components,    s.targetIndex,         registration,
                               aligned,      result.surfaces, result.faceSize, result.alignment.scale};
    EarFits ears(earInput, anchors.acceptedIds, options.earFit);  // ear_fit.h, after the absence test
    for (const GuidePoint& g : s.guidePoints) {
        if (contains(anchors.acceptedIds, g.id) || (!options.only.empty() && !contains(options.only, g.id)))
            continue;
        Pending p{&g, aligned(g.position), {}, -1, 0.0f, 0.0f, -1.0f, -1.0f};
        p.predicted = warp.apply(p.aligned);
        if (result.registered && isAbsent(p, s.guideIndex, s.targetIndex, aligned, options, coverages.of(g), result))
            continue;
        if (result.registered && g.id.group == 10)
            p.predicted = warp.apply(p.aligned = ears.refine(g.id, p.aligned));
        prepare(p, s.targetIndex, anchors, result, registration);
        pending.push_back(p);
    }
    snap(pending, s.targetIndex, anchors.used, options, shapeResidual, result);
    return result;
}

Suggestions suggest(const GuideFace& guide, const ModelGeometry& target, const FdpFile& accepted,
                    const SuggestOptions& options)
{
    return SuggestionEngine(guide, target).suggest(accepted, options);
}

}  // namespace fdp::assist
