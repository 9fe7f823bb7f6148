#include "suggest.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

namespace fdp::assist {
namespace {

// Distances at which a confidence factor has fallen to one half, in units of the face size (|3.5 - 2.1|); the
// snap's is what exceeds the mesh's vertex spacing.
constexpr float kHalfSnap = 0.02f;
constexpr float kHalfWarp = 0.08f;
constexpr float kHalfShapeResidual = 0.03f;
// A surface whose votes are at least this share is matched beyond doubt.
constexpr float kSureSurfaceShare = 0.6f;

// Vertices of each model that refine an alignment from accepted points.
constexpr std::size_t kRefineSamples = 800;

bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float falloff(float value, float half) { return 1.0f / (1.0f + (value / half) * (value / half)); }

std::int64_t key(const VertexRef& v) { return (std::int64_t(v.surface) << 32) | std::uint32_t(v.vertex); }

struct GuidePoint {
    FeaturePointId id;
    glm::dvec3 position{0.0};
    int surface = -1;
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
            guidePoints.push_back({p.id(), position, onModel ? p.surface : -1});
        }
        std::sort(guidePoints.begin(), guidePoints.end(),
                  [](const GuidePoint& a, const GuidePoint& b) { return a.id < b.id; });
        faceSize = guideFaceSize(guidePoints, guideIndex);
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
    const State& s = *m_state;
    Suggestions result;
    if (s.targetIndex.vertexCount() == 0 || s.guidePoints.empty())
        return result;

    // The accepted pairs (guide position, target position) and the vertices they hold.
    std::vector<glm::dvec3> from, to;
    std::unordered_set<std::int64_t> used;
    std::vector<FeaturePointId> acceptedIds;
    for (const FeaturePoint& p : accepted.points) {
        acceptedIds.push_back(p.id());
        if (s.targetIndex.contains({p.surface, p.vertex}))
            used.insert(key({p.surface, p.vertex}));
        const auto g = std::find_if(s.guidePoints.begin(), s.guidePoints.end(),
                                    [&](const GuidePoint& gp) { return gp.id == p.id(); });
        const glm::dvec3 target = positionOn(s.targetIndex, p);
        if (g == s.guidePoints.end() || !finite(target))
            continue;
        from.push_back(g->position);
        to.push_back(target);
    }

    double shapeResidual = 0.0;
    if (std::optional<Similarity> fitted = fitSimilarity(from, to)) {
        result.alignment = *fitted;
        result.alignedFrom = AlignmentSource::AcceptedPoints;
        if (options.refineIterations > 0) {
            // The accepted points say little about the parts far from them (ears, skull): the shapes do.
            const ShapeAlignment refined =
                refineAlignment(s.guideIndex, s.targetIndex, s.guideSamples, s.targetSamples, *fitted,
                                options.refineIterations, {from, to, options.acceptedShare});
            if (refined.ok)
                result.alignment = refined.transform;
        }
    } else {
        const ShapeAlignment& shape = shapeAlignment();
        if (!shape.ok)
            return result;
        result.alignment = shape.transform;
        result.alignedFrom = AlignmentSource::Shapes;
        shapeResidual = shape.residual;
    }
    result.faceSize = float(s.faceSize * result.alignment.scale);
    std::vector<glm::dvec3> alignedFrom(from.size());
    for (std::size_t i = 0; i < from.size(); ++i)
        alignedFrom[i] = result.alignment.apply(from[i]);
    const Warp warp(alignedFrom, to, options.warp);
    result.warpPairs = int(from.size());
    const auto map = [&](const glm::dvec3& p) { return warp.apply(result.alignment.apply(p)); };

    // The guide points to suggest, and the guide surfaces they lie on.
    std::vector<const GuidePoint*> wanted;
    std::vector<int> guideSurfaces;
    for (const GuidePoint& g : s.guidePoints) {
        if (std::find(acceptedIds.begin(), acceptedIds.end(), g.id) != acceptedIds.end())
            continue;
        if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), g.id) == options.only.end())
            continue;
        wanted.push_back(&g);
    }
    // Every surface that holds guide points takes part, so one whose points are all accepted still claims its
    // target surface.
    for (const GuidePoint& g : s.guidePoints)
        if (g.surface >= 0 && std::find(guideSurfaces.begin(), guideSurfaces.end(), g.surface) == guideSurfaces.end())
            guideSurfaces.push_back(g.surface);
    result.surfaces = matchSurfaces(s.guideIndex, s.targetIndex, map, guideSurfaces);

    struct Pending {
        const GuidePoint* guide;
        glm::dvec3 aligned, predicted;
        int surface;  // on the target; -1: any
        float match;
        float firstDistance;  // to the nearest vertex not held by an accepted point
    };
    std::vector<Pending> pending;
    for (const GuidePoint* g : wanted) {
        Pending p{g, result.alignment.apply(g->position), {}, -1, 0.0f, 0.0f};
        p.predicted = warp.apply(p.aligned);
        if (g->surface >= 0 && result.surfaces[std::size_t(g->surface)].target >= 0) {
            p.surface = result.surfaces[std::size_t(g->surface)].target;
            p.match = result.surfaces[std::size_t(g->surface)].score;
        } else {
            p.match = 0.5f;  // a point only at a position: its surface is whatever lies nearest
        }
        const auto free = [&](int surface) {
            return [&used, surface](int v) { return !used.contains(key({surface, v})); };
        };
        if (p.surface >= 0)
            s.targetIndex.nearestOn(p.surface, glm::vec3(p.predicted), free(p.surface), &p.firstDistance);
        else
            s.targetIndex.nearest(glm::vec3(p.predicted), &p.firstDistance);
        pending.push_back(p);
    }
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
            v = s.targetIndex.nearestOn(
                p.surface, q,
                [&](int vertex) {
                    return !used.contains(key({p.surface, vertex}));
                },
                &distance);
            if (v.surface < 0) {
                v = s.targetIndex.nearestOn(p.surface, q, {}, &distance);
                out.vertexShared = true;
            }
        } else {
            v = s.targetIndex.nearest(q, &distance);
            out.vertexShared = used.contains(key(v));
        }
        if (v.surface < 0)
            continue;
        used.insert(key(v));
        out.vertex = v;
        out.position = s.targetIndex.position(v);
        out.warpShift = float(glm::length(p.predicted - p.aligned)) / size;
        out.snapDistance = distance / size;
        // Up to one vertex spacing is what any snap costs on that mesh; only the rest speaks against the point.
        const float excessSnap = std::max(0.0f, distance - s.targetIndex.spacing(v.surface)) / size;
        out.surfaceMatch = p.match;
        out.confidence = std::min(1.0f, p.match / kSureSurfaceShare) * falloff(excessSnap, kHalfSnap) *
                         falloff(out.warpShift, kHalfWarp) * alignFactor * (out.vertexShared ? 0.5f : 1.0f);
        out.lowConfidence = out.confidence < options.lowConfidenceBelow;
        result.points.push_back(out);
    }
    std::sort(result.points.begin(), result.points.end(),
              [](const Suggestion& a, const Suggestion& b) { return a.id < b.id; });
    return result;
}

Suggestions suggest(const GuideFace& guide, const ModelGeometry& target, const FdpFile& accepted,
                    const SuggestOptions& options)
{
    return SuggestionEngine(guide, target).suggest(accepted, options);
}

}  // namespace fdp::assist
