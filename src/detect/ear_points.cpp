// The ear's lower and contact points on the model's own auricle: near the placed ear points the skin that stands
// out of the head (farther than `earStandOff` above a smooth surface fitted to the head around the ear) and its
// attachment line (its vertices next to the head's). 10.5/10.6: the auricle's lowest vertex. When the ear's skin runs
// on into the head's (an ear modelled with the head), 10.7/10.8: the attachment line's lowest vertex, where the lobe
// meets the face (for an attached lobe, whose lowest vertex is on that line, the lowest one in front of it), and
// 10.9/10.10: the highest vertex of the attachment line's front half, where the helix leaves the face. 10.1-10.4,
// fitted with the guide's ear (assist/ear_fit.h), stay. An ear with no points or whose auricle is small, cut by
// the region's edge, or much shorter than the placed ear, is left as placed.

#include "detect/refinement_context.h"

#include "assist/linear_algebra.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace fdp::detect::refinement {

namespace {

// The region looked at around the placed ear's centre, in multiples of the placed points' farthest distance from
// it: the ear within kEar, the head around it (the fitted surface's support) between kEar and kHead.
constexpr float kEar = 1.35f, kHead = 2.0f;
constexpr int kFewest = 20;
// The auricle's top and back agree with the placed 10.1 and 10.3 within this (face sizes).
constexpr float kAgree = 0.1f;

// The ear's points of one side: top, back, lobe, lower contact, upper contact.
struct EarIds {
    FeaturePointId top, back, lobe, lower, upper;
};

EarIds earIds(bool left)
{
    const int o = left ? 0 : 1;
    return {{10, 1 + o}, {10, 3 + o}, {10, 5 + o}, {10, 7 + o}, {10, 9 + o}};
}

// A vertex of the region in the ear's frame: u along the face's front, v along its up, h out of the head.
struct Local {
    int vertex = -1;
    float u = 0.0f, v = 0.0f, h = 0.0f;
};

// h = a + b u + c v + d u^2 + e uv + f v^2, least squares over `points`.
std::optional<std::array<double, 6>> fitQuadric(const std::vector<const Local*>& points)
{
    std::vector<double> ata(36, 0.0), atb(6, 0.0);
    for (const Local* p : points) {
        const double row[6] = {1.0, p->u, p->v, p->u * p->u, p->u * p->v, p->v * p->v};
        for (int i = 0; i < 6; ++i) {
            atb[std::size_t(i)] += row[i] * p->h;
            for (int j = 0; j < 6; ++j)
                ata[std::size_t(6 * i + j)] += row[i] * row[j];
        }
    }
    if (points.size() < 12)
        return std::nullopt;
    std::vector<double> x;
    if (!assist::solveLinear(ata, atb, 6, x))
        return std::nullopt;
    return std::array<double, 6>{x[0], x[1], x[2], x[3], x[4], x[5]};
}

double heightOf(const std::array<double, 6>& q, const Local& p)
{
    return q[0] + q[1] * p.u + q[2] * p.v + q[3] * p.u * p.u + q[4] * p.u * p.v + q[5] * p.v * p.v;
}

// The skin near one placed ear, in the ear's frame, with the head's surface fitted under it.
struct EarRegion {
    std::vector<Local> local;   // the region's vertices (planar distance within kHead reach of the centre)
    std::vector<int> slot;      // per surface vertex, its index in `local` or -1
    std::vector<char> auricle;  // per local vertex: stands out of the head
    float reach = 0.0f;         // the ear's planar reach (kEar times the points' farthest distance)
    glm::vec2 centre{0.0f};
};

float planar(const Local& p, const glm::vec2& c) { return glm::length(glm::vec2(p.u, p.v) - c); }

// The region, the head's surface robustly fitted to its ring between kEar and kHead, the auricle marked; nullopt
// when the surface cannot be fitted.
std::optional<EarRegion> earRegion(const Context& c, int skin, const std::vector<glm::vec3>& points, float side,
                                   float standOff)
{
    const Frame& f = c.frame();
    glm::vec3 centre(0.0f);
    for (const glm::vec3& p : points)
        centre += p / float(points.size());
    float radius = 0.0f;
    for (const glm::vec3& p : points)
        radius = std::max(radius, glm::length(p - centre));
    if (!(radius > 0.0f))
        return std::nullopt;
    EarRegion r;
    r.reach = kEar * radius;
    r.centre = {glm::dot(centre, f.front), glm::dot(centre, f.up)};
    const float centreH = side * f.across(centre);
    const auto positions = c.target().model()[std::size_t(skin)].positions;
    r.slot.assign(positions.size(), -1);
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3& p = positions[v];
        const Local l{int(v), glm::dot(p, f.front), glm::dot(p, f.up), side * f.across(p)};
        if (l.h > 0.5f * centreH && planar(l, r.centre) <= kHead * radius &&
            glm::length(p - centre) <= kHead * radius) {
            r.slot[v] = int(r.local.size());
            r.local.push_back(l);
        }
    }
    std::vector<const Local*> ring;
    for (const Local& l : r.local)
        if (planar(l, r.centre) > r.reach)
            ring.push_back(&l);
    std::optional<std::array<double, 6>> q;
    const float floor = std::max(c.target().spacing(skin), 0.005f * f.size);
    for (int round = 0; round < 5; ++round) {
        q = fitQuadric(ring);
        if (!q)
            return std::nullopt;
        std::vector<float> residuals;
        for (const Local* l : ring)
            residuals.push_back(std::abs(float(l->h - heightOf(*q, *l))));
        std::vector<float> sorted = residuals;
        std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
        const float keep = std::max(3.0f * 1.4826f * sorted[sorted.size() / 2], floor);
        std::vector<const Local*> kept;
        for (std::size_t i = 0; i < ring.size(); ++i)
            if (residuals[i] <= keep)
                kept.push_back(ring[i]);
        ring = kept;
    }
    r.auricle.assign(r.local.size(), 0);
    for (std::size_t i = 0; i < r.local.size(); ++i)
        r.auricle[i] = planar(r.local[i], r.centre) <= r.reach && r.local[i].h - heightOf(*q, r.local[i]) > standOff;
    return r;
}

// Per local vertex its neighbours in the region, by the surface's triangles.
std::vector<std::vector<int>> neighbours(const Context& c, int skin, const EarRegion& r)
{
    std::vector<std::vector<int>> out(r.local.size());
    const TriangleView triangles = c.target().model()[std::size_t(skin)].triangles;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const auto tri = triangles[t];
        for (int a = 0; a < 3; ++a) {
            const int i = r.slot[std::size_t(tri[std::size_t(a)])],
                      j = r.slot[std::size_t(tri[std::size_t((a + 1) % 3)])];
            if (i >= 0 && j >= 0) {
                out[std::size_t(i)].push_back(j);
                out[std::size_t(j)].push_back(i);
            }
        }
    }
    return out;
}

// The largest connected set of auricle vertices.
std::vector<int> largestAuricle(const EarRegion& r, const std::vector<std::vector<int>>& next)
{
    std::vector<int> best, seen(r.local.size(), 0);
    for (std::size_t s = 0; s < r.local.size(); ++s) {
        if (!r.auricle[s] || seen[s])
            continue;
        std::vector<int> part{int(s)};
        seen[s] = 1;
        for (std::size_t k = 0; k < part.size(); ++k)
            for (int n : next[std::size_t(part[k])])
                if (r.auricle[std::size_t(n)] && !seen[std::size_t(n)]) {
                    seen[std::size_t(n)] = 1;
                    part.push_back(n);
                }
        if (part.size() > best.size())
            best = std::move(part);
    }
    return best;
}

// The auricle of one side and its attachment line (its vertices next to the head's), as local indices.
struct Auricle {
    std::vector<int> vertices, attachment;
};

// The placed ear (by the ear fit) the auricle must agree with, in the ear's frame: the top's height, the lobe's,
// the back's depth (NAN when 10.3/10.4 is not placed), and how far off they may be.
struct PlacedEar {
    float top = 0.0f, lobe = 0.0f, back = NAN, tolerance = 0.0f;
};

std::optional<Auricle> findAuricle(const EarRegion& r, const std::vector<std::vector<int>>& next, const PlacedEar& e)
{
    Auricle a;
    a.vertices = largestAuricle(r, next);
    if (a.vertices.size() < std::size_t(kFewest))
        return std::nullopt;
    float lo = INFINITY, hi = -INFINITY, back = INFINITY;
    for (int i : a.vertices) {
        const Local& l = r.local[std::size_t(i)];
        if (planar(l, r.centre) > 0.97f * r.reach)
            return std::nullopt;  // cut by the region's edge: no ear standing clear of the head
        lo = std::min(lo, l.v);
        hi = std::max(hi, l.v);
        back = std::min(back, l.u);
        const bool edge = std::any_of(next[std::size_t(i)].begin(), next[std::size_t(i)].end(),
                                      [&](int n) { return !r.auricle[std::size_t(n)]; });
        if (edge)
            a.attachment.push_back(i);
    }
    if (hi - lo < 0.6f * (e.top - e.lobe) || a.attachment.empty())
        return std::nullopt;  // much shorter than the ear placed: a fold of skin, no ear
    // Its top (highest) and back (hindmost) where the ear fit put 10.1 and 10.3: else it is not that ear.
    if (std::abs(hi - e.top) > e.tolerance || (!std::isnan(e.back) && std::abs(back - e.back) > e.tolerance))
        return std::nullopt;
    return a;
}

// True when the auricle's skin runs on into the head's around the ear (through the region's triangles): an ear
// modelled with the head. An ear that is a part of its own, its root pushed into the head, meets the face where the
// two surfaces cross, and its contacts are left to the registration.
bool joinedToHead(const EarRegion& r, const std::vector<std::vector<int>>& next, const Auricle& a)
{
    std::vector<char> seen(r.local.size(), 0);
    std::vector<int> queue = a.vertices;
    for (int i : queue)
        seen[std::size_t(i)] = 1;
    for (std::size_t k = 0; k < queue.size(); ++k) {
        if (planar(r.local[std::size_t(queue[k])], r.centre) > r.reach)
            return true;
        for (int n : next[std::size_t(queue[k])])
            if (!seen[std::size_t(n)]) {
                seen[std::size_t(n)] = 1;
                queue.push_back(n);
            }
    }
    return false;
}

void refineEar(Context& c, const RefinementOptions& o, bool left)
{
    const EarIds ids = earIds(left);
    const Frame& f = c.frame();
    std::vector<glm::vec3> points;
    int skin = -1;
    for (FeaturePointId id : {ids.top, ids.back, ids.lobe, ids.lower, ids.upper})
        if (const auto p = c.position(id)) {
            points.push_back(*p);
            if (skin < 0)
                skin = c.surfaceOf(id);
        }
    if (points.size() < 3 || skin < 0 || c.target().model()[std::size_t(skin)].triangles.empty())
        return;
    const auto top = c.position(ids.top), lobe = c.position(ids.lobe);
    if (!top || !lobe)
        return;
    const float side = left ? 1.0f : -1.0f;
    const std::optional<EarRegion> region = earRegion(c, skin, points, side, o.earStandOff * f.size);
    if (!region)
        return;
    const std::vector<std::vector<int>> next = neighbours(c, skin, *region);
    const auto back = c.position(ids.back);
    const PlacedEar placed{glm::dot(*top, f.up), glm::dot(*lobe, f.up), back ? glm::dot(*back, f.front) : NAN,
                           kAgree * f.size};
    const std::optional<Auricle> auricle = findAuricle(*region, next, placed);
    if (!auricle)
        return;
    const auto at = [&](int i) -> const Local& { return region->local[std::size_t(i)]; };
    const auto ref = [&](int i) { return VertexRef{skin, at(i).vertex}; };
    const auto lowest = [&](const std::vector<int>& set) {
        return *std::min_element(set.begin(), set.end(), [&](int a, int b) { return at(a).v < at(b).v; });
    };
    const int bottom = lowest(auricle->vertices);
    // The front half of the attachment line: in front of the auricle's middle.
    float middle = 0.0f;
    for (int i : auricle->vertices)
        middle += at(i).u / float(auricle->vertices.size());
    std::vector<int> front;
    for (int i : auricle->attachment)
        if (at(i).u > middle)
            front.push_back(i);
    // An attached lobe: its lowest vertex lies on the attachment line itself; where it meets the face is the
    // lowest attachment vertex in front of it.
    std::vector<int> contacts;
    const bool attachedLobe = std::count(auricle->attachment.begin(), auricle->attachment.end(), bottom) > 0;
    for (int i : auricle->attachment)
        if (!attachedLobe || (i != bottom && at(i).u >= at(bottom).u))
            contacts.push_back(i);
    if (c.movable(ids.lobe) && c.isFree(ref(bottom), ids.lobe))
        c.move(ids.lobe, ref(bottom), 0.8f, "the auricle's lowest vertex");
    if (contacts.empty() || !joinedToHead(*region, next, *auricle))
        return;
    const int lower = lowest(contacts);
    if (c.movable(ids.lower) && c.isFree(ref(lower), ids.lower))
        c.move(ids.lower, ref(lower), 0.75f, "the lowest vertex of the auricle's attachment to the head");
    if (!front.empty() && c.movable(ids.upper)) {
        const int upper =
            *std::max_element(front.begin(), front.end(), [&](int a, int b) { return at(a).v < at(b).v; });
        if (c.isFree(ref(upper), ids.upper))
            c.move(ids.upper, ref(upper), 0.75f, "the highest vertex of the auricle's front attachment to the head");
    }
}

}  // namespace

void refineEars(Context& c, const RefinementOptions& o)
{
    refineEar(c, o, true);
    refineEar(c, o, false);
}

}  // namespace fdp::detect::refinement
