#include "lip_classification.h"

#include "fdp/vertex_ref.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

namespace fdp {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

constexpr std::array<FeaturePointId, 18> kRequired = {{{2, 2},
                                                       {2, 3},
                                                       {2, 4},
                                                       {2, 5},
                                                       {2, 6},
                                                       {2, 7},
                                                       {2, 8},
                                                       {2, 9},
                                                       {2, 10},
                                                       {8, 1},
                                                       {8, 2},
                                                       {8, 3},
                                                       {8, 4},
                                                       {8, 5},
                                                       {8, 6},
                                                       {8, 7},
                                                       {8, 8},
                                                       {9, 15}}};

// The points that lie on the lips: their surfaces carry the region.
constexpr std::array<FeaturePointId, 16> kOnTheLips = {{{2, 2},
                                                        {2, 3},
                                                        {2, 4},
                                                        {2, 5},
                                                        {2, 6},
                                                        {2, 7},
                                                        {2, 8},
                                                        {2, 9},
                                                        {8, 1},
                                                        {8, 2},
                                                        {8, 3},
                                                        {8, 4},
                                                        {8, 5},
                                                        {8, 6},
                                                        {8, 7},
                                                        {8, 8}}};

// Corner to corner, left (2.4) to right (2.5).
constexpr std::array<FeaturePointId, 5> kUpperContour = {{{2, 4}, {2, 6}, {2, 2}, {2, 7}, {2, 5}}};
constexpr std::array<FeaturePointId, 5> kLowerContour = {{{2, 4}, {2, 8}, {2, 3}, {2, 9}, {2, 5}}};

struct PlacedPoint {
    VertexRef ref;
    glm::vec3 position{0.0f};
};

using PlacedPoints = std::map<FeaturePointId, PlacedPoint>;

bool onModel(const FeaturePoint& p, const ModelGeometry& model)
{
    if (p.positionOnly() || p.surface < 0 || std::size_t(p.surface) >= model.size())
        return false;
    const auto& positions = model[std::size_t(p.surface)].positions;
    if (std::size_t(p.vertex) >= positions.size())
        return false;
    const glm::vec3 q = positions[std::size_t(p.vertex)];
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

std::string idList(const std::vector<FeaturePointId>& ids)
{
    std::string text;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        text += i == 0 ? "" : (i + 1 == ids.size() ? " and " : ", ");
        text += formatFeaturePointId(ids[i]);
    }
    return text;
}

std::optional<LipFrame> frameOf(const PlacedPoints& points, std::string& why)
{
    const glm::vec3 left = points.at({8, 3}).position, right = points.at({8, 4}).position;
    LipFrame frame;
    frame.mouthWidth = glm::length(left - right);
    if (!(frame.mouthWidth > 0.0f)) {
        why = "the outer lip corners 8.3 and 8.4 are on the same spot: the lips have no width to judge them by";
        return std::nullopt;
    }
    frame.origin = (left + right) * 0.5f;
    frame.x = (left - right) / frame.mouthWidth;
    glm::vec3 up = points.at({9, 15}).position - frame.origin;
    up -= frame.x * glm::dot(up, frame.x);
    if (!(glm::length(up) > 0.05f * frame.mouthWidth)) {
        why =
            "9.15 (bottom middle edge of nose) lies on the line through the lip corners 8.3 and 8.4: cannot tell "
            "up from down at the mouth";
        return std::nullopt;
    }
    frame.y = glm::normalize(up);
    frame.z = glm::cross(frame.x, frame.y);
    if (!(frame.project(points.at({2, 10}).position).y < 0.0f)) {
        why = "2.10 (chin boss) is not below the lip corners, as seen from 9.15: check 2.10, 8.3, 8.4 and 9.15";
        return std::nullopt;
    }
    return frame;
}

// > 0 when c lies to the left of a->b (counter-clockwise), in units of length squared.
float orient(glm::vec2 a, glm::vec2 b, glm::vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// The region's vertices on the lip surfaces, their edges (compressed rows) and where each vertex sits.
struct RegionGraph {
    std::vector<VertexRef> refs;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> projected;
    std::vector<std::uint8_t> inCornerZone;  // 1 near 2.4 or 2.5, where the lips meet: no front walks there
    std::vector<std::uint32_t> edgeStart;    // refs.size() + 1
    std::vector<std::uint32_t> edgeTarget;
    std::vector<float> edgeLength;
    std::map<int, std::vector<int>> localIndex;  // surface -> region index per vertex, -1 outside

    int indexOf(VertexRef r) const
    {
        const auto it = localIndex.find(r.surface);
        if (it == localIndex.end() || r.vertex < 0 || std::size_t(r.vertex) >= it->second.size())
            return -1;
        return it->second[std::size_t(r.vertex)];
    }
};

RegionGraph regionOf(const ModelGeometry& model, const std::vector<int>& surfaces, const LipFrame& frame,
                     const PlacedPoints& points, const LipOptions& options)
{
    const float margin = options.regionMargin * frame.mouthWidth;
    const float xMin = frame.project(points.at({8, 4}).position).x - margin;
    const float xMax = frame.project(points.at({8, 3}).position).x + margin;
    const float yMax = frame.project(points.at({9, 15}).position).y + margin;
    const float yMin = frame.project(points.at({2, 10}).position).y - margin;
    float deepest = kInfinity;
    for (const FeaturePointId id : kOnTheLips)
        deepest = std::min(deepest, frame.depth(points.at(id).position));
    const float zMin = deepest - options.depthMargin * frame.mouthWidth;

    RegionGraph g;
    for (const int s : surfaces) {
        const auto& positions = model[std::size_t(s)].positions;
        std::vector<int>& local = g.localIndex[s];
        local.assign(positions.size(), -1);
        for (std::size_t v = 0; v < positions.size(); ++v) {
            const glm::vec3 p = positions[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                continue;
            const glm::vec2 q = frame.project(p);
            if (q.x < xMin || q.x > xMax || q.y < yMin || q.y > yMax || frame.depth(p) < zMin)
                continue;
            local[v] = int(g.refs.size());
            g.refs.push_back({s, int(v)});
            g.positions.push_back(p);
            g.projected.push_back(q);
        }
    }
    // Both directions of every triangle edge inside the region, gathered as pairs and then sorted into rows.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (const int s : surfaces) {
        const std::vector<int>& local = g.localIndex[s];
        const TriangleView& triangles = model[std::size_t(s)].triangles;
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            const TriangleView::Triangle tri = triangles[t];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
                if (a >= local.size() || b >= local.size() || local[a] < 0 || local[b] < 0 || a == b)
                    continue;
                pairs.emplace_back(std::uint32_t(local[a]), std::uint32_t(local[b]));
                pairs.emplace_back(std::uint32_t(local[b]), std::uint32_t(local[a]));
            }
        }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    g.edgeStart.assign(g.refs.size() + 1, 0);
    for (const auto& [a, b] : pairs)
        ++g.edgeStart[a + 1];
    for (std::size_t i = 1; i < g.edgeStart.size(); ++i)
        g.edgeStart[i] += g.edgeStart[i - 1];
    g.edgeTarget.reserve(pairs.size());
    g.edgeLength.reserve(pairs.size());
    for (const auto& [a, b] : pairs) {
        g.edgeTarget.push_back(b);
        g.edgeLength.push_back(glm::length(g.positions[a] - g.positions[b]));
    }
    return g;
}

// How far p lies above the mouth line, continued beyond the inner corners along the base line (in frame y).
float aboveMouthLine(const LipClassification& c, glm::vec2 p)
{
    const glm::vec2 along = glm::normalize(c.baseLine[1] - c.baseLine[0]);
    std::array<glm::vec2, 7> line;
    line[0] = c.mouthLine.back() - along * c.frame.mouthWidth;  // beyond 2.5, the right corner
    for (std::size_t i = 0; i < 5; ++i)
        line[i + 1] = c.mouthLine[4 - i];
    line[6] = c.mouthLine.front() + along * c.frame.mouthWidth;  // beyond 2.4
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const glm::vec2 a = line[i], b = line[i + 1];
        if (i + 2 == line.size() || (p.x <= b.x && b.x > a.x)) {
            const float t = (p.x - a.x) / (b.x - a.x);
            return p.y - (a.y + t * (b.y - a.y));
        }
    }
    return 0.0f;
}

// Which traced inner contour a vertex lies on: kOnUpper, kOnLower, both (a welded seam) or neither.
constexpr std::uint8_t kOnUpper = 1, kOnLower = 2;

// Distance over region edges from the nearest seed; infinity where no path leads. No front enters a corner zone;
// with `contours`, none walks an edge from a vertex only on one traced contour to one only on the other: that
// edge bridges the mouth opening.
std::vector<float> distancesFrom(const RegionGraph& g, const std::vector<int>& seeds,
                                 const std::vector<std::uint8_t>* contours)
{
    std::vector<float> distance(g.refs.size(), kInfinity);
    using Entry = std::pair<float, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (const int s : seeds) {
        distance[std::size_t(s)] = 0.0f;
        queue.emplace(0.0f, std::uint32_t(s));
    }
    while (!queue.empty()) {
        const auto [d, a] = queue.top();
        queue.pop();
        if (d > distance[a])
            continue;
        for (std::uint32_t e = g.edgeStart[a]; e < g.edgeStart[a + 1]; ++e) {
            const std::uint32_t b = g.edgeTarget[e];
            if (g.inCornerZone[b])
                continue;
            const float next = d + g.edgeLength[e];
            if (!(next < distance[b]))
                continue;
            if (contours && ((*contours)[a] ^ (*contours)[b]) == (kOnUpper | kOnLower) &&
                ((*contours)[a] & (*contours)[b]) == 0)
                continue;
            distance[b] = next;
            queue.emplace(next, b);
        }
    }
    return distance;
}

// The shortest way over region edges (corner zones included) from `from` to `to`, both ends included; empty when
// there is none.
std::vector<int> shortestPath(const RegionGraph& g, int from, int to)
{
    std::vector<float> distance(g.refs.size(), kInfinity);
    std::vector<int> parent(g.refs.size(), -1);
    using Entry = std::pair<float, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    distance[std::size_t(from)] = 0.0f;
    queue.emplace(0.0f, std::uint32_t(from));
    while (!queue.empty()) {
        const auto [d, a] = queue.top();
        queue.pop();
        if (int(a) == to)
            break;
        if (d > distance[a])
            continue;
        for (std::uint32_t e = g.edgeStart[a]; e < g.edgeStart[a + 1]; ++e) {
            const std::uint32_t b = g.edgeTarget[e];
            if (d + g.edgeLength[e] < distance[b]) {
                distance[b] = d + g.edgeLength[e];
                parent[b] = int(a);
                queue.emplace(distance[b], b);
            }
        }
    }
    std::vector<int> path;
    if (std::isinf(distance[std::size_t(to)]))
        return path;
    for (int v = to; v >= 0; v = parent[std::size_t(v)])
        path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

// Marks the mesh's way along one inner contour, point to point from corner to corner, with `bit`. A point off the
// region, or no way between two points, leaves that stretch unmarked.
void traceContour(const RegionGraph& g, const PlacedPoints& points, const std::array<FeaturePointId, 5>& contour,
                  std::uint8_t bit, std::vector<std::uint8_t>& marks)
{
    for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
        const int from = g.indexOf(points.at(contour[i]).ref), to = g.indexOf(points.at(contour[i + 1]).ref);
        if (from < 0 || to < 0)
            continue;
        for (const int v : shortestPath(g, from, to))
            marks[std::size_t(v)] |= bit;
    }
}

// A contour's own vertices outside the corner zones: where its front starts.
std::vector<int> seedsOf(const RegionGraph& g, const std::vector<std::uint8_t>& marks, std::uint8_t bit)
{
    std::vector<int> seeds;
    for (std::size_t i = 0; i < marks.size(); ++i)
        if (marks[i] == bit && !g.inCornerZone[i])
            seeds.push_back(int(i));
    return seeds;
}

// Whether the mesh joins the lips across the opening: the upper contour's front reaches the lower contour in less
// than the corner zone's diameter, when the way round a zone is at least half its circumference.
bool joinedAcrossOpening(const std::vector<float>& fromUpper, const std::vector<int>& lowerSeeds, float cornerRadius)
{
    float through = kInfinity;
    for (const int s : lowerSeeds)
        through = std::min(through, fromUpper[std::size_t(s)]);
    return through < 2.0f * cornerRadius;
}

}  // namespace

std::string_view lipName(Lip lip) { return lip == Lip::Upper ? "upper" : "lower"; }

std::span<const FeaturePointId> lipModeRequiredPoints() { return kRequired; }

glm::vec2 LipFrame::project(const glm::vec3& p) const
{
    const glm::vec3 d = p - origin;
    return {glm::dot(d, x), glm::dot(d, y)};
}

float LipFrame::depth(const glm::vec3& p) const { return glm::dot(p - origin, z); }

int LipClassification::indexOf(int surface, int vertex) const
{
    const auto it = std::lower_bound(vertices.begin(), vertices.end(), VertexRef{surface, vertex},
                                     [](const LipVertexClass& c, const VertexRef& key) {
                                         return VertexRef{c.surface, c.vertex} < key;
                                     });
    return it != vertices.end() && it->surface == surface && it->vertex == vertex ? int(it - vertices.begin()) : -1;
}

int LipClassification::doubtfulCount() const
{
    return int(std::count_if(vertices.begin(), vertices.end(), [](const LipVertexClass& c) { return c.doubtful(); }));
}

LipAdmission checkLipAdmission(const FdpFile& file, const ModelGeometry& model,
                               std::span<const FeaturePointId> alsoRequired)
{
    std::vector<FeaturePointId> wanted(kRequired.begin(), kRequired.end());
    wanted.insert(wanted.end(), alsoRequired.begin(), alsoRequired.end());
    std::sort(wanted.begin(), wanted.end(),
              [](FeaturePointId a, FeaturePointId b) { return catalogueIndex(a) < catalogueIndex(b); });
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());

    LipAdmission admission;
    for (const FeaturePointId id : wanted) {
        const FeaturePoint* p = file.find(id);
        if (!p)
            admission.missing.push_back(id);
        else if (!onModel(*p, model))
            admission.offModel.push_back(id);
    }
    if (!admission.missing.empty())
        admission.message = "Lip mode needs " + idList(admission.missing) +
                            (admission.missing.size() == 1 ? ", which is" : ", which are") + " not defined yet.";
    if (!admission.offModel.empty())
        admission.message += std::string(admission.message.empty() ? "" : " ") + "Lip mode needs " +
                             idList(admission.offModel) + " on vertices of this model; " +
                             (admission.offModel.size() == 1 ? "it is" : "they are") +
                             " not (re-match the points or place them again).";
    if (!admission.message.empty())
        return admission;

    PlacedPoints points;
    for (const FeaturePointId id : kRequired) {
        const FeaturePoint* p = file.find(id);
        points[id] = {{p->surface, p->vertex}, model[std::size_t(p->surface)].positions[std::size_t(p->vertex)]};
    }
    std::string why;
    if (!frameOf(points, why))
        admission.message = "Lip mode cannot judge the lips: " + why + ".";
    return admission;
}

namespace {

// The admitted points at their model vertices.
PlacedPoints placedPointsOf(const FdpFile& file, const ModelGeometry& model)
{
    PlacedPoints points;
    for (const FeaturePointId id : kRequired) {
        const FeaturePoint* p = file.find(id);
        points[id] = {{p->surface, p->vertex}, model[std::size_t(p->surface)].positions[std::size_t(p->vertex)]};
    }
    return points;
}

// The frame, the lip surfaces and, in the frame's projection, the inner contours, mouth line and base line.
LipClassification mouthGeometryOf(const PlacedPoints& points, const LipOptions& options)
{
    std::string why;
    LipClassification c;
    c.frame = *frameOf(points, why);
    c.options = options;
    for (const FeaturePointId id : kOnTheLips)
        c.surfaces.push_back(points.at(id).ref.surface);
    std::sort(c.surfaces.begin(), c.surfaces.end());
    c.surfaces.erase(std::unique(c.surfaces.begin(), c.surfaces.end()), c.surfaces.end());
    for (std::size_t i = 0; i < 5; ++i) {
        c.upperContour[i] = c.frame.project(points.at(kUpperContour[i]).position);
        c.lowerContour[i] = c.frame.project(points.at(kLowerContour[i]).position);
        c.mouthLine[i] = (c.upperContour[i] + c.lowerContour[i]) * 0.5f;
    }
    c.baseLine = {c.frame.project(points.at({2, 5}).position), c.frame.project(points.at({2, 4}).position)};
    return c;
}

void markCornerZones(RegionGraph& g, const std::array<glm::vec2, 2>& baseLine, float cornerRadius)
{
    g.inCornerZone.resize(g.refs.size());
    for (std::size_t i = 0; i < g.refs.size(); ++i)
        g.inCornerZone[i] = glm::length(g.projected[i] - baseLine[0]) <= cornerRadius ||
                            glm::length(g.projected[i] - baseLine[1]) <= cornerRadius;
}

// How far each region vertex is, over the mesh, from the upper and from the lower lip's inner contour.
struct LipDistances {
    std::vector<float> fromUpper, fromLower;
    bool lipsJoinedAcrossOpening = false;
};

LipDistances distancesFromTheLips(const RegionGraph& g, const PlacedPoints& points, float cornerRadius)
{
    std::vector<std::uint8_t> contours(g.refs.size(), 0);
    traceContour(g, points, kUpperContour, kOnUpper, contours);
    traceContour(g, points, kLowerContour, kOnLower, contours);
    const std::vector<int> upperSeeds = seedsOf(g, contours, kOnUpper);
    const std::vector<int> lowerSeeds = seedsOf(g, contours, kOnLower);
    LipDistances d;
    d.fromUpper = distancesFrom(g, upperSeeds, nullptr);
    d.lipsJoinedAcrossOpening = joinedAcrossOpening(d.fromUpper, lowerSeeds, cornerRadius);
    if (d.lipsJoinedAcrossOpening) {
        d.fromUpper = distancesFrom(g, upperSeeds, &contours);
        d.fromLower = distancesFrom(g, lowerSeeds, &contours);
    } else {
        d.fromLower = distancesFrom(g, lowerSeeds, nullptr);
    }
    return d;
}

LipVertexClass classifyVertex(const LipClassification& c, const RegionGraph& g, std::size_t i,
                              const LipDistances& distances)
{
    const float ambiguity = c.options.ambiguityMargin * c.frame.mouthWidth;
    // Base line from the right corner 2.5 to the left corner 2.4: "above" is to its left.
    const glm::vec2 b0 = c.baseLine[0], b1 = c.baseLine[1];
    LipVertexClass v;
    v.surface = g.refs[i].surface;
    v.vertex = g.refs[i].vertex;
    v.byFmcRule = orient(b0, b1, g.projected[i]) >= 0.0f ? Lip::Upper : Lip::Lower;
    v.upperDistance = distances.fromUpper[i];
    v.lowerDistance = distances.fromLower[i];
    // Where the distances over the mesh cannot decide, the side of the mouth line does.
    const float above = aboveMouthLine(c, g.projected[i]);
    const Lip bySide = above > 0.0f ? Lip::Upper : (above < 0.0f ? Lip::Lower : v.byFmcRule);
    const float difference = v.upperDistance - v.lowerDistance;  // NaN when neither front arrived
    const float along = glm::dot(g.projected[i] - b0, b1 - b0) / glm::dot(b1 - b0, b1 - b0);
    if (along < -1e-4f || along > 1.0f + 1e-4f) {
        // Beyond the inner corners the lips have met and nothing parts them: what lies there is corner and
        // cheek skin, which the continued mouth line divides as well as anything.
        v.estimate = bySide;
        v.ambiguous = std::isnan(difference) && !g.inCornerZone[i];
    } else if (g.inCornerZone[i]) {
        v.ambiguous = std::fabs(above) <= ambiguity;
        v.estimate = bySide;
    } else if (!(std::fabs(difference) > ambiguity)) {
        v.ambiguous = true;
        v.estimate = bySide;
    } else {
        v.estimate = difference < 0.0f ? Lip::Upper : Lip::Lower;
    }
    return v;
}

}  // namespace

LipClassificationResult classifyLips(const FdpFile& file, const ModelGeometry& model, const LipOptions& options)
{
    LipClassificationResult result;
    result.admission = checkLipAdmission(file, model);
    if (!result.admission.admitted())
        return result;

    const PlacedPoints points = placedPointsOf(file, model);
    LipClassification c = mouthGeometryOf(points, options);
    RegionGraph g = regionOf(model, c.surfaces, c.frame, points, options);
    const float cornerRadius = options.cornerZone * c.frame.mouthWidth;
    markCornerZones(g, c.baseLine, cornerRadius);
    const LipDistances distances = distancesFromTheLips(g, points, cornerRadius);
    c.lipsJoinedAcrossOpening = distances.lipsJoinedAcrossOpening;
    c.vertices.reserve(g.refs.size());
    for (std::size_t i = 0; i < g.refs.size(); ++i)
        c.vertices.push_back(classifyVertex(c, g, i, distances));
    // Surfaces were visited in ascending order and vertices within each: already ordered for indexOf.
    result.classification = std::move(c);
    return result;
}

LipAssignment estimatedAssignment(const LipClassification& classification)
{
    LipAssignment assignment;
    assignment.reserve(classification.vertices.size());
    for (const LipVertexClass& v : classification.vertices)
        assignment.push_back(v.estimate);
    return assignment;
}

RestoredLipAssignment restoreLipAssignment(const LipClassification& classification, const FdpFile& file)
{
    RestoredLipAssignment restored;
    restored.assignment = estimatedAssignment(classification);
    // 1 upper, 2 lower, 3 both
    std::vector<std::uint8_t> named(classification.vertices.size(), 0);
    for (const auto& [list, bit, outside] : {std::tuple(&file.upperLip, 1, &restored.outsideUpper),
                                             std::tuple(&file.lowerLip, 2, &restored.outsideLower)}) {
        for (const LipVertex& lip : *list) {
            const int index = classification.indexOf(lip.surface, lip.vertex);
            if (index < 0)
                outside->push_back(lip);
            else
                named[std::size_t(index)] |= std::uint8_t(bit);
        }
    }
    for (std::size_t i = 0; i < named.size(); ++i) {
        if (named[i] == 3) {
            ++restored.inBothLists;
        } else if (named[i] != 0) {
            restored.assignment[i] = named[i] == 1 ? Lip::Upper : Lip::Lower;
            ++restored.fromFile;
        }
    }
    return restored;
}

void storeLipAssignment(const LipClassification& classification, const LipAssignment& assignment,
                        const ModelGeometry& model, FdpFile& file)
{
    RestoredLipAssignment kept = restoreLipAssignment(classification, file);
    file.upperLip.clear();
    file.lowerLip.clear();
    for (std::size_t i = 0; i < classification.vertices.size(); ++i) {
        const LipVertexClass& v = classification.vertices[i];
        const Lip lip = i < assignment.size() ? assignment[i] : v.estimate;
        const glm::vec3 p = model[std::size_t(v.surface)].positions[std::size_t(v.vertex)];
        (lip == Lip::Upper ? file.upperLip : file.lowerLip).push_back({{p.x, p.y, p.z}, v.surface, v.vertex, true});
    }
    file.upperLip.insert(file.upperLip.end(), kept.outsideUpper.begin(), kept.outsideUpper.end());
    file.lowerLip.insert(file.lowerLip.end(), kept.outsideLower.begin(), kept.outsideLower.end());
}

}  // namespace fdp
