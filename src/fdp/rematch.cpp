#include "rematch.h"

#include "vertex_grid.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace fdp {
namespace {

// Without surface records, a vertex that moved by more than this fraction of the model's size is not trusted
// to be "the same vertex, moved": a re-modelling that large has usually renumbered the surface too.
constexpr float kSmallMoveFraction = 0.05f;

enum ClaimSet { kPointClaims, kUpperLipClaims, kLowerLipClaims };

// A point or a lip vertex, as re-matching sees it.
struct Item {
    int oldSurface = -1, oldVertex = -1;
    Position oldPosition;
    bool hasPosition = true;    // false: the old "UL s.v" form
    bool positionOnly = false;  // a point without surface.vertex
    ClaimSet claims = kPointClaims;

    bool decided = false;
    bool inPlaceAmongTwins = false;  // at its vertex, but coincident duplicates of it exist
    MatchOutcome outcome = MatchOutcome::NeedsRepositioning;
    int newSurface = -1, newVertex = -1;
    Position newPosition;
    std::vector<VertexRef> candidates;
};

glm::vec3 toVec(const Position& p) { return {p.x, p.y, p.z}; }
Position toPosition(const glm::vec3& v) { return {v.x, v.y, v.z}; }
bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string_view trimRight(std::string_view s)
{
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\f' || s.back() == '\v'))
        s.remove_suffix(1);
    return s;
}

class Matcher {
public:
    Matcher(const FdpFile& file, const ModelGeometry& model, const RematchOptions& options)
        : m_file(file), m_model(model), m_diagonal(boundingDiagonal(model)),
          m_tolerance(options.tolerance > 0.0f && std::isfinite(options.tolerance) ? options.tolerance
                                                                                   : 1e-5f * m_diagonal),
          m_grid(model, m_tolerance)
    {}

    void run(std::vector<Item>& items)
    {
        for (Item& item : items)
            keepIfInPlace(item);
        for (Item& item : items)
            findCandidates(item);
        estimateShifts(items);
        for (Item& item : items)
            resolveTwins(item);
        for (Item& item : items)
            reindex(item);
        for (Item& item : items)
            updateOrFlag(item);
    }

private:
    const glm::vec3* vertexAt(int surface, int vertex) const
    {
        if (surface < 0 || vertex < 0 || std::size_t(surface) >= m_model.size() ||
            std::size_t(vertex) >= m_model[std::size_t(surface)].positions.size())
            return nullptr;
        const glm::vec3* p = &m_model[std::size_t(surface)].positions[std::size_t(vertex)];
        return finite(*p) ? p : nullptr;
    }

    void decide(Item& item, MatchOutcome outcome, int surface, int vertex, Position position)
    {
        item.decided = true;
        item.outcome = outcome;
        item.newSurface = surface;
        item.newVertex = vertex;
        item.newPosition = position;
        if (surface >= 0)
            m_claimed[item.claims].insert({surface, vertex});
    }

    void keepIfInPlace(Item& item)
    {
        if (item.positionOnly)
            return;
        const glm::vec3* current = vertexAt(item.oldSurface, item.oldVertex);
        if (!item.hasPosition) {
            // Nothing to compare with: the index is all the file says, so a valid one is kept as it is.
            if (current)
                decide(item, MatchOutcome::Kept, item.oldSurface, item.oldVertex, toPosition(*current));
            else
                decide(item, MatchOutcome::NeedsRepositioning, -1, -1, item.oldPosition);
            return;
        }
        if (current && glm::length(*current - toVec(item.oldPosition)) <= m_tolerance) {
            ++m_kept[item.oldSurface];
            item.candidates = m_grid.near(toVec(item.oldPosition));
            if (item.candidates.size() > 1)
                item.inPlaceAmongTwins = true;  // decided once the surface's index shift is known
            else
                decide(item, MatchOutcome::Kept, item.oldSurface, item.oldVertex, item.oldPosition);
        }
    }

    void findCandidates(Item& item)
    {
        if (!item.decided && !item.inPlaceAmongTwins)
            item.candidates = m_grid.near(toVec(item.oldPosition));
    }

    // A seam duplicated by the exporter: the upper lip's vertex and the lower lip's share a position, so a
    // shifted numbering can put the other twin at the old index. Follow the surface's shift when it lands on
    // a twin; otherwise the item is where it was.
    void resolveTwins(Item& item)
    {
        if (!item.inPlaceAmongTwins)
            return;
        const auto it = m_shift.find(item.oldSurface);
        const VertexRef shifted{item.oldSurface, item.oldVertex + (it == m_shift.end() ? 0 : it->second)};
        if (it != m_shift.end() && it->second != 0 &&
            std::find(item.candidates.begin(), item.candidates.end(), shifted) != item.candidates.end()) {
            decide(item, MatchOutcome::Reindexed, shifted.surface, shifted.vertex,
                   toPosition(*vertexAt(shifted.surface, shifted.vertex)));
            ++m_reindexed[item.oldSurface];
        } else {
            decide(item, MatchOutcome::Kept, item.oldSurface, item.oldVertex, item.oldPosition);
        }
    }

    // The name the item's surface had when the file was written; empty optional without records.
    std::optional<std::string_view> recordedName(int surface) const
    {
        for (const FdpFile::SurfaceRecord& record : m_file.surfaces)
            if (record.index == surface)
                return std::string_view(record.name);
        return std::nullopt;
    }

    bool onRecordedSurface(const Item& item, int surface) const
    {
        if (item.positionOnly)
            return true;  // no surface to prefer
        if (m_file.surfaces.empty())
            return surface == item.oldSurface;
        const auto name = recordedName(item.oldSurface);
        return name && trimRight(*name) == trimRight(m_model[std::size_t(surface)].name);
    }

    // Exporters that add vertices before a point usually add them in one run, so every vertex of a surface
    // moves by the same amount. The median shift of the unambiguous matches tells coincident duplicates apart.
    void estimateShifts(const std::vector<Item>& items)
    {
        std::map<int, std::vector<int>> shifts;
        for (const Item& item : items)
            if (!item.decided && !item.positionOnly && item.candidates.size() == 1 &&
                onRecordedSurface(item, item.candidates.front().surface))
                shifts[item.oldSurface].push_back(item.candidates.front().vertex - item.oldVertex);
        for (auto& [surface, values] : shifts) {
            std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
            m_shift[surface] = values[values.size() / 2];
        }
    }

    void reindex(Item& item)
    {
        if (item.decided || item.candidates.empty())
            return;
        const auto it = m_shift.find(item.oldSurface);
        const long expected = long(item.oldVertex) + (it == m_shift.end() ? 0 : it->second);
        const auto rank = [&](const VertexRef& c) {
            return std::make_tuple(!onRecordedSurface(item, c.surface), m_claimed[item.claims].count(c) != 0,
                                   item.positionOnly ? 0 : std::abs(c.surface - item.oldSurface),
                                   item.positionOnly ? 0 : std::labs(long(c.vertex) - expected), c.surface, c.vertex);
        };
        const VertexRef best =
            *std::min_element(item.candidates.begin(), item.candidates.end(),
                              [&](const VertexRef& a, const VertexRef& b) { return rank(a) < rank(b); });
        decide(item, MatchOutcome::Reindexed, best.surface, best.vertex,
               toPosition(*vertexAt(best.surface, best.vertex)));
        if (item.oldSurface >= 0)
            ++m_reindexed[item.oldSurface];
    }

    bool layoutUnchanged(const Item& item, const glm::vec3& current) const
    {
        const SurfaceGeometry& surface = m_model[std::size_t(item.oldSurface)];
        if (!m_file.surfaces.empty()) {
            for (const FdpFile::SurfaceRecord& record : m_file.surfaces)
                if (record.index == item.oldSurface)
                    return std::size_t(record.vertexCount) == surface.positions.size() &&
                           trimRight(record.name) == trimRight(surface.name);
            return false;
        }
        // No records: trust the index only when the surface's other items say its numbering held.
        const auto count = [](const std::map<int, int>& m, int key) {
            const auto it = m.find(key);
            return it == m.end() ? 0 : it->second;
        };
        return count(m_reindexed, item.oldSurface) == 0 && count(m_kept, item.oldSurface) > 0 &&
               glm::length(current - toVec(item.oldPosition)) < kSmallMoveFraction * m_diagonal;
    }

    void updateOrFlag(Item& item)
    {
        if (item.decided)
            return;
        const glm::vec3* current = item.positionOnly ? nullptr : vertexAt(item.oldSurface, item.oldVertex);
        if (current && layoutUnchanged(item, *current))
            decide(item, MatchOutcome::PositionUpdated, item.oldSurface, item.oldVertex, toPosition(*current));
        else
            decide(item, MatchOutcome::NeedsRepositioning, -1, -1, item.oldPosition);
    }

    const FdpFile& m_file;
    const ModelGeometry& m_model;
    float m_diagonal;
    float m_tolerance;
    VertexGrid m_grid;
    std::map<int, int> m_kept, m_reindexed;  // per old surface, items with a position
    std::map<int, int> m_shift;
    std::set<VertexRef> m_claimed[3];
};

Item itemOf(const FeaturePoint& p)
{
    Item item;
    item.positionOnly = p.positionOnly() || p.surface < 0;
    item.oldSurface = item.positionOnly ? -1 : p.surface;
    item.oldVertex = item.positionOnly ? -1 : p.vertex;
    item.oldPosition = p.position;
    return item;
}

Item itemOf(const LipVertex& lip, ClaimSet claims)
{
    Item item;
    item.oldSurface = lip.surface;
    item.oldVertex = lip.vertex;
    item.oldPosition = lip.position;
    item.hasPosition = lip.hasPosition;
    item.claims = claims;
    return item;
}

std::string countText(int n, const char* one, const char* many)
{
    return std::to_string(n) + ' ' + (n == 1 ? one : many);
}

}  // namespace

std::string_view outcomeName(MatchOutcome outcome)
{
    switch (outcome) {
        case MatchOutcome::Kept: return "kept";
        case MatchOutcome::Reindexed: return "re-indexed";
        case MatchOutcome::PositionUpdated: return "position updated";
        case MatchOutcome::NeedsRepositioning: return "flagged";
    }
    return "flagged";
}

int RematchReport::count(MatchOutcome outcome) const
{
    return int(std::count_if(points.begin(), points.end(), [&](const PointMatch& m) { return m.outcome == outcome; }) +
               std::count_if(lips.begin(), lips.end(), [&](const LipMatch& m) { return m.outcome == outcome; }));
}

bool RematchReport::anyChanged() const { return count(MatchOutcome::Kept) != int(points.size() + lips.size()); }

bool RematchReport::anyFlagged() const { return count(MatchOutcome::NeedsRepositioning) > 0; }

std::string RematchReport::summary() const
{
    const auto tally = [](const auto& list, MatchOutcome outcome) {
        return int(std::count_if(list.begin(), list.end(), [&](const auto& m) { return m.outcome == outcome; }));
    };
    std::string out;
    if (points.empty()) {
        out = "no points";
    } else {
        out = countText(tally(points, MatchOutcome::Kept), "point kept", "points kept");
        if (const int n = tally(points, MatchOutcome::Reindexed))
            out += ", " + std::to_string(n) + " re-indexed";
        if (const int n = tally(points, MatchOutcome::PositionUpdated))
            out += ", " + std::to_string(n) + " position updated";
        if (const int n = tally(points, MatchOutcome::NeedsRepositioning)) {
            out += ", " + countText(n, "needs", "need") + " re-positioning (";
            bool first = true;
            for (const PointMatch& m : points)
                if (m.outcome == MatchOutcome::NeedsRepositioning) {
                    out += (first ? "" : ", ") + formatFeaturePointId(m.id);
                    first = false;
                }
            out += ')';
        }
    }
    if (!lips.empty()) {
        out += "; lip vertices: " + std::to_string(tally(lips, MatchOutcome::Kept)) + " kept";
        if (const int n = tally(lips, MatchOutcome::Reindexed))
            out += ", " + std::to_string(n) + " re-indexed";
        if (const int n = tally(lips, MatchOutcome::PositionUpdated))
            out += ", " + std::to_string(n) + " position updated";
        if (const int n = tally(lips, MatchOutcome::NeedsRepositioning)) {
            out += ", " + std::to_string(n) + " removed (";
            bool first = true;
            for (const LipMatch& m : lips)
                if (m.outcome == MatchOutcome::NeedsRepositioning) {
                    out += std::string(first ? "" : ", ") + (m.upper ? "UL " : "LL ") + std::to_string(m.listIndex);
                    first = false;
                }
            out += ')';
        }
    }
    return out;
}

RematchResult rematch(const FdpFile& file, const ModelGeometry& model, const RematchOptions& options)
{
    std::vector<Item> items;
    items.reserve(file.points.size() + file.upperLip.size() + file.lowerLip.size());
    for (const FeaturePoint& p : file.points)
        items.push_back(itemOf(p));
    for (const LipVertex& lip : file.upperLip)
        items.push_back(itemOf(lip, kUpperLipClaims));
    for (const LipVertex& lip : file.lowerLip)
        items.push_back(itemOf(lip, kLowerLipClaims));
    Matcher(file, model, options).run(items);

    RematchResult result;
    result.file = file;
    result.file.surfaces = surfaceRecords(model);
    std::size_t next = 0;
    for (FeaturePoint& p : result.file.points) {
        const Item& item = items[next++];
        result.report.points.push_back({p.id(), item.outcome, item.oldSurface, item.oldVertex, item.newSurface,
                                        item.newVertex, item.oldPosition, item.newPosition});
        p.surface = item.newSurface;
        p.vertex = item.newVertex;
        p.position = item.newPosition;
    }
    std::stable_sort(result.report.points.begin(), result.report.points.end(),
                     [](const PointMatch& a, const PointMatch& b) {
                         return unsigned(catalogueIndex(a.id)) < unsigned(catalogueIndex(b.id));
                     });
    result.file.oldFormat = std::any_of(result.file.points.begin(), result.file.points.end(),
                                        [](const FeaturePoint& p) { return p.positionOnly(); });

    for (auto* list : {&result.file.upperLip, &result.file.lowerLip}) {
        const bool upper = list == &result.file.upperLip;
        std::vector<LipVertex> kept;
        for (std::size_t i = 0; i < list->size(); ++i) {
            const Item& item = items[next++];
            result.report.lips.push_back({upper, int(i), item.outcome, item.oldSurface, item.oldVertex, item.newSurface,
                                          item.newVertex, item.oldPosition, item.newPosition});
            if (item.outcome == MatchOutcome::NeedsRepositioning)
                continue;
            kept.push_back({item.newPosition, item.newSurface, item.newVertex, true});
        }
        *list = std::move(kept);
    }
    return result;
}

}  // namespace fdp
