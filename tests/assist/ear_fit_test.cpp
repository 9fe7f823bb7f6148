// The ears fitted after the registration (ear_fit.h): a generated face whose ears sit lower, further back and
// smaller than the guide's, the fit's refusals, and the realistic head.
#include "generated_faces.h"

#include "assist/suggest.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fdp::assist {
namespace {

using testing::faceOptions;
using testing::GeneratedFace;

const std::vector<FeaturePointId> kSix = {{3, 5}, {3, 6}, {9, 3}, {8, 3}, {8, 4}, {2, 1}};

std::vector<FeaturePointId> earIds()
{
    std::vector<FeaturePointId> ids;
    for (int i = 1; i <= 10; ++i)
        ids.push_back({10, i});
    return ids;
}

GuideFace guide()
{
    const GeneratedFace& g = testing::standardGuide();
    return {g.geometry, g.truth};
}

// A face whose ears (their vertices and points) are scaled by `scale` about their centre and moved by `shift`
// face sizes (in the head's frame: y up, z forward).
facegen::FaceModel movedEars(int variant, float scale, glm::vec3 shift)
{
    facegen::FaceModel m = facegen::generateFace(faceOptions(variant, 9000, 1.0f, glm::vec3(0.0f)));
    const auto at = [&](const char* id) { return m.landmark(id)->position; };
    const float size = glm::length(at("3.5") - at("2.1"));
    for (const facegen::SkinPart side : {facegen::SkinPart::LeftEar, facegen::SkinPart::RightEar}) {
        std::vector<glm::vec3>& positions = m.surfaces[0].positions;
        glm::vec3 centre(0.0f);
        int count = 0;
        for (std::size_t v = 0; v < positions.size(); ++v)
            if (m.skinParts[v] == side) {
                centre += positions[v];
                ++count;
            }
        centre /= float(count);
        const auto move = [&](glm::vec3 p) { return centre + scale * (p - centre) + size * shift; };
        for (std::size_t v = 0; v < positions.size(); ++v)
            if (m.skinParts[v] == side)
                positions[v] = move(positions[v]);
        for (facegen::Landmark& l : m.landmarks)
            if (l.surface == 0 && m.skinParts[std::size_t(l.vertex)] == side)
                l.position = move(l.position);
    }
    m.surfaces[0].normals.clear();
    return m;
}

// The ear points' errors, in percent of the target's |3.5 - 2.1|, sorted.
std::vector<double> earErrors(const Suggestions& s, const FdpFile& truth)
{
    const auto at = [&](FeaturePointId id) {
        const FeaturePoint* p = truth.find(id);
        return glm::vec3(p->position.x, p->position.y, p->position.z);
    };
    const double unit = glm::length(at({3, 5}) - at({2, 1}));
    std::vector<double> errors;
    for (const FeaturePointId& id : earIds()) {
        const Suggestion* p = s.find(id);
        errors.push_back(p ? 100.0 * glm::length(p->position - at(id)) / unit : 100.0);
    }
    std::sort(errors.begin(), errors.end());
    return errors;
}

double median(const std::vector<double>& sorted) { return sorted[sorted.size() / 2]; }

SuggestOptions withoutEarFit()
{
    SuggestOptions o;
    o.earFit.enabled = false;
    return o;
}

// The face's ears 0.95 times the size, 0.07 face sizes lower and 0.03 further back than the face has them: the
// registration follows the head, not the ear; the fit finds the ear.
TEST(EarFit, FindsEarsMovedAndScaledAgainstTheHead)
{
    const GeneratedFace target(movedEars(3, 0.95f, {0.0f, -0.07f, -0.03f}));
    const SuggestionEngine engine(guide(), target.geometry);
    const FdpFile six = target.only(kSix);
    const std::vector<double> before = earErrors(engine.suggest(six, withoutEarFit()), target.truth);
    const std::vector<double> after = earErrors(engine.suggest(six), target.truth);
    std::printf("[moved ears, 6 anchors] 10.x median %.1f%% worst %.1f%% before, %.1f%% / %.1f%% after\n",
                median(before), before.back(), median(after), after.back());
    EXPECT_GT(median(before), 5.0);
    EXPECT_LT(median(after), 4.5);
    EXPECT_GT(before.back(), 10.0);
    EXPECT_LT(after.back(), 8.0);
}

// A fit that does not convince leaves the ear where the registration put it: the same points as without it.
TEST(EarFit, AnUnconvincingFitLeavesTheEarsAsRegistered)
{
    const GeneratedFace target(movedEars(3, 0.95f, {0.0f, -0.07f, -0.03f}));
    const SuggestionEngine engine(guide(), target.geometry);
    const FdpFile six = target.only(kSix);
    const Suggestions off = engine.suggest(six, withoutEarFit());
    for (const auto& refuse : {+[](EarFitOptions& o) { o.minGain = 0.0; }, +[](EarFitOptions& o) { o.maxShift = 0.01; },
                               +[](EarFitOptions& o) { o.maxTurnDegrees = 0.5; }}) {
        SuggestOptions options;
        refuse(options.earFit);
        const Suggestions s = engine.suggest(six, options);
        for (const FeaturePointId& id : earIds()) {
            ASSERT_NE(s.find(id), nullptr);
            EXPECT_EQ(s.find(id)->vertex, off.find(id)->vertex) << formatFeaturePointId(id);
        }
    }
}

// An accepted ear point holds its ear: that side is not fitted, the other is.
TEST(EarFit, AnAcceptedEarPointHoldsItsSide)
{
    const GeneratedFace target(movedEars(3, 0.95f, {0.0f, -0.07f, -0.03f}));
    const SuggestionEngine engine(guide(), target.geometry);
    std::vector<FeaturePointId> given = kSix;
    given.push_back({10, 1});
    const Suggestions off = engine.suggest(target.only(given), withoutEarFit());
    const Suggestions on = engine.suggest(target.only(given));
    for (const FeaturePointId& id : earIds()) {
        if (id == FeaturePointId{10, 1})
            continue;
        if (id.index % 2 == 1) {
            EXPECT_EQ(on.find(id)->vertex, off.find(id)->vertex) << formatFeaturePointId(id);
        }
    }
    EXPECT_NE(on.find({10, 2})->vertex, off.find({10, 2})->vertex);
}

// On the guide's own face (another density) the fit does not take the ears from where the registration put them.
TEST(EarFit, KeepsMatchingEarsWhereTheyAre)
{
    const GeneratedFace target(faceOptions(0, 9000, 1.0f, glm::vec3(0.0f)));
    const SuggestionEngine engine(guide(), target.geometry);
    const std::vector<double> before = earErrors(engine.suggest(target.only(kSix), withoutEarFit()), target.truth);
    const std::vector<double> after = earErrors(engine.suggest(target.only(kSix)), target.truth);
    std::printf("[the guide's face] 10.x median %.1f%% worst %.1f%% before, %.1f%% / %.1f%% after\n", median(before),
                before.back(), median(after), after.back());
    EXPECT_LE(median(after), median(before) + 0.5);
    EXPECT_LE(after.back(), before.back() + 1.0);
}

// The realistic head (skips when ../shared/data/ is absent), from the truth's six points.
TEST(EarFit, RealisticHeadsEars)
{
    const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
    if (!std::filesystem::exists(path))
        GTEST_SKIP() << path << " is not on this machine";
    const vrml::LoadResult head = vrml::loadFile(path);
    ASSERT_TRUE(head.ok()) << head.errorMessage();
    const ReadResult truth = readFdpFile(std::string(FDP_TEST_DATA_DIR) + "/fdp/makehuman-head-truth.fdp");
    ASSERT_TRUE(truth.loaded);
    FdpFile six;
    for (const FeaturePointId& id : kSix)
        six.points.push_back(*truth.file.find(id));
    const SuggestionEngine engine(guide(), geometryOf(*head.scene));
    const std::vector<double> before = earErrors(engine.suggest(six, withoutEarFit()), truth.file);
    const std::vector<double> after = earErrors(engine.suggest(six), truth.file);
    std::printf("[realistic head, 6 anchors] 10.x median %.1f%% worst %.1f%% before, %.1f%% / %.1f%% after\n",
                median(before), before.back(), median(after), after.back());
    EXPECT_LT(median(after), 8.0);
    EXPECT_LT(after.back(), 16.0);
}

}  // namespace
}  // namespace fdp::assist
