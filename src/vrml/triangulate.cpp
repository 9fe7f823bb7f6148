#include "triangulate.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>

namespace fdp::vrml {

namespace {

// Below this |sin| of the turn angle a corner counts as straight. Float input that was meant to be collinear
// (or planar, then projected) is off by ~1e-7 relative, so such corners are clipped as zero-area slivers
// instead of acting as reflex blockers that would make ear tests fail spuriously.
constexpr double kFlatSine = 1e-7;

struct Point2 {
    double x;
    double y;
};

// Twice the signed area of (a, b, c); positive when counter-clockwise.
double orient(const Point2& a, const Point2& b, const Point2& c)
{
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

enum class Corner : std::uint8_t { Convex, Reflex, Flat };

// Ear clipping over a circular doubly linked list of the corners, in a plane where the polygon runs
// counter-clockwise. Ear flags are cached and only the two neighbours of a clipped corner are re-examined,
// which keeps a simple polygon at O(n * reflex) work. Inputs that break the simple-polygon assumptions fall
// through progressively weaker rules (see run()), each of which still removes one corner per step, so the
// loop always ends after exactly n - 3 clips.
class EarClipper {
public:
    EarClipper(std::vector<Point2> points, std::vector<std::array<std::uint32_t, 3>>& out)
        : p_(std::move(points)), out_(out)
    {
        const std::size_t n = p_.size();
        prev_.resize(n);
        next_.resize(n);
        kind_.resize(n);
        ear_.assign(n, 0);
        alive_.assign(n, 1);
        inReflexList_.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i) {
            prev_[i] = static_cast<std::uint32_t>(i == 0 ? n - 1 : i - 1);
            next_[i] = static_cast<std::uint32_t>(i + 1 == n ? 0 : i + 1);
        }
        remaining_ = n;
        // Enough for any simple polygon many times over; only degenerate input can exhaust it, and then the
        // clipper stops re-scanning and takes cheap fallbacks, which bounds the worst case at O(n^2).
        budget_ = 4 * static_cast<std::uint64_t>(n) * n + 64;
    }

    void run()
    {
        for (std::uint32_t i = 0; i < p_.size(); ++i) {
            kind_[i] = classify(i);
            noteKind(i);
        }
        // Straight corners and duplicates go first: they are not blockers, so ear flags computed while they
        // still exist could be wrong in both directions.
        drainFlats();
        for (std::uint32_t i = 0; i < p_.size(); ++i) {
            if (alive_[i])
                ear_[i] = kind_[i] == Corner::Convex && isEar(i, true);
        }
        stale_ = false;

        while (remaining_ > 3) {
            if (drainOneFlat())
                continue;
            if (auto v = findEar(); v != kNone) {
                clip(v);
                continue;
            }
            // For a simple polygon cached flags can only turn too pessimistic, and only after a reflex corner
            // changed or vanished; one rescan fixes that.
            if (stale_ && affordRescan()) {
                recomputeEars();
                continue;
            }
            // Boundary contact (touching corners of keyhole polygons, vertices on a diagonal) is allowed now.
            if (auto v = findRelaxedEar(); v != kNone) {
                clip(v);
                continue;
            }
            // Self-intersecting or otherwise hopeless: any convex corner, else any corner at all.
            clip(findAnyConvex());
        }
        const std::uint32_t a = cursor_;
        out_.push_back({prev_[a], a, next_[a]});
    }

private:
    static constexpr std::uint32_t kNone = UINT32_MAX;

    Corner classify(std::uint32_t i) const
    {
        const Point2& a = p_[prev_[i]];
        const Point2& b = p_[i];
        const Point2& c = p_[next_[i]];
        const double e1x = b.x - a.x, e1y = b.y - a.y;
        const double e2x = c.x - b.x, e2y = c.y - b.y;
        const double cr = e1x * e2y - e1y * e2x;
        const double scale = std::sqrt((e1x * e1x + e1y * e1y) * (e2x * e2x + e2y * e2y));
        if (std::abs(cr) <= kFlatSine * scale)
            return Corner::Flat;
        return cr > 0 ? Corner::Convex : Corner::Reflex;
    }

    void noteKind(std::uint32_t i)
    {
        if (kind_[i] == Corner::Reflex && !inReflexList_[i]) {
            inReflexList_[i] = 1;
            reflexList_.push_back(i);
        } else if (kind_[i] == Corner::Flat) {
            flats_.push_back(i);
        }
    }

    // `closed` counts reflex corners on the triangle's boundary as blockers (safe); open ignores them.
    bool isEar(std::uint32_t i, bool closed)
    {
        const std::uint32_t ia = prev_[i], ic = next_[i];
        const Point2& a = p_[ia];
        const Point2& b = p_[i];
        const Point2& c = p_[ic];
        // The whole list is walked even after a blocker turns up, so that is what the budget is charged.
        work_ += reflexList_.size();
        std::size_t write = 0;
        bool ear = true;
        // Walk the reflex list, compacting away entries that stopped being reflex, and stop at the first blocker.
        for (std::size_t k = 0; k < reflexList_.size(); ++k) {
            const std::uint32_t r = reflexList_[k];
            if (!alive_[r] || kind_[r] != Corner::Reflex) {
                inReflexList_[r] = 0;
                continue;
            }
            reflexList_[write++] = r;
            if (!ear || r == ia || r == i || r == ic)
                continue;
            const Point2& q = p_[r];
            const double d0 = orient(a, b, q), d1 = orient(b, c, q), d2 = orient(c, a, q);
            if (closed ? (d0 >= 0 && d1 >= 0 && d2 >= 0) : (d0 > 0 && d1 > 0 && d2 > 0))
                ear = false;
        }
        reflexList_.resize(write);
        return ear;
    }

    void clip(std::uint32_t i)
    {
        const std::uint32_t a = prev_[i], c = next_[i];
        out_.push_back({a, i, c});
        next_[a] = c;
        prev_[c] = a;
        alive_[i] = 0;
        if (kind_[i] == Corner::Reflex)
            stale_ = true;
        --remaining_;
        cursor_ = a;
        if (remaining_ > 3) {
            refresh(a);
            refresh(c);
        }
    }

    void refresh(std::uint32_t v)
    {
        const Corner old = kind_[v];
        kind_[v] = classify(v);
        if (old == Corner::Reflex && kind_[v] != Corner::Reflex)
            stale_ = true;
        noteKind(v);
        ear_[v] = kind_[v] == Corner::Convex && isEar(v, true);
    }

    bool drainOneFlat()
    {
        while (!flats_.empty() && remaining_ > 3) {
            const std::uint32_t v = flats_.back();
            flats_.pop_back();
            if (alive_[v] && kind_[v] == Corner::Flat) {
                clip(v);
                return true;
            }
        }
        return false;
    }

    void drainFlats()
    {
        while (drainOneFlat()) {}
    }

    std::uint32_t findEar() const
    {
        std::uint32_t v = cursor_;
        for (std::size_t k = 0; k < remaining_; ++k, v = next_[v]) {
            if (ear_[v])
                return v;
        }
        return kNone;
    }

    bool affordRescan() const { return work_ + remaining_ * reflexList_.size() <= budget_; }

    void recomputeEars()
    {
        std::uint32_t v = cursor_;
        for (std::size_t k = 0; k < remaining_; ++k, v = next_[v]) {
            ear_[v] = kind_[v] == Corner::Convex && isEar(v, true);
        }
        stale_ = false;
    }

    std::uint32_t findRelaxedEar()
    {
        std::uint32_t v = cursor_;
        for (std::size_t k = 0; k < remaining_; ++k, v = next_[v]) {
            if (!affordRescan())
                return kNone;
            if (kind_[v] == Corner::Convex && isEar(v, false))
                return v;
        }
        return kNone;
    }

    std::uint32_t findAnyConvex() const
    {
        std::uint32_t v = cursor_;
        for (std::size_t k = 0; k < remaining_; ++k, v = next_[v]) {
            if (kind_[v] == Corner::Convex)
                return v;
        }
        return cursor_;
    }

    std::vector<Point2> p_;
    std::vector<std::array<std::uint32_t, 3>>& out_;
    std::vector<std::uint32_t> prev_, next_;
    std::vector<Corner> kind_;
    std::vector<std::uint8_t> ear_, alive_, inReflexList_;
    std::vector<std::uint32_t> reflexList_, flats_;
    std::size_t remaining_ = 0;
    std::uint32_t cursor_ = 0;
    std::uint64_t work_ = 0, budget_ = 0;
    bool stale_ = false;
};

void appendFan(std::size_t n, std::vector<std::array<std::uint32_t, 3>>& out)
{
    for (std::size_t i = 1; i + 1 < n; ++i) {
        out.push_back({0u, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
    }
}

}  // namespace

glm::vec3 newellNormal(std::span<const glm::vec3> points)
{
    const std::size_t n = points.size();
    if (n < 3)
        return glm::vec3(0.0f);
    // Relative to the first corner and in double: world coordinates far from the origin would otherwise
    // cancel away most of the float precision of the cross products.
    const glm::dvec3 origin(points[0]);
    glm::dvec3 sum(0.0);
    glm::dvec3 cur(0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 nxt = glm::dvec3(points[i + 1 == n ? 0 : i + 1]) - origin;
        sum.x += (cur.y - nxt.y) * (cur.z + nxt.z);
        sum.y += (cur.z - nxt.z) * (cur.x + nxt.x);
        sum.z += (cur.x - nxt.x) * (cur.y + nxt.y);
        cur = nxt;
    }
    return glm::vec3(sum);
}

std::size_t triangulatePolygon(std::span<const glm::vec3> points, bool convex,
                               std::vector<std::array<std::uint32_t, 3>>& out)
{
    const std::size_t n = points.size();
    if (n < 3)
        return 0;
    if (n == 3) {
        out.push_back({0u, 1u, 2u});
        return 1;
    }
    if (convex) {
        appendFan(n, out);
        return n - 2;
    }
    const glm::vec3 normal = newellNormal(points);
    const bool usable = std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z) &&
                        (normal.x != 0.0f || normal.y != 0.0f || normal.z != 0.0f);
    if (!usable) {
        // No plane to work in (collinear, coincident or non-finite corners): any n-2 triangles are as good.
        appendFan(n, out);
        return n - 2;
    }

    // Dropping the dominant normal axis is an affine map, so collinearity and containment survive exactly;
    // the axis order is chosen so that the polygon runs counter-clockwise in the projection.
    const glm::vec3 an(std::abs(normal.x), std::abs(normal.y), std::abs(normal.z));
    const int k = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    int u = (k + 1) % 3;
    int v = (k + 2) % 3;
    if (normal[k] < 0)
        std::swap(u, v);
    std::vector<Point2> flat(n);
    const glm::dvec3 origin(points[0]);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 d = glm::dvec3(points[i]) - origin;
        flat[i] = {d[u], d[v]};
    }
    EarClipper(std::move(flat), out).run();
    return n - 2;
}

}  // namespace fdp::vrml
