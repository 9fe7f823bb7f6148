// The suggestion engine's rules on generated faces: surfaces matched by position, free vertices, incremental use.
#include "generated_faces.h"

#include "assist/shape_alignment.h"
#include "assist/suggest.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <set>
#include <string>

namespace fdp::assist {
namespace {

using testing::standardGuide;
using testing::turnedTarget;

GuideFace guideFace() { return {standardGuide().geometry, standardGuide().truth}; }

const std::vector<FeaturePointId> kSix = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

std::string nameOf(const ModelGeometry& model, const Suggestion& s)
{
    return std::string(model[std::size_t(s.vertex.surface)].name);
}

TEST(Suggest, EachPointLandsOnTheSurfaceItsGuidePointIsOn)
{
    const Suggestions s = suggest(guideFace(), turnedTarget().geometry, turnedTarget().only(kSix));
    ASSERT_EQ(s.points.size(), 78u);
    EXPECT_EQ(s.alignedFrom, AlignmentSource::AcceptedPoints);
    const ModelGeometry& model = turnedTarget().geometry;
    for (const Suggestion& p : s.points) {
        const FeaturePoint* truth = turnedTarget().truth.find(p.id);
        EXPECT_EQ(nameOf(model, p), model[std::size_t(truth->surface)].name) << formatFeaturePointId(p.id);
    }
    EXPECT_EQ(nameOf(model, *s.find({6, 1})), "Tongue");
    EXPECT_EQ(nameOf(model, *s.find({9, 8})), "UpperTeeth");
    EXPECT_EQ(nameOf(model, *s.find({9, 9})), "LowerTeeth");
    EXPECT_EQ(nameOf(model, *s.find({11, 5})), "Hair");
}

TEST(Suggest, SurfacesAreMatchedByPositionNotByName)
{
    // The target's surfaces renamed and in another order: the pupils must still go to the eyeballs.
    ModelGeometry shuffled;
    const std::vector<int> order = {5, 2, 0, 6, 1, 4, 3};
    const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f", "g"};
    for (std::size_t i = 0; i < order.size(); ++i) {
        shuffled.push_back(turnedTarget().geometry[std::size_t(order[i])]);
        shuffled.back().name = names[i];
    }
    const Suggestions s = suggest(guideFace(), shuffled, FdpFile{});
    ASSERT_EQ(s.points.size(), 84u);
    EXPECT_EQ(s.alignedFrom, AlignmentSource::Shapes);
    for (const Suggestion& p : s.points) {
        const FeaturePoint* truth = turnedTarget().truth.find(p.id);
        EXPECT_EQ(order[std::size_t(p.vertex.surface)], truth->surface) << formatFeaturePointId(p.id);
    }
}

TEST(Suggest, NeverReusesAVertex)
{
    const FdpFile accepted = turnedTarget().only(kSix);
    const Suggestions s = suggest(guideFace(), turnedTarget().geometry, accepted);
    std::set<VertexRef> used;
    for (const FeaturePoint& p : accepted.points)
        used.insert({p.surface, p.vertex});
    for (const Suggestion& p : s.points) {
        EXPECT_TRUE(used.insert({p.vertex.surface, p.vertex.vertex}).second) << formatFeaturePointId(p.id);
        EXPECT_FALSE(p.vertexShared);
        EXPECT_EQ(p.position,
                  turnedTarget().geometry[std::size_t(p.vertex.surface)].positions[std::size_t(p.vertex.vertex)]);
    }
}

TEST(Suggest, AcceptingAPointUpdatesTheRest)
{
    const SuggestionEngine engine(guideFace(), turnedTarget().geometry);
    FdpFile accepted = turnedTarget().only(kSix);
    const Suggestions before = engine.suggest(accepted);
    ASSERT_TRUE(before.find({10, 1}));
    accepted.points.push_back(*turnedTarget().truth.find({10, 1}));
    const Suggestions after = engine.suggest(accepted);
    EXPECT_EQ(after.points.size(), before.points.size() - 1);
    EXPECT_FALSE(after.find({10, 1}));
    EXPECT_EQ(after.warpPairs, 7);
    // The accepted ear top pulls its neighbour, the ear's back, to its true vertex or next to it.
    const Suggestion* back = after.find({10, 3});
    ASSERT_TRUE(back);
    const double unit = glm::length(turnedTarget().truePosition({3, 5}) - turnedTarget().truePosition({2, 1}));
    EXPECT_LT(glm::length(back->position - turnedTarget().truePosition({10, 3})) / unit, 0.05);
}

TEST(Suggest, OnlyTheAskedPoints)
{
    SuggestOptions options;
    options.only = {{3, 5}, {6, 1}, {8, 3}};
    const Suggestions s = suggest(guideFace(), turnedTarget().geometry, turnedTarget().only({{8, 3}}), options);
    ASSERT_EQ(s.points.size(), 2u);
    EXPECT_EQ(s.points[0].id, (FeaturePointId{3, 5}));
    EXPECT_EQ(s.points[1].id, (FeaturePointId{6, 1}));
}

TEST(Suggest, AMisplacedAcceptedPointMakesItsNeighboursDoubtful)
{
    const SuggestionEngine engine(guideFace(), turnedTarget().geometry);
    FdpFile accepted = turnedTarget().only(kSix);
    const Suggestions good = engine.suggest(accepted);
    for (const Suggestion& p : good.points) {
        EXPECT_GE(p.confidence, 0.0f);
        EXPECT_LE(p.confidence, 1.0f);
        EXPECT_EQ(p.lowConfidence, p.confidence < 0.5f);
    }
    const std::vector<FeaturePointId> nose = {{9, 1}, {9, 2}, {9, 15}, {9, 12}};
    for (const FeaturePointId& id : nose)
        EXPECT_FALSE(good.find(id)->lowConfidence) << formatFeaturePointId(id);
    // 9.3 (nose tip) clicked on the chin boss: the warp must bend far round the nose, and says so.
    FeaturePoint& tip = *std::find_if(accepted.points.begin(), accepted.points.end(), [](const FeaturePoint& p) {
        return p.id() == FeaturePointId{9, 3};
    });
    const FeaturePoint* chin = turnedTarget().truth.find({2, 10});
    tip.position = chin->position;
    tip.surface = chin->surface;
    tip.vertex = chin->vertex;
    const Suggestions bad = engine.suggest(accepted);
    for (const FeaturePointId& id : nose) {
        EXPECT_TRUE(bad.find(id)->lowConfidence) << formatFeaturePointId(id);
        EXPECT_LT(bad.find(id)->confidence, good.find(id)->confidence) << formatFeaturePointId(id);
        EXPECT_GT(bad.find(id)->warpShift, good.find(id)->warpShift) << formatFeaturePointId(id);
    }
}

TEST(Suggest, EmptyTargetSuggestsNothing)
{
    const Suggestions s = suggest(guideFace(), ModelGeometry{}, FdpFile{});
    EXPECT_TRUE(s.points.empty());
    EXPECT_EQ(s.alignedFrom, AlignmentSource::Failed);
}

TEST(AlignShapes, RecoversAKnownSimilarityOfTheGuide)
{
    const ModelGeometry& guide = standardGuide().geometry;
    Similarity truth;
    truth.scale = 2.5;
    truth.rotation =
        glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(130.0), glm::normalize(glm::dvec3(0.3, 1, 0.2))));
    truth.translation = {1.0, -4.0, 0.5};
    std::vector<std::vector<glm::vec3>> moved(guide.size());
    ModelGeometry target;
    for (std::size_t s = 0; s < guide.size(); ++s) {
        for (const glm::vec3& p : guide[s].positions)
            moved[s].push_back(truth.apply(p));
        target.push_back({guide[s].name, moved[s]});
    }
    const MeshIndex g(guide), t(target);
    const ShapeAlignment found = alignShapes(g, t);
    ASSERT_TRUE(found.ok);
    EXPECT_NEAR(found.transform.scale, 2.5, 0.01);
    for (const glm::vec3& p : {guide[0].positions[0], guide[1].positions[0], guide[5].positions[0]})
        EXPECT_LT(glm::length(found.transform.apply(glm::dvec3(p)) - truth.apply(glm::dvec3(p))), 0.002 * 2.5);
}

}  // namespace
}  // namespace fdp::assist
