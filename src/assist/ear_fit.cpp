#include "ear_fit.h"

#include "assist/point_tree.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace fdp::assist {
namespace {

// At most this many vertices of the guide's ear and of the head around it take part.
constexpr std::size_t kEarSamples = 400;
constexpr std::size_t kTargetSamples = 1200;
// The guide's head around its ear reaches this much (face sizes) beyond the target vertices looked at; at most
// kHeadSamples of it are carried over.
constexpr double kHeadBeyond = 0.1;
constexpr std::size_t kHeadSamples = 8000;
// An auricle of fewer samples is no ear to fit.
constexpr std::size_t kFewest = 20;
// A connected part holding every ear point is the ear itself when it is at most this share of its surface.
constexpr double kEarPartShare = 0.2;

// The guide's vertices of one ear: `ear` (the ear itself) and `head` (the rest of its surface near it).
struct EarRegion {
    int surface = -1;
    std::vector<int> ear, head;
};

// The ear points of a side that lie on a guide vertex, all on one surface (the first point's).
std::vector<const FeaturePoint*> earPoints(const EarFitInput& in, FaceSide side)
{
    std::vector<const FeaturePoint*> points;
    for (const FeaturePoint& p : in.guidePoints.points) {
        const FeaturePointInfo* info = findFeaturePoint(p.id());
        if (p.group != 10 || !info || info->side != side || !in.guide.contains({p.surface, p.vertex}))
            continue;
        if (points.empty() || p.surface == points.front()->surface)
            points.push_back(&p);
    }
    return points;
}

// The ear is the connected part holding all its points when that part is small, else the vertices about as near
// the points' centre as the farthest point; the head is the rest within `headReach` guide units.
EarRegion earRegion(const EarFitInput& in, FaceSide side, double headReach)
{
    EarRegion r;
    const std::vector<const FeaturePoint*> points = earPoints(in, side);
    if (points.empty())
        return r;
    r.surface = points.front()->surface;
    const std::span<const glm::vec3> positions = in.guide.model()[std::size_t(r.surface)].positions;
    const std::vector<int>& parts = in.parts[std::size_t(r.surface)];
    const int part = parts[std::size_t(points.front()->vertex)];
    const bool onePart = std::all_of(points.begin(), points.end(),
                                     [&](const FeaturePoint* p) { return parts[std::size_t(p->vertex)] == part; });
    const auto partSize = std::count(parts.begin(), parts.end(), part);
    const bool partIsEar = onePart && double(partSize) <= kEarPartShare * double(positions.size());
    glm::dvec3 centre(0.0);
    for (const FeaturePoint* p : points)
        centre += glm::dvec3(positions[std::size_t(p->vertex)]) / double(points.size());
    double radius = 0.0;
    for (const FeaturePoint* p : points)
        radius = std::max(radius, glm::length(glm::dvec3(positions[std::size_t(p->vertex)]) - centre));
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const double d = glm::length(glm::dvec3(positions[v]) - centre);
        if (!in.guide.contains({r.surface, int(v)}))
            continue;
        if (partIsEar ? parts[v] == part : d <= 1.2 * radius)
            r.ear.push_back(int(v));
        else if (d <= radius + headReach)
            r.head.push_back(int(v));
    }
    return r;
}

// Points with normals, in target space.
struct Cloud {
    std::vector<glm::dvec3> positions, normals;
    std::vector<glm::vec3> floats;  // the positions, for a PointTree
    glm::dvec3 side{0.0};           // the guide's: the mean normal of its head under the auricle, carried over
};

// The guide's ear vertices farther than `standOff` (guide units) from every vertex of its head: the auricle,
// without the root buried in the head; carried through the registration, at most kEarSamples. The target's
// auricle is found by the same rule against the same vertices carried over, so the two match.
Cloud guideAuricle(const EarFitInput& in, const EarRegion& r, double standOff)
{
    std::vector<glm::vec3> head;
    for (int v : r.head)
        head.push_back(in.guide.position({r.surface, v}));
    const PointTree tree(head);
    std::vector<int> auricle;
    glm::dvec3 side(0.0);
    for (int v : r.ear) {
        const glm::vec3 p = in.guide.position({r.surface, v});
        const PointTree::Hit hit = tree.nearest(p);
        if (!hit.found() || hit.distance <= standOff)
            continue;
        // Not the root buried in the head (behind the nearest head vertex's surface).
        const VertexRef h{r.surface, r.head[std::size_t(hit.index)]};
        if (glm::dot(p - in.guide.position(h), in.guide.normal(h)) > 0.0f) {
            auricle.push_back(v);
            side += glm::dvec3(in.guide.normal(h));
        }
    }
    Cloud c;
    const glm::dmat3 normalMap =
        in.registration.orientation() * glm::transpose(glm::inverse(in.registration.affineLinear()));
    if (glm::length(normalMap * side) > 0.0)
        c.side = glm::normalize(normalMap * side);
    const std::size_t step = std::max<std::size_t>(1, auricle.size() / kEarSamples);
    for (std::size_t i = step / 2; i < auricle.size(); i += step) {
        const VertexRef g{r.surface, auricle[i]};
        const glm::dvec3 n = normalMap * glm::dvec3(in.guide.normal(g));
        c.positions.push_back(in.map(glm::dvec3(in.guide.position(g))));
        c.normals.push_back(glm::length(n) > 0.0 ? glm::normalize(n) : n);
        c.floats.emplace_back(c.positions.back());
    }
    return c;
}

// The target's vertices of `surface` within `reach` of the registered guide auricle that stand off the registered
// guide head by more than `standOff` (target units): the target's auricle, at most kTargetSamples.
Cloud targetAuricle(const EarFitInput& in, const EarRegion& r, int surface, const Cloud& guide, double reach,
                    double standOff)
{
    std::vector<glm::vec3> head;
    const std::size_t step = std::max<std::size_t>(1, r.head.size() / kHeadSamples);
    for (std::size_t i = 0; i < r.head.size(); i += step)
        head.emplace_back(in.map(glm::dvec3(in.guide.position({r.surface, r.head[i]}))));
    const PointTree headTree(head), earTree(guide.floats);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : guide.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    std::vector<int> found;
    const std::span<const glm::vec3> positions = in.target.model()[std::size_t(surface)].positions;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 p(positions[v]);
        if (glm::any(glm::lessThan(p, lo - reach)) || glm::any(glm::greaterThan(p, hi + reach)) ||
            !in.target.contains({surface, int(v)}) || earTree.nearest(positions[v]).distance > reach)
            continue;
        if (headTree.nearest(positions[v]).distance > standOff)
            found.push_back(int(v));
    }
    Cloud c;
    const double thin = std::max(1.0, double(found.size()) / double(kTargetSamples));
    for (double k = 0.0; std::size_t(k) < found.size(); k += thin) {
        const VertexRef t{surface, found[std::size_t(k)]};
        c.positions.emplace_back(in.target.position(t));
        c.normals.emplace_back(in.target.normal(t));
        c.floats.push_back(in.target.position(t));
    }
    return c;
}

Cloud moved(const Cloud& c, const Similarity& t)
{
    Cloud m;
    for (std::size_t i = 0; i < c.positions.size(); ++i) {
        m.positions.push_back(t.apply(c.positions[i]));
        m.normals.push_back(t.rotation * c.normals[i]);
        m.floats.emplace_back(m.positions.back());
    }
    return m;
}

struct Pair {
    glm::dvec3 from, to;
    double distance, weight;
};

// Each point of `from` with its nearest of `to` (tree over to.floats), under `limit`, normals agreeing; when
// `forward` is false the pair is stored the other way round (guide first).
void pairUp(const Cloud& from, const Cloud& to, const PointTree& tree, double limit, double cosine, bool forward,
            std::vector<Pair>& out)
{
    const std::size_t first = out.size();
    for (std::size_t i = 0; i < from.positions.size(); ++i) {
        const PointTree::Hit hit = tree.nearest(from.floats[i]);
        if (!hit.found() || hit.distance > limit ||
            glm::dot(from.normals[i], to.normals[std::size_t(hit.index)]) < cosine)
            continue;
        const glm::dvec3 a = from.positions[i], b = to.positions[std::size_t(hit.index)];
        out.push_back({forward ? a : b, forward ? b : a, double(hit.distance), 1.0});
    }
    // Both ways weigh alike, whatever their counts.
    for (std::size_t i = first; i < out.size(); ++i)
        out[i].weight = 1.0 / double(out.size() - first);
}

// The two auricles' distance under `t`: the root mean square over both ways of each point's distance to the
// other's nearest, capped at `cap`, which a point whose normal disagrees also counts.
double chamfer(const Cloud& guide, const Cloud& target, const Similarity& t, double cap, double cosine)
{
    const Cloud g = moved(guide, t);
    const PointTree gTree(g.floats), tTree(target.floats);
    double sum = 0.0;
    const auto oneWay = [&](const Cloud& from, const Cloud& to, const PointTree& tree) {
        double s = 0.0;
        for (std::size_t i = 0; i < from.positions.size(); ++i) {
            const PointTree::Hit hit = tree.nearest(from.floats[i]);
            double d = cap;
            if (hit.found() && glm::dot(from.normals[i], to.normals[std::size_t(hit.index)]) >= cosine)
                d = std::min(cap, double(hit.distance));
            s += d * d;
        }
        return from.positions.empty() ? cap * cap : s / double(from.positions.size());
    };
    sum = oneWay(g, target, tTree) + oneWay(target, g, gTree);
    return std::sqrt(sum / 2.0);
}

// Trimmed two-way ICP of the guide's auricle onto the target's, from their centres laid together, the auricle's
// centre held near its height over the head.
Similarity iterate(const Cloud& guide, const Cloud& target, double faceSize, const EarFitOptions& o)
{
    Similarity t;
    glm::dvec3 gc(0.0), tc(0.0);
    for (const glm::dvec3& p : guide.positions)
        gc += p / double(guide.positions.size());
    for (const glm::dvec3& p : target.positions)
        tc += p / double(target.positions.size());
    t.translation = tc - gc;
    const PointTree targetTree(target.floats);
    const int rounds = std::max(1, o.iterations);
    for (int k = 0; k < rounds; ++k) {
        const double f = rounds > 1 ? double(k) / double(rounds - 1) : 1.0;
        const double limit = faceSize * o.rejectStart * std::pow(o.rejectEnd / o.rejectStart, f);
        const Cloud g = moved(guide, t);
        std::vector<Pair> pairs;
        pairUp(g, target, targetTree, limit, o.normalCosine, true, pairs);
        pairUp(target, g, PointTree(g.floats), limit, o.normalCosine, false, pairs);
        std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
        pairs.resize(std::size_t(std::ceil(o.keepShare * double(pairs.size()))));
        std::vector<glm::dvec3> from, to;
        std::vector<double> weights;
        for (const Pair& p : pairs) {
            from.push_back(p.from);
            to.push_back(p.to);
            weights.push_back(p.weight);
        }
        // The scale stays within maxScale either way: past it the round is rigid.
        std::optional<Similarity> step = fitSimilarity(from, to, weights);
        if (step && (step->after(t).scale > o.maxScale || step->after(t).scale < 1.0 / o.maxScale))
            step = fitRigid(from, to, weights);
        if (!step)
            break;
        t = step->after(t);
        // The ear's root stays on the head, which the registration fitted: the ear moves along the head's side,
        // off it or into it by at most maxLift.
        const double lift = glm::dot(t.apply(gc) - gc, guide.side), most = o.maxLift * faceSize;
        t.translation -= (lift - std::clamp(lift, -most, most)) * guide.side;
    }
    return t;
}

glm::dvec3 centreOf(const Cloud& c)
{
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : c.positions)
        centre += p / double(c.positions.size());
    return centre;
}

// Whether the fit convinces; sets result.accepted and why.
void judge(EarFitResult& r, const EarFitOptions& o)
{
    r.accepted = false;
    if (!(r.after < o.minGain * r.before))
        r.why = "the residual does not drop";
    else if (r.turnDegrees > o.maxTurnDegrees)
        r.why = "turns the ear too far";
    else if (r.scale > o.maxScale || r.scale < 1.0 / o.maxScale)
        r.why = "scales the ear too much";
    else if (r.shift > o.maxShift)
        r.why = "moves the ear too far";
    else
        r.accepted = true;
}

}  // namespace

EarFitResult fitEar(const EarFitInput& in, FaceSide side, const EarFitOptions& o)
{
    EarFitResult r;
    if (!in.registration.ok() || in.faceSize <= 0.0 || in.guideScale <= 0.0) {
        r.why = "no registration";
        return r;
    }
    const double guideFaceSize = in.faceSize / in.guideScale;
    // Target vertices within `reach` of the registered auricle are looked at; the head around it reaches further,
    // so that no vertex of the target's head is taken for the auricle for want of guide head near it.
    const double reach = o.searchRadius + o.rejectStart;
    const EarRegion region = earRegion(in, side, (reach + kHeadBeyond) * guideFaceSize);
    if (region.surface < 0 || region.ear.size() < 3 || region.head.empty() ||
        std::size_t(region.surface) >= in.surfaces.size() || in.surfaces[std::size_t(region.surface)].target < 0) {
        r.why = "no ear";
        return r;
    }
    const int surface = in.surfaces[std::size_t(region.surface)].target;
    const Cloud guide = guideAuricle(in, region, o.standOff * guideFaceSize);
    const Cloud target = targetAuricle(in, region, surface, guide, reach * in.faceSize, o.standOff * in.faceSize);
    if (guide.positions.size() < kFewest || target.positions.size() < kFewest) {
        r.why = "no ear standing off the head";
        return r;
    }
    r.tried = true;
    const double cap = o.scoreCap * in.faceSize;
    r.before = chamfer(guide, target, Similarity{}, cap, o.normalCosine) / in.faceSize;
    const Similarity t = iterate(guide, target, in.faceSize, o);
    r.after = chamfer(guide, target, t, cap, o.normalCosine) / in.faceSize;
    const double trace = t.rotation[0][0] + t.rotation[1][1] + t.rotation[2][2];
    r.turnDegrees = std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / std::numbers::pi;
    r.scale = t.scale;
    const glm::dvec3 centre = centreOf(guide);
    r.shift = glm::length(t.apply(centre) - centre) / in.faceSize;
    judge(r, o);
    if (r.accepted)
        r.transform = t;
    return r;
}

glm::dvec3 EarFits::refine(FeaturePointId id, const glm::dvec3& registered)
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    if (!m_options.enabled || id.group != 10 || !info ||
        (info->side != FaceSide::Left && info->side != FaceSide::Right))
        return registered;
    std::optional<EarFitResult>& fit = m_fits[info->side == FaceSide::Left ? 0 : 1];
    if (!fit) {
        const bool held = std::any_of(m_skipped.begin(), m_skipped.end(), [&](const FeaturePointId& s) {
            const FeaturePointInfo* i = findFeaturePoint(s);
            return s.group == 10 && i && i->side == info->side;
        });
        if (held) {
            fit.emplace();
            fit->why = "an accepted point holds the ear";
        } else {
            fit = fitEar(m_input, info->side, m_options);
        }
    }
    return fit->accepted ? fit->transform.apply(registered) : registered;
}

}  // namespace fdp::assist
