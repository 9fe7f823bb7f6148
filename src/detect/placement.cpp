#include "placement.h"

#include "assist/similarity.h"
#include "detect/eyeball_pupil.h"
#include "detect/tongue_points.h"
#include "assist/surface_matching.h"
#include "detect/feature_refinement.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace fdp::detect {

namespace {

// How far (face sizes) the eyeball's pupil may lie from where the guide put it: an eye's radius.
constexpr float kPupilReach = 0.12f;

// How sure the detector was of the face: about 0.5 at its threshold, near 1 for a clear face.
float scoreFactor(double score) { return float(std::clamp(0.55 + 0.35 * score, 0.3, 1.0)); }

// The eyeball vertex the ray through the eye's centre meets first: the pupil, behind the lids that the depth
// buffer saw.
VertexRef pupilVertex(const assist::MeshIndex& target, int surface, const render::Ray& ray)
{
    const ModelGeometry& model = target.model();
    if (surface < 0 || std::size_t(surface) >= model.size())
        return {};
    const auto positions = model[std::size_t(surface)].positions;
    const float reach = 1.5f * std::max(target.spacing(surface), 1e-6f);
    VertexRef best{-1, -1}, closest{-1, -1};
    float bestT = INFINITY, closestD = INFINITY;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3 d = positions[v] - ray.origin;
        const float t = glm::dot(d, ray.direction);
        const float off = glm::length(d - t * ray.direction);
        if (off < closestD) {
            closestD = off;
            closest = {surface, int(v)};
        }
        if (off <= reach && t < bestT) {
            bestT = t;
            best = {surface, int(v)};
        }
    }
    return best.surface >= 0 ? best : closest;
}

struct Anchor {
    const LandmarkHit* hit;
    int guideSurface = -1;
    glm::dvec3 guidePosition{0.0};
};

}  // namespace

FdpFile Placement::toFdpFile() const
{
    FdpFile file;
    for (const PlacedPoint& p : points)
        file.points.push_back(p.point);
    return file;
}

const PlacedPoint* Placement::find(FeaturePointId id) const
{
    const auto it =
        std::find_if(points.begin(), points.end(), [&](const PlacedPoint& p) { return p.point.id() == id; });
    return it == points.end() ? nullptr : &*it;
}

namespace {

// The landmarks that anchor, with their guide counterparts.
std::vector<Anchor> anchorsOf(const assist::SuggestionEngine& engine, const FaceSearch& search, const FdpFile& given,
                              const PlacementOptions& options)
{
    std::vector<Anchor> anchors;
    for (const LandmarkHit& hit : search.hits) {
        if (given.find(hit.id) || tagWeight(hit.tag) < options.anchorWeight)
            continue;
        const FeaturePoint* g = engine.guideFace().points.find(hit.id);
        if (!g)
            continue;
        Anchor a{&hit, g->surface, {g->position.x, g->position.y, g->position.z}};
        if (engine.guide().contains({g->surface, g->vertex}))
            a.guidePosition = glm::dvec3(engine.guide().position({g->surface, g->vertex}));
        else
            a.guideSurface = -1;
        anchors.push_back(a);
    }
    return anchors;
}

// The anchors on the mesh, weighted: a similarity through them decides which target surface each guide surface is;
// pupils go onto the eyeballs, the rest onto their matched surfaces.
std::vector<assist::WeightedAnchor> weightedAnchors(const assist::SuggestionEngine& engine, const FaceSearch& search,
                                                    const std::vector<Anchor>& anchors, const PlacementOptions& options)
{
    const assist::MeshIndex& target = engine.target();
    std::vector<glm::dvec3> from, to;
    std::vector<int> wanted;
    for (const Anchor& a : anchors) {
        from.push_back(a.guidePosition);
        to.push_back(glm::dvec3(a.hit->position));
        if (a.guideSurface >= 0 && std::find(wanted.begin(), wanted.end(), a.guideSurface) == wanted.end())
            wanted.push_back(a.guideSurface);
    }
    std::vector<assist::SurfaceMatch> surfaces;
    if (const std::optional<assist::Similarity> s = assist::fitSimilarity(from, to))
        surfaces = assist::matchSurfaces(
            engine.guide(), target, [&](const glm::dvec3& p) { return s->apply(p); }, wanted);
    std::vector<assist::WeightedAnchor> weighted;
    for (const Anchor& a : anchors) {
        const int surface = a.guideSurface >= 0 && std::size_t(a.guideSurface) < surfaces.size()
                                ? surfaces[std::size_t(a.guideSurface)].target
                                : -1;
        glm::vec3 at = a.hit->position;
        if (a.hit->pupil && surface >= 0)
            if (const VertexRef v = pupilVertex(target, surface, a.hit->ray); v.surface >= 0)
                at = target.position(v);
        if (surface >= 0 && !a.hit->pupil)
            if (const VertexRef v = target.nearestOn(surface, at); v.surface >= 0)
                at = target.position(v);
        const double weight = options.landmarkWeight * tagWeight(a.hit->tag) * scoreFactor(search.face.score) *
                              (a.hit->offSilhouette ? 0.7 : 1.0);
        weighted.push_back({a.hit->id, at, weight});
    }
    return weighted;
}

// A pupil (3.5/3.6) the guide put on its eye surface goes to the centre of that eye's iris, behind a cornea shell
// the snap may have found first (eyeball_pupil.h).
void putPupilOnEyeball(PlacedPoint& p, const assist::MeshIndex& target, const FaceSearch& search, float faceSize)
{
    if (p.point.id() != FeaturePointId{3, 5} && p.point.id() != FeaturePointId{3, 6})
        return;
    const glm::vec3 at(p.point.position.x, p.point.position.y, p.point.position.z);
    const VertexRef v = eyeballPupil(target, p.point.surface, at, search.front, kPupilReach * faceSize);
    if (v.surface < 0 || v.vertex == p.point.vertex)
        return;
    const glm::vec3 q = target.position(v);
    p.point.position = {q.x, q.y, q.z};
    p.point.vertex = v.vertex;
    p.source = PointSource::Geometry;
    p.reason += ", on the eyeball behind the cornea";
}

std::optional<glm::vec3> positionOf(const FdpFile& file, FeaturePointId id)
{
    const FeaturePoint* p = file.find(id);
    return p ? std::optional<glm::vec3>(glm::vec3(p->position.x, p->position.y, p->position.z)) : std::nullopt;
}

// How far behind the tip 6.1 the guide's 6.2 lies, in face sizes; 0 when the guide lacks a point.
float guideTongueDepth(const FdpFile& guide)
{
    const FeaturePoint *tip = guide.find({6, 1}), *middle = guide.find({6, 2});
    const float size = meanFaceSize(positionOf(guide, {3, 5}), positionOf(guide, {3, 6}), positionOf(guide, {2, 1}));
    if (!tip || !middle || !(size > 0.0f))
        return 0.0f;
    return float(tip->position.z - middle->position.z) / size;  // the guide looks along +z
}

}  // namespace

Placement placePoints(const assist::SuggestionEngine& engine, const FaceSearch& search, const FdpFile& given,
                      const PlacementOptions& options)
{
    Placement out;
    const std::vector<assist::WeightedAnchor> weighted =
        weightedAnchors(engine, search, anchorsOf(engine, search, given, options), options);

    // The landmarks steer the guide's registration, held by the surfaces: dlib's landmarks are a few percent
    // off on faces unlike its training photographs, while the registered guide follows the face's own shape
    // (docs/automatic-detection.md has the measurements of both).
    assist::SuggestOptions suggestOptions;
    suggestOptions.registration.samples = options.registrationSamples;
    suggestOptions.registrationRuns = options.registrationRuns;
    out.suggestions = engine.suggest(given, weighted, suggestOptions);
    for (const FeaturePoint& p : given.points)
        out.points.push_back({p, PointSource::Given, 1.0f, false, "given"});
    for (const assist::Suggestion& s : out.suggestions.points) {
        PlacedPoint p;
        p.point = s.toFeaturePoint();
        const auto hit =
            std::find_if(search.hits.begin(), search.hits.end(), [&](const LandmarkHit& h) { return h.id == s.id; });
        const bool steered = hit != search.hits.end() && tagWeight(hit->tag) >= options.anchorWeight;
        p.source = steered ? PointSource::Landmark : PointSource::Guide;
        p.confidence = s.confidence;
        if (steered) {
            // A landmark that agrees with the registered guide raises the confidence; its tag says how much.
            const float agreement = 1.0f / (1.0f + std::pow(glm::length(s.position - hit->position) /
                                                                (0.05f * std::max(out.suggestions.faceSize, 1e-6f)),
                                                            2.0f));
            p.confidence = std::min(1.0f, s.confidence * (0.6f + 0.4f * agreement * tagWeight(hit->tag)) +
                                              0.3f * agreement * tagWeight(hit->tag));
            p.reason = std::string(tagText(hit->tag)) + (agreement < 0.5f ? ", the guide disagrees" : "") +
                       (search.face.score < 0.0 ? ", face found with doubt" : "");
        } else {
            p.reason = "from the guide face";
            if (s.vertexShared)
                p.reason += ", vertex shared with another point";
            else if (s.warpShift > 0.08f)
                p.reason += ", far from the landmarks";
            else if (s.snapDistance > 0.03f)
                p.reason += ", surface mismatch";
        }
        p.lowConfidence = p.confidence < options.lowConfidenceBelow;
        putPupilOnEyeball(p, engine.target(), search, out.suggestions.faceSize);
        out.points.push_back(p);
    }
    for (const assist::AbsentPoint& a : out.suggestions.absent)
        out.absent.push_back({a.id, a.reason});
    // What the model's own geometry shows better than the guide: a brow mesh, the chin's profile, the ear, the
    // tongue from its tip.
    if (options.refineFromGeometry) {
        RefinementOptions refinement;
        refinement.tongueDepth = guideTongueDepth(engine.guideFace().points);
        refineFeatures(engine.target(), {search.front, search.up, search.left}, out.suggestions.faceSize, out,
                       refinement);
    }
    std::sort(out.points.begin(), out.points.end(),
              [](const PlacedPoint& a, const PlacedPoint& b) { return a.point.id() < b.point.id(); });
    return out;
}

}  // namespace fdp::detect
