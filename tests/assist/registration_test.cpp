// Issue 17: the guide registered to heads of other proportions (non-uniform scale), poses and anchor counts, and
// to faces cut short (no ears, no back of the head, no tongue).
#include "generated_faces.h"

#include "assist/suggest.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>

namespace fdp::assist {
namespace {

using testing::faceOptions;
using testing::GeneratedFace;
using testing::stretchThenTurn;

const std::vector<FeaturePointId> kSix = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

struct Errors {
    std::vector<double> all;
    double median = 0.0, p90 = 0.0, worst = 0.0;
    std::string worstId;
};

// Distances from each suggestion to its true point, in percent of the target's |3.5 - 2.1|.
Errors errorsOf(const Suggestions& s, const GeneratedFace& target)
{
    Errors e;
    const double unit = glm::length(target.truePosition({3, 5}) - target.truePosition({2, 1}));
    for (const Suggestion& p : s.points) {
        const double d = 100.0 * glm::length(p.position - target.truePosition(p.id)) / unit;
        e.all.push_back(d);
        if (d > e.worst) {
            e.worst = d;
            e.worstId = formatFeaturePointId(p.id);
        }
        if (std::getenv("FDP_ASSIST_DEBUG") && d > 3.0)
            std::printf("  %s %.1f%%\n", formatFeaturePointId(p.id).c_str(), d);
    }
    std::vector<double> sorted = e.all;
    std::sort(sorted.begin(), sorted.end());
    if (!sorted.empty()) {
        e.median = sorted[sorted.size() / 2];
        e.p90 = sorted[std::min(sorted.size() - 1, std::size_t(0.9 * double(sorted.size())))];
    }
    return e;
}

GuideFace smallGuide()
{
    static const GeneratedFace guide(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)));
    return {guide.geometry, guide.truth};
}

Suggestions suggestOn(const GeneratedFace& target, const std::vector<FeaturePointId>& anchors)
{
    static const GeneratedFace guide(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)));
    // FDP_ASSIST_NO_REGISTER=1 measures the engine without the registration (the "before" figures).
    SuggestOptions options;
    options.registerSurfaces = !std::getenv("FDP_ASSIST_NO_REGISTER");
    return suggest(GuideFace{guide.geometry, guide.truth}, target.geometry, target.only(anchors), options);
}

// Issue 17's case: the guide's own face, 41 : 36 : 44 along x, y, z and turned 0.45 rad about y.
TEST(Registration, SixAnchorsFitAHeadOfOtherProportionsEarsIncluded)
{
    const GeneratedFace target(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)),
                               stretchThenTurn({41.0f, 36.0f, 44.0f}, {0.0f, glm::degrees(0.45f), 0.0f}));
    const Suggestions s = suggestOn(target, kSix);
    const Errors e = errorsOf(s, target);
    std::printf("[stretched, 6 anchors] median %.2f%%, p90 %.2f%%, worst %.1f%% (%s)\n", e.median, e.p90, e.worst,
                e.worstId.c_str());
    EXPECT_EQ(s.points.size(), 78u);
    EXPECT_TRUE(s.absent.empty());
    EXPECT_LT(e.p90, 5.0);
}

// Poses x non-uniform scales x anchor counts on other variants than the guide.
TEST(Registration, PosesAndProportionsWithNoneThreeOrSixAnchors)
{
    const glm::vec3 poses[] = {{-90.0f, 0.0f, 0.0f}, {0.0f, 180.0f, 0.0f}, {0.0f, 30.0f, 0.0f}};
    const char* poseNames[] = {"Z-up", "facing -z", "30 about y"};
    struct Variant {
        int variant;
        glm::vec3 scale;  // at least 10% between two axes
    };
    const Variant variants[] = {{1, {1.1f, 1.0f, 0.95f}},
                                {2, {0.9f, 1.05f, 1.0f}},
                                {4, {1.0f, 0.9f, 1.1f}},
                                {7, {1.15f, 1.0f, 1.0f}},
                                {9, {0.95f, 1.0f, 1.12f}}};
    const std::vector<std::vector<FeaturePointId>> anchorSets = {{}, {{3, 5}, {3, 6}, {2, 1}}, kSix};
    std::vector<double> byCount[3];
    for (std::size_t pose = 0; pose < std::size(poses); ++pose) {
        for (const Variant& v : variants) {
            const GeneratedFace target(faceOptions(v.variant, 4000, 1.0f, glm::vec3(0.0f)),
                                       stretchThenTurn(v.scale, poses[pose]));
            for (std::size_t a = 0; a < anchorSets.size(); ++a) {
                const Suggestions s = suggestOn(target, anchorSets[a]);
                const Errors e = errorsOf(s, target);
                EXPECT_EQ(s.points.size(), 84u - anchorSets[a].size());
                byCount[a].insert(byCount[a].end(), e.all.begin(), e.all.end());
                if (std::getenv("FDP_ASSIST_DEBUG"))
                    std::printf("[%s, variant %d, %zu anchors] median %.2f%%, p90 %.2f%%, worst %.1f%% (%s)\n",
                                poseNames[pose], v.variant, anchorSets[a].size(), e.median, e.p90, e.worst,
                                e.worstId.c_str());
            }
        }
    }
    double p90[3];
    for (std::size_t a = 0; a < 3; ++a) {
        Errors all;
        std::vector<double>& errors = byCount[a];
        std::sort(errors.begin(), errors.end());
        const double median = errors[errors.size() / 2];
        p90[a] = errors[std::size_t(0.9 * double(errors.size()))];
        std::printf("[poses x proportions, %zu anchors] %zu points: median %.2f%%, p90 %.2f%%\n", anchorSets[a].size(),
                    errors.size(), median, p90[a]);
        EXPECT_LT(median, 2.0);
        EXPECT_LT(p90[a], 5.0);
    }
    // More anchors no worse than fewer, to half a percent: the 90th percentile sits on the step between the true
    // vertex (0%) and its neighbour (3-5% at 4000 vertices), so one point more or less past it moves it that much.
    EXPECT_LE(p90[1], p90[0] + 0.5);
    EXPECT_LE(p90[2], p90[1] + 0.5);
}

// A generated face with some of its vertices cut away (set non-finite, their faces dropped): a mask without ears,
// a face without the back of the head, a mouth without a tongue.
struct CutFace {
    CutFace(const GeneratedFace& face, const std::function<bool(int surface, int vertex)>& cut) : source(face)
    {
        positions.resize(face.model.surfaces.size());
        triangles.resize(positions.size());
        for (std::size_t s = 0; s < positions.size(); ++s) {
            positions[s] = face.model.surfaces[s].positions;
            for (std::size_t v = 0; v < positions[s].size(); ++v)
                if (cut(int(s), int(v)))
                    positions[s][v] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
            for (const auto& t : face.triangles[s])
                if (std::isfinite(positions[s][t[0]].x) && std::isfinite(positions[s][t[1]].x) &&
                    std::isfinite(positions[s][t[2]].x))
                    triangles[s].push_back(t);
            geometry.push_back({face.geometry[s].name, positions[s], TriangleView::of(triangles[s])});
        }
    }
    bool kept(FeaturePointId id) const
    {
        const FeaturePoint* p = source.truth.find(id);
        return std::isfinite(positions[std::size_t(p->surface)][std::size_t(p->vertex)].x);
    }
    const GeneratedFace& source;
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    ModelGeometry geometry;
};

// The skin's ears: the vertices not connected to the head (facegen appends them as components of their own).
std::vector<bool> earVertices(const GeneratedFace& face)
{
    const auto& skin = face.model.surfaces[0];
    std::vector<int> parent(skin.positions.size());
    std::iota(parent.begin(), parent.end(), 0);
    const std::function<int(int)> root = [&](int v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
    for (const auto& f : skin.faces)
        for (std::size_t k = 1; k < f.size(); ++k)
            parent[root(int(f[k]))] = root(int(f[0]));
    const int head = root(0);
    std::vector<bool> ear(skin.positions.size());
    for (std::size_t v = 0; v < ear.size(); ++v)
        ear[v] = root(int(v)) != head;
    return ear;
}

struct CutCase {
    const char* name;
    std::vector<FeaturePointId> mustBeAbsent;
    // Known to land on the cut's edge when no anchor is given (the registration then slides the guide's skull
    // onto the mask's top edge): tolerated there, absent with anchors.
    std::vector<FeaturePointId> onEdgeWithoutAnchors = {};
};

void expectAbsentWhereCut(const CutFace& cut, const Suggestions& s, const CutCase& c, bool anchored)
{
    const double unit = glm::length(cut.source.truePosition({3, 5}) - cut.source.truePosition({2, 1}));
    std::string absent;
    for (const AbsentPoint& a : s.absent) {
        absent += " " + formatFeaturePointId(a.id);
        EXPECT_FALSE(s.find(a.id)) << formatFeaturePointId(a.id);
    }
    std::printf("[%s] absent:%s\n", c.name, absent.c_str());
    for (const FeaturePointId& id : c.mustBeAbsent)
        EXPECT_TRUE(std::any_of(s.absent.begin(), s.absent.end(), [&](const AbsentPoint& a) { return a.id == id; }))
            << c.name << ": " << formatFeaturePointId(id);
    // Every point whose place is kept is suggested near it (never an absent kept point), and no suggestion of a
    // cut point lands on the cut's border.
    std::vector<double> errors;
    for (const Suggestion& p : s.points) {
        const auto& tolerated = c.onEdgeWithoutAnchors;
        if (!anchored && std::find(tolerated.begin(), tolerated.end(), p.id) != tolerated.end())
            continue;
        ASSERT_TRUE(cut.kept(p.id)) << c.name << ": " << formatFeaturePointId(p.id) << " suggested on the border";
        errors.push_back(100.0 * glm::length(p.position - cut.source.truePosition(p.id)) / unit);
    }
    std::sort(errors.begin(), errors.end());
    ASSERT_FALSE(errors.empty());
    std::printf("[%s] %zu suggested: median %.2f%%, p90 %.2f%%\n", c.name, errors.size(), errors[errors.size() / 2],
                errors[std::size_t(0.9 * double(errors.size()))]);
    EXPECT_LT(errors[errors.size() / 2], 2.0) << c.name;
}

TEST(Registration, PointsWhosePlaceIsCutAwayAreAbsentNotSnappedToTheBorder)
{
    const GeneratedFace face(faceOptions(3, 6000, 1.0f, glm::vec3(0.0f)),
                             stretchThenTurn({1.0f, 0.95f, 1.08f}, {0.0f, 20.0f, 0.0f}));
    const std::vector<bool> ear = earVertices(face);
    const std::vector<FeaturePointId> ears = {{10, 1}, {10, 2}, {10, 3}, {10, 4}, {10, 5},
                                              {10, 6}, {10, 7}, {10, 8}, {10, 9}, {10, 10}};
    const CutFace noEars(face, [&](int s, int v) { return s == 0 && ear[std::size_t(v)]; });
    // Behind the ears, in the head's own frame (the turn undone): the skin and hair of the back of the head.
    const glm::mat3 toHead = glm::inverse(stretchThenTurn({1.0f, 0.95f, 1.08f}, {0.0f, 20.0f, 0.0f}));
    float behind = std::numeric_limits<float>::max();
    for (std::size_t v = 0; v < ear.size(); ++v)
        if (ear[v])
            behind = std::min(behind, (toHead * face.model.surfaces[0].positions[v]).z - 0.005f);
    const CutFace mask(face, [&](int s, int v) {
        return (s == 0 || s == 6) &&
               (toHead * face.model.surfaces[std::size_t(s)].positions[std::size_t(v)]).z < behind;
    });
    // A face mask: the skin and hair cut by a plane in front of the jaw corners, so the ears, the jaw corners
    // and the back of the head are gone. Registered without the border rule, the guide's jaw corners were laid
    // onto the cut edge and suggested there.
    const float jaw = (toHead * face.truePosition({2, 13})).z, lips = (toHead * face.truePosition({8, 3})).z;
    const CutFace faceMask(face, [&](int s, int v) {
        return (s == 0 || s == 6) &&
               (toHead * face.model.surfaces[std::size_t(s)].positions[std::size_t(v)]).z < jaw + 0.3f * (lips - jaw);
    });
    std::vector<FeaturePointId> maskCut = {{2, 13}, {2, 14}, {7, 1}, {11, 6}};
    maskCut.insert(maskCut.end(), ears.begin(), ears.end());
    const CutFace noTongue(face, [](int s, int) { return s == 5; });
    const struct {
        const CutFace& cut;
        CutCase c;
    } cases[] = {
        {noEars, {"no ears", ears}},
        {mask, {"no back of the head", {{11, 6}, {7, 1}}}},
        {faceMask, {"a face mask", maskCut, {{11, 4}}}},
        {noTongue, {"no tongue", {{6, 1}, {6, 2}, {6, 3}, {6, 4}}}},
    };
    for (const auto& [cut, c] : cases) {
        for (const std::vector<FeaturePointId>& anchors : {std::vector<FeaturePointId>{}, kSix}) {
            const Suggestions s = suggest(smallGuide(), cut.geometry, cut.source.only(anchors));
            expectAbsentWhereCut(cut, s, c, !anchors.empty());
        }
    }
    // The whole face: nothing absent.
    EXPECT_TRUE(suggest(smallGuide(), face.geometry, face.only(kSix)).absent.empty());
}

// A weighted anchor (a detector's) steers like an accepted point at weight 1, and is still suggested.
TEST(Registration, WeightedAnchorsSteerButAreStillSuggested)
{
    const GeneratedFace target(faceOptions(0, 6000, 1.0f, glm::vec3(0.0f)),
                               stretchThenTurn({41.0f, 36.0f, 44.0f}, {0.0f, glm::degrees(0.45f), 0.0f}));
    std::vector<WeightedAnchor> anchors;
    for (const FeaturePointId& id : kSix)
        anchors.push_back({id, target.truePosition(id), 0.6});
    const SuggestionEngine engine(smallGuide(), target.geometry);
    const Suggestions s = engine.suggest(FdpFile{}, anchors);
    EXPECT_EQ(s.alignedFrom, AlignmentSource::AcceptedPoints);
    EXPECT_EQ(s.points.size(), 84u);
    EXPECT_EQ(s.warpPairs, 0);
    const Errors e = errorsOf(s, target);
    std::printf("[stretched, 6 anchors of weight 0.6] median %.2f%%, p90 %.2f%%\n", e.median, e.p90);
    EXPECT_LT(e.p90, 5.0);
    // Weight 1 is an accepted point's hold: the warp passes through them.
    for (WeightedAnchor& a : anchors)
        a.weight = 1.0;
    EXPECT_EQ(engine.suggest(FdpFile{}, anchors).warpPairs, 6);
}

}  // namespace
}  // namespace fdp::assist
