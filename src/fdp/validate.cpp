#include "validate.h"

#include "face_frame.h"
#include "surface_kind.h"
#include "vertex_ref.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace fdp {
namespace {

using Severity = ValidationIssue::Severity;

// Lateral and vertical tolerances, as fractions of the mouth-to-eyes distance: closer than this to the
// midplane (or to level) is not judged.
constexpr float kSideMargin = 0.02f;
constexpr float kOrderMargin = 0.02f;

// Pairs (a, b) where a lies to the face's left of b, from the descriptions alone: "left corner of left eye"
// is left of its "right corner", and "midpoint between 8.3 and 8.1" lies between them.
const char* const kLeftOf[][2] = {
    {"3.7", "3.11"}, {"3.8", "3.12"}, {"4.5", "4.1"}, {"4.2", "4.6"}, {"2.4", "2.6"}, {"2.7", "2.5"},
    {"2.4", "2.8"},  {"2.9", "2.5"},  {"8.3", "8.5"}, {"8.6", "8.4"}, {"8.3", "8.7"}, {"8.8", "8.4"},
};

// Pairs (a, b) where a lies above b along the face's up (docs/validation.md gives the reasons).
const char* const kAbove[][2] = {
    {"8.1", "8.2"},  {"2.2", "2.3"},   {"8.1", "2.2"},   {"2.3", "8.2"},   {"3.1", "3.3"},    {"3.2", "3.4"},
    {"3.13", "3.9"}, {"3.14", "3.10"}, {"9.15", "8.1"},  {"8.2", "2.10"},  {"2.10", "2.1"},   {"4.3", "3.1"},
    {"4.4", "3.2"},  {"10.1", "10.5"}, {"10.2", "10.6"}, {"10.9", "10.7"}, {"10.10", "10.8"},
};

FeaturePointId idOf(const char* text) { return *parseFeaturePointId(text); }

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// "8.3 (Left corner of outer lip contour)".
std::string named(FeaturePointId id)
{
    const FeaturePointInfo* info = findFeaturePoint(id);
    std::string text = formatFeaturePointId(id);
    if (info && info->standard)
        text += " (" + std::string(info->description) + ")";
    return text;
}

// What a point should sit on.
SurfaceKind expectedKind(FeaturePointId id)
{
    if (id == FeaturePointId{3, 5} || id == FeaturePointId{3, 6})
        return SurfaceKind::Eye;
    if (id.group == 6)
        return SurfaceKind::Tongue;
    if (id.group == 9 && id.index >= 8 && id.index <= 11)
        return SurfaceKind::Teeth;
    return SurfaceKind::Skin;
}

class Validator {
public:
    Validator(const FdpFile& file, const ModelGeometry& model, const PointProfile& profile)
        : m_file(file), m_model(model), m_profile(profile)
    {}

    ValidationReport run()
    {
        checkMissing();
        checkIndices();
        checkSharedVertices();
        checkSurfaces();
        checkGeometry();
        std::stable_sort(m_report.issues.begin(), m_report.issues.end(),
                         [](const ValidationIssue& a, const ValidationIssue& b) {
                             const auto key = [](const ValidationIssue& i) {
                                 return std::make_pair(i.severity == Severity::Error ? 0 : 1,
                                                       i.point ? unsigned(catalogueIndex(*i.point)) + 1 : 0u);
                             };
                             return key(a) < key(b);
                         });
        return std::move(m_report);
    }

private:
    void add(Severity severity, std::optional<FeaturePointId> point, const char* rule, std::string message)
    {
        m_report.issues.push_back({severity, point, rule, std::move(message)});
    }

    std::string surfaceText(int s) const
    {
        return "surface " + std::to_string(s) + " '" + std::string(m_model[std::size_t(s)].name) + "'";
    }

    void checkMissing()
    {
        for (const FeaturePointId id : m_profile.required)
            if (!m_file.find(id))
                add(Severity::Error, id, "missing",
                    named(id) + " is not defined; the profile '" + m_profile.name + "' requires it");
    }

    // Points on a real vertex of the model go into m_placed; the others are errors here and judged no further.
    void checkIndices()
    {
        for (const FeaturePoint& p : m_file.points) {
            const FeaturePointId id = p.id();
            if (p.positionOnly() || p.surface < 0) {
                add(Severity::Error, id, "index",
                    named(id) + " has a position but no vertex (the old format); re-index it with fdptool rematch");
                continue;
            }
            if (std::size_t(p.surface) >= m_model.size() ||
                std::size_t(p.vertex) >= m_model[std::size_t(p.surface)].positions.size()) {
                add(Severity::Error, id, "index",
                    named(id) + " is on vertex " + std::to_string(p.surface) + "." + std::to_string(p.vertex) +
                        ", which the model does not have; re-match the file or place the point again");
                continue;
            }
            const glm::vec3 at = m_model[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
            if (!finite(at)) {
                add(Severity::Error, id, "index",
                    named(id) + " is on vertex " + std::to_string(p.surface) + "." + std::to_string(p.vertex) +
                        ", whose position in the model is not a number");
                continue;
            }
            m_placed[id] = &p;
            m_position[id] = at;
        }
    }

    void checkSharedVertices()
    {
        std::map<VertexRef, FeaturePointId> first;
        for (const auto& [id, p] : m_placed) {  // catalogue order: the later point is the one reported
            const auto [it, inserted] = first.emplace(VertexRef{p->surface, p->vertex}, id);
            if (!inserted)
                add(Severity::Error, id, "shared-vertex",
                    named(id) + " is on vertex " + std::to_string(p->surface) + "." + std::to_string(p->vertex) +
                        ", like " + formatFeaturePointId(it->second) + "; each point needs a vertex of its own");
        }
    }

    // The surface carrying most standard points is the skin, when it carries strictly more than any other and
    // its name does not say it is something else.
    std::optional<int> structuralSkin() const
    {
        if (m_model.size() < 2)
            return std::nullopt;
        std::map<int, int> counts;
        for (const auto& [id, p] : m_placed)
            if (findFeaturePoint(id) && findFeaturePoint(id)->standard)
                ++counts[p->surface];
        int best = -1, bestCount = 0, runnerUp = 0;
        for (const auto& [s, n] : counts) {
            if (n > bestCount) {
                runnerUp = bestCount;
                best = s;
                bestCount = n;
            } else if (n > runnerUp) {
                runnerUp = n;
            }
        }
        if (best < 0 || bestCount == runnerUp)
            return std::nullopt;
        const SurfaceKind kind = classifySurfaceName(m_model[std::size_t(best)].name);
        if (kind != SurfaceKind::Skin && kind != SurfaceKind::Unknown)
            return std::nullopt;
        return best;
    }

    void checkSurfaces()
    {
        const std::optional<int> skin = structuralSkin();
        for (const auto& [id, p] : m_placed) {
            const FeaturePointInfo* info = findFeaturePoint(id);
            if (!info || !info->standard)
                continue;  // group 12: the catalogue does not say where its points lie
            const SurfaceKind expected = expectedKind(id);
            const SurfaceKind kind = classifySurfaceName(m_model[std::size_t(p->surface)].name);
            const bool onSkin = kind == SurfaceKind::Skin || (skin && *skin == p->surface);
            const std::string where = named(id) + " is on " + surfaceText(p->surface);
            const std::string belongs = expected == SurfaceKind::Eye      ? "a pupil belongs on an eyeball"
                                        : expected == SurfaceKind::Tongue ? "it belongs on the tongue"
                                        : expected == SurfaceKind::Teeth  ? "it belongs on the teeth"
                                                                          : "it belongs on the skin";
            if (kind == expected)
                continue;
            if (kind != SurfaceKind::Skin && kind != SurfaceKind::Unknown) {
                add(Severity::Error, id, "surface",
                    where + ", which by its name is the " + std::string(surfaceKindName(kind)) + "; " + belongs);
            } else if (onSkin && expected == SurfaceKind::Eye) {
                add(Severity::Error, id, "surface",
                    where +
                        (kind == SurfaceKind::Skin ? ", the skin" : ", the surface carrying most points (the skin)") +
                        "; " + belongs);
            } else if (onSkin && expected != SurfaceKind::Skin) {
                add(Severity::Warning, id, "surface",
                    where + (kind == SurfaceKind::Skin ? ", the skin" : ", the surface carrying most points") + "; " +
                        belongs + ", usually a surface of its own");
            } else if (!onSkin && expected == SurfaceKind::Skin && skin && groupOnSkinOnly(id.group)) {
                add(Severity::Warning, id, "surface",
                    where + ", not on the skin (" + surfaceText(*skin) + ", which carries most points)");
            }
        }
    }

    // Brows (4), ears (10) and the hair line and skull (11) are often separate meshes; the rest of the face is not.
    static bool groupOnSkinOnly(int group)
    {
        return group == 2 || group == 3 || group == 5 || group == 8 || group == 9;
    }

    void checkGeometry()
    {
        const FaceFrameResult built = buildFaceFrame(m_position);
        bool sided = false, ordered = false;
        for (const auto& [id, p] : m_position) {
            const FeaturePointInfo* info = findFeaturePoint(id);
            sided = sided || (info && (info->side == FaceSide::Left || info->side == FaceSide::Right));
        }
        for (const auto& pair : kAbove)
            ordered = ordered || (m_position.count(idOf(pair[0])) && m_position.count(idOf(pair[1])));
        if (!built.frame) {
            if (sided || ordered)
                add(Severity::Warning, std::nullopt, "frame", built.whyNotUp + "; left/right and order not checked");
            return;
        }
        checkOrder(*built.frame);
        if (!built.frame->hasLeft) {
            if (sided)
                add(Severity::Warning, std::nullopt, "frame", built.whyNotLeft + "; left/right not checked");
            return;
        }
        checkSides(*built.frame);
    }

    void checkOrder(const FaceFrame& frame)
    {
        const float margin = kOrderMargin * frame.scale;
        for (const auto& pair : kAbove) {
            const FeaturePointId a = idOf(pair[0]), b = idOf(pair[1]);
            const auto pa = m_position.find(a), pb = m_position.find(b);
            if (pa == m_position.end() || pb == m_position.end())
                continue;
            if (glm::dot(pa->second - pb->second, frame.up) < -margin)
                add(Severity::Error, a, "order", named(a) + " is below " + named(b) + "; it belongs above it");
        }
    }

    void checkSides(const FaceFrame& frame)
    {
        const float margin = kSideMargin * frame.scale;
        std::set<FeaturePointId> misplaced;
        for (const auto& [id, p] : m_position) {
            const FeaturePointInfo* info = findFeaturePoint(id);
            if (!info || (info->side != FaceSide::Left && info->side != FaceSide::Right))
                continue;
            const bool left = info->side == FaceSide::Left;
            const float toOwnSide = left ? frame.lateral(p) : -frame.lateral(p);
            const std::string own = left ? "left" : "right", other = left ? "right" : "left";
            if (toOwnSide < -margin) {
                misplaced.insert(id);
                add(Severity::Error, id, "side",
                    named(id) + " is on the face's " + other + " side; it belongs on the face's own " + own +
                        " (the viewer's " + other + " when the face looks at the viewer)");
            } else if (toOwnSide <= margin) {
                misplaced.insert(id);
                add(Severity::Warning, id, "side", named(id) + " lies on the midline; it belongs on the face's " + own);
            }
        }
        for (const auto& [id, p] : m_position) {
            const FeaturePointInfo* info = findFeaturePoint(id);
            if (!info || info->side != FaceSide::Left || !info->partner || misplaced.count(id) ||
                misplaced.count(*info->partner))
                continue;
            const auto partner = m_position.find(*info->partner);
            if (partner != m_position.end() && frame.lateral(p) < frame.lateral(partner->second) - margin)
                add(Severity::Error, id, "side",
                    named(id) + " and " + formatFeaturePointId(*info->partner) + " are swapped");
        }
        for (const auto& pair : kLeftOf) {
            const FeaturePointId a = idOf(pair[0]), b = idOf(pair[1]);
            const auto pa = m_position.find(a), pb = m_position.find(b);
            if (pa == m_position.end() || pb == m_position.end() || misplaced.count(a) || misplaced.count(b))
                continue;
            if (frame.lateral(pa->second) < frame.lateral(pb->second) - margin)
                add(Severity::Error, a, "side",
                    named(a) + " is to the face's right of " + named(b) + "; it belongs to its left");
        }
    }

    const FdpFile& m_file;
    const ModelGeometry& m_model;
    const PointProfile& m_profile;
    ValidationReport m_report;
    std::map<FeaturePointId, const FeaturePoint*> m_placed;  // on a real, finite vertex; catalogue order
    std::map<FeaturePointId, glm::vec3> m_position;          // their positions on the model
};

}  // namespace

bool ValidationReport::passed() const { return errorCount() == 0; }

int ValidationReport::errorCount() const
{
    return int(std::count_if(issues.begin(), issues.end(),
                             [](const ValidationIssue& i) { return i.severity == Severity::Error; }));
}

int ValidationReport::warningCount() const { return int(issues.size()) - errorCount(); }

std::vector<const ValidationIssue*> ValidationReport::issuesFor(FeaturePointId id) const
{
    std::vector<const ValidationIssue*> out;
    for (const ValidationIssue& issue : issues)
        if (issue.point == id)
            out.push_back(&issue);
    return out;
}

ValidationReport validate(const FdpFile& file, const ModelGeometry& model, const PointProfile& profile)
{
    return Validator(file, model, profile).run();
}

}  // namespace fdp
