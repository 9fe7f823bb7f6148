// The eyebrows from a brow mesh: when the model has cards (or shells) of brow hair floating just in front of the
// skin over each eye, 4.1/4.2 go on the skin under each card's inner end, 4.5/4.6 under its outer end, and
// 4.3/4.4 under its top edge halfway between the two (MPEG-4: x = (4.1.x + 4.5.x) / 2).

#include "detect/refinement_context.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

namespace fdp::detect::refinement {

namespace {

// The connected parts of a surface through its triangles, vertices at one position counting as one (a seam an
// exporter split stays one part). Empty without triangles.
std::vector<std::vector<glm::vec3>> connectedParts(const SurfaceGeometry& g)
{
    const std::size_t n = g.positions.size();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto root = [&](std::uint32_t v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    const auto join = [&](std::uint32_t a, std::uint32_t b) { parent[root(a)] = root(b); };
    std::map<std::array<float, 3>, std::uint32_t> first;
    for (std::uint32_t v = 0; v < n; ++v) {
        const glm::vec3& p = g.positions[v];
        join(v, first.try_emplace({p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}, v).first->second);
    }
    std::vector<std::uint8_t> inTriangle(n, 0);
    for (std::size_t t = 0; t < g.triangles.size(); ++t) {
        const auto tri = g.triangles[t];
        if (std::max({tri[0], tri[1], tri[2]}) >= n)
            continue;
        join(tri[0], tri[1]);
        join(tri[0], tri[2]);
        inTriangle[tri[0]] = inTriangle[tri[1]] = inTriangle[tri[2]] = 1;
    }
    std::map<std::uint32_t, std::vector<glm::vec3>> parts;
    for (std::uint32_t v = 0; v < n; ++v)
        if (inTriangle[v] && std::isfinite(g.positions[v].x))
            parts[root(v)].push_back(g.positions[v]);
    std::vector<std::vector<glm::vec3>> out;
    for (auto& [r, points] : parts)
        out.push_back(std::move(points));
    return out;
}

struct Side {
    float sign;  // +1 the face's left
    FeaturePointId inner, top, outer, pupil;
};

glm::vec3 mean(const std::vector<glm::vec3>& points)
{
    glm::vec3 sum(0.0f);
    for (const glm::vec3& p : points)
        sum += p;
    return sum / float(std::max<std::size_t>(points.size(), 1));
}

// True when `points` (one side's half of a part) look like a brow over the eye whose pupil is at `pupil`.
bool browLike(const Context& c, const std::vector<glm::vec3>& points, int skin, int eye, const glm::vec3& pupil,
              float sign, const RefinementOptions& o)
{
    const Frame& f = c.frame();
    if (points.size() < 4)
        return false;
    // Its shape first (cheap): long across the face, low, above the pupil, spanning the pupil's place.
    float lo = INFINITY, hi = -INFINITY, low = INFINITY, high = -INFINITY, height = 0.0f;
    for (const glm::vec3& p : points) {
        lo = std::min(lo, sign * f.across(p));
        hi = std::max(hi, sign * f.across(p));
        low = std::min(low, glm::dot(p, f.up));
        high = std::max(high, glm::dot(p, f.up));
        height += glm::dot(p - pupil, f.up) / float(points.size());
    }
    const float across = sign * f.across(pupil);
    if (hi - lo < o.browLength * f.size || high - low > o.browAspect * (hi - lo) ||
        height < o.browAbovePupil[0] * f.size || height > o.browAbovePupil[1] * f.size || !(lo < across) ||
        !(across < hi))
        return false;
    // A thin shell just in front of the skin, clear of the eyeball.
    std::vector<float> gaps;
    std::size_t inFront = 0;
    for (const glm::vec3& p : points) {
        const VertexRef n = c.target().nearestOn(skin, p);
        if (n.surface < 0)
            return false;
        gaps.push_back(c.target().surfaceDistance(skin, n.vertex, p));
        inFront += glm::dot(p - c.target().closestPoint(skin, n.vertex, p), c.target().normal(n)) > 0.0f;
        if (eye >= 0)
            if (const VertexRef e = c.target().nearestOn(eye, p);
                e.surface >= 0 && c.target().surfaceDistance(eye, e.vertex, p) < o.browEyeClearance * f.size)
                return false;
    }
    std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() * 9 / 10), gaps.end());
    return gaps[gaps.size() * 9 / 10] <= o.browGap * f.size && inFront * 5 >= points.size() * 4;
}

struct BrowEnds {
    glm::vec3 inner{0.0f}, top{0.0f}, outer{0.0f};
};

// One end of the brow, `end` its farthest vertex from the other end: the middle of the end's edge, between the
// highest and the lowest of the vertices furthest out along the brow there (its level direction from the centroid
// of the part next to the end to that of the end's part; the corner `end` need not lie on the brow's axis).
glm::vec3 endOf(const std::vector<glm::vec3>& points, const glm::vec3& end, float length, float width,
                const glm::vec3& up)
{
    // The end's part reaches across the brow's width at least.
    const float reach = std::max(0.2f * length, 2.0f * width);
    std::vector<glm::vec3> near, next;
    for (const glm::vec3& p : points) {
        const float d = glm::length(p - end);
        if (d <= reach)
            near.push_back(p);
        else if (d <= reach + 0.2f * length)
            next.push_back(p);
    }
    if (next.empty() || near.empty())
        return end;
    // Level: the edge of a brow that slopes down to its end still runs up and down.
    glm::vec3 along = mean(near) - mean(next);
    along -= glm::dot(along, up) * up;
    if (glm::length(along) < 1e-9f)
        return end;
    along = glm::normalize(along);
    const glm::vec3& across = up;
    float tip = -INFINITY;
    for (const glm::vec3& p : near)
        tip = std::max(tip, glm::dot(p, along));
    glm::vec3 highest = end, lowest = end;
    bool found = false;
    for (const glm::vec3& p : near)
        if (glm::dot(p, along) >= tip - 0.3f * width) {
            if (!found || glm::dot(p, across) > glm::dot(highest, across))
                highest = p;
            if (!found || glm::dot(p, across) < glm::dot(lowest, across))
                lowest = p;
            found = true;
        }
    return 0.5f * (highest + lowest);
}

BrowEnds browEnds(const Frame& f, const std::vector<glm::vec3>& points, float sign)
{
    const auto outward = [&](const glm::vec3& p) { return sign * f.across(p); };
    const auto farthestFrom = [&](const glm::vec3& q) {
        return *std::max_element(points.begin(), points.end(), [&](const glm::vec3& a, const glm::vec3& b) {
            return glm::length(a - q) < glm::length(b - q);
        });
    };
    const glm::vec3 start = *std::min_element(
        points.begin(), points.end(), [&](const glm::vec3& a, const glm::vec3& b) { return outward(a) < outward(b); });
    glm::vec3 b = farthestFrom(start);
    glm::vec3 a = farthestFrom(b);
    if (outward(a) > outward(b))
        std::swap(a, b);
    const float length = glm::length(b - a);
    // The brow's height across its middle third.
    const float midAcross = 0.5f * (outward(a) + outward(b));
    float low = INFINITY, high = -INFINITY;
    for (const glm::vec3& p : points)
        if (std::abs(outward(p) - midAcross) <= length / 6.0f) {
            low = std::min(low, glm::dot(p, f.up));
            high = std::max(high, glm::dot(p, f.up));
        }
    const float width = high > low ? high - low : 0.1f * length;
    BrowEnds ends;
    ends.inner = endOf(points, a, length, width, f.up);
    ends.outer = endOf(points, b, length, width, f.up);
    // The top edge halfway across: the highest vertex of the column nearest that place, moved onto it.
    const float halfway = 0.5f * (outward(ends.inner) + outward(ends.outer));
    float nearest = INFINITY;
    for (const glm::vec3& p : points)
        nearest = std::min(nearest, std::abs(outward(p) - halfway));
    glm::vec3 top = ends.inner;
    bool found = false;
    for (const glm::vec3& p : points)
        if (std::abs(outward(p) - halfway) <= nearest + 0.5f * width &&
            (!found || glm::dot(p, f.up) > glm::dot(top, f.up))) {
            top = p;
            found = true;
        }
    ends.top = top + sign * (halfway - outward(top)) * f.left;
    return ends;
}

// The parts of the surfaces that hold no point, split at the mirror plane: (side sign, points) pairs.
std::vector<std::pair<float, std::vector<glm::vec3>>> candidateHalves(const Context& c)
{
    std::set<int> holders;
    for (const PlacedPoint& p : c.placement().points)
        holders.insert(p.point.surface);
    std::vector<std::pair<float, std::vector<glm::vec3>>> halves;
    const ModelGeometry& model = c.target().model();
    for (std::size_t s = 0; s < model.size(); ++s) {
        if (holders.contains(int(s)))
            continue;
        // Each part, and all of them together (brows made of many small strands or tufts).
        std::vector<std::vector<glm::vec3>> parts = connectedParts(model[s]);
        if (parts.size() > 1) {
            std::vector<glm::vec3> all;
            for (const std::vector<glm::vec3>& part : parts)
                all.insert(all.end(), part.begin(), part.end());
            parts.push_back(std::move(all));
        }
        for (const std::vector<glm::vec3>& part : parts) {
            std::vector<glm::vec3> left, right;
            for (const glm::vec3& p : part)
                (c.frame().across(p) >= 0.0f ? left : right).push_back(p);
            halves.push_back({1.0f, std::move(left)});
            halves.push_back({-1.0f, std::move(right)});
        }
    }
    return halves;
}

}  // namespace

void refineBrows(Context& c, const RefinementOptions& o)
{
    const auto halves = candidateHalves(c);
    for (const Side& side : {Side{1.0f, {4, 1}, {4, 3}, {4, 5}, {3, 5}}, Side{-1.0f, {4, 2}, {4, 4}, {4, 6}, {3, 6}}}) {
        const int skin = c.surfaceOf(side.inner);
        const std::optional<glm::vec3> pupil = c.position(side.pupil);
        if (skin < 0 || !pupil)
            continue;
        // The guide's brow, to choose between several brow-like parts.
        glm::vec3 guess(0.0f);
        int guessed = 0;
        for (FeaturePointId id : {side.inner, side.top, side.outer})
            if (const auto p = c.position(id)) {
                guess += *p;
                ++guessed;
            }
        guess /= float(std::max(guessed, 1));
        const std::vector<glm::vec3>* best = nullptr;
        for (const auto& [sign, points] : halves)
            if (sign == side.sign && browLike(c, points, skin, c.surfaceOf(side.pupil), *pupil, sign, o) &&
                (!best || glm::length(mean(points) - guess) < glm::length(mean(*best) - guess)))
                best = &points;
        if (!best)
            continue;
        const BrowEnds ends = browEnds(c.frame(), *best, side.sign);
        const std::pair<FeaturePointId, glm::vec3> targets[] = {
            {side.inner, ends.inner}, {side.top, ends.top}, {side.outer, ends.outer}};
        const char* what[] = {"inner end", "top edge", "outer end"};
        for (int i = 0; i < 3; ++i) {
            const auto& [id, at] = targets[i];
            if (!c.movable(id))
                continue;
            // Under the brow: the skin point nearest to it (the card floats along the skin's normal).
            const VertexRef n = c.target().nearestOn(skin, at);
            if (n.surface < 0)
                continue;
            const VertexRef v = c.freeVertexNear(skin, c.target().closestPoint(skin, n.vertex, at), id);
            if (v.surface >= 0)
                c.move(id, v, 0.9f, std::string("on the skin under the brow mesh's ") + what[i]);
        }
    }
}

}  // namespace fdp::detect::refinement
