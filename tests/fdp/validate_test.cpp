// Validation of a point set against a model: one table row per mistake an artist makes, on a small hand-built
// face (MPEG-4 neutral axes: y up, gaze +z, the face's left at +x), upright, z-up and turned.

#include "fdp/validate.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace fdp {
namespace {

using S = ValidationIssue::Severity;

struct Spot {
    std::string id;
    std::string surface;
    glm::vec3 position;
};

// A face: eyes, brows, nose, lips and chin on "Skin", pupils on the eyeballs, the tongue and the teeth.
std::vector<Spot> neutralFace()
{
    return {
        {"2.1", "Skin", {0, -6, 1}},
        {"2.10", "Skin", {0, -5, 1.8f}},
        {"2.2", "Skin", {0, -2.5f, 2.2f}},
        {"2.3", "Skin", {0, -2.6f, 2.1f}},
        {"8.1", "Skin", {0, -2, 2.5f}},
        {"8.2", "Skin", {0, -3.2f, 2.3f}},
        {"8.3", "Skin", {2.5f, -2.6f, 1.5f}},
        {"8.4", "Skin", {-2.5f, -2.6f, 1.5f}},
        {"8.5", "Skin", {1.2f, -2.1f, 2.2f}},
        {"8.6", "Skin", {-1.2f, -2.1f, 2.2f}},
        {"9.3", "Skin", {0, 0.5f, 4}},
        {"9.15", "Skin", {0, -0.8f, 3}},
        {"3.1", "Skin", {3, 3.3f, 1}},
        {"3.2", "Skin", {-3, 3.3f, 1}},
        {"3.3", "Skin", {3, 2.7f, 1}},
        {"3.4", "Skin", {-3, 2.7f, 1}},
        {"3.7", "Skin", {4.5f, 3, 0.3f}},
        {"3.11", "Skin", {1.5f, 3, 0.8f}},
        {"3.8", "Skin", {-1.5f, 3, 0.8f}},
        {"3.12", "Skin", {-4.5f, 3, 0.3f}},
        {"4.3", "Skin", {3, 4.5f, 1.2f}},
        {"4.4", "Skin", {-3, 4.5f, 1.2f}},
        {"3.5", "LeftEye", {3, 3, 1.1f}},
        {"3.6", "RightEye", {-3, 3, 1.1f}},
        {"6.1", "Tongue", {0, -2.6f, 1.5f}},
        {"9.10", "UpperTeeth", {0, -2.4f, 1.8f}},
        {"9.11", "LowerTeeth", {0, -2.5f, 1.8f}},
    };
}

struct Built {
    std::vector<std::string> names;
    std::vector<std::vector<glm::vec3>> positions;
    FdpFile file;

    ModelGeometry model() const
    {
        ModelGeometry g;
        for (std::size_t i = 0; i < names.size(); ++i)
            g.push_back({names[i], positions[i]});
        return g;
    }
};

// Each spot gets its own vertex; every surface starts with two filler vertices so indices are not trivial.
Built build(const std::vector<Spot>& spots, const glm::mat4& pose = glm::mat4(1.0f))
{
    Built b;
    for (const Spot& s : spots) {
        auto it = std::find(b.names.begin(), b.names.end(), s.surface);
        if (it == b.names.end()) {
            b.names.push_back(s.surface);
            b.positions.push_back(
                {glm::vec3(pose * glm::vec4(20, 20, 20, 1)), glm::vec3(pose * glm::vec4(-20, 20, 20, 1))});
            it = b.names.end() - 1;
        }
        const int surface = int(it - b.names.begin());
        const glm::vec3 p(pose * glm::vec4(s.position, 1.0f));
        b.positions[std::size_t(surface)].push_back(p);
        const FeaturePointId id = *parseFeaturePointId(s.id);
        b.file.points.push_back(
            {id.group, id.index, {p.x, p.y, p.z}, surface, int(b.positions[std::size_t(surface)].size()) - 1});
    }
    return b;
}

PointProfile profileOf(const std::vector<Spot>& spots)
{
    PointProfile p;
    p.name = "test";
    for (const Spot& s : spots)
        p.required.push_back(*parseFeaturePointId(s.id));
    std::sort(p.required.begin(), p.required.end());
    return p;
}

Spot& spot(std::vector<Spot>& spots, const std::string& id)
{
    return *std::find_if(spots.begin(), spots.end(), [&](const Spot& s) { return s.id == id; });
}

void swapPositions(std::vector<Spot>& spots, const std::string& a, const std::string& b)
{
    std::swap(spot(spots, a).position, spot(spots, b).position);
}

void removeSpot(std::vector<Spot>& spots, const std::string& id)
{
    spots.erase(std::find_if(spots.begin(), spots.end(), [&](const Spot& s) { return s.id == id; }));
}

struct Issue {
    S severity;
    std::string rule;
    std::string point;  // "" for an issue about the whole set

    auto operator<=>(const Issue&) const = default;
};

std::vector<Issue> issuesOf(const ValidationReport& report)
{
    std::vector<Issue> out;
    for (const ValidationIssue& i : report.issues)
        out.push_back({i.severity, i.rule, i.point ? formatFeaturePointId(*i.point) : ""});
    std::sort(out.begin(), out.end());
    return out;
}

std::string describe(const ValidationReport& report)
{
    std::string out;
    for (const ValidationIssue& i : report.issues)
        out += std::string(i.severity == S::Error ? "error " : "warning ") + i.rule + ": " + i.message + "\n";
    return out;
}

const glm::mat4 kUpright(1.0f);
// Exported z-up: the face's up is +z, it looks along -y.
const glm::mat4 kZUp = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0));
// Turned and tilted, shifted and scaled like a model in metres somewhere in a scene.
const glm::mat4 kTurned = glm::scale(glm::rotate(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(5, -3, 40)),
                                                             glm::radians(130.0f), glm::vec3(0, 1, 0)),
                                                 glm::radians(25.0f), glm::vec3(1, 0, 1)),
                                     glm::vec3(0.01f));
// The viewer's left taken for the face's left: every point mirrored.
const glm::mat4 kMirrored = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));

struct Case {
    const char* name;
    std::function<void(std::vector<Spot>&)> edit;
    std::vector<Issue> expected;
    std::function<void(Built&)> after = nullptr;  // edits of the built file or model
};

void run(const Case& c, const glm::mat4& pose, const char* poseName)
{
    SCOPED_TRACE(std::string(c.name) + ", " + poseName);
    std::vector<Spot> spots = neutralFace();
    const PointProfile profile = profileOf(spots);
    if (c.edit)
        c.edit(spots);
    Built b = build(spots, pose);
    if (c.after)
        c.after(b);
    const ValidationReport report = validate(b.file, b.model(), profile);
    std::vector<Issue> expected = c.expected;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(issuesOf(report), expected) << describe(report);
    EXPECT_EQ(report.passed(),
              std::none_of(expected.begin(), expected.end(), [](const Issue& i) { return i.severity == S::Error; }));
}

TEST(Validate, MistakesAreFoundInEveryPose)
{
    const std::vector<Case> cases = {
        {"a correct face", nullptr, {}},
        {"missing point", [](auto& s) { removeSpot(s, "8.5"); }, {{S::Error, "missing", "8.5"}}},
        {"lip corners swapped",
         [](auto& s) { swapPositions(s, "8.3", "8.4"); },
         {{S::Error, "side", "8.3"}, {S::Error, "side", "8.4"}}},
        {"outer and inner eye corners swapped",
         [](auto& s) { swapPositions(s, "3.7", "3.11"); },
         {{S::Error, "side", "3.7"}}},
        {"upper and lower lip swapped",
         [](auto& s) { swapPositions(s, "8.1", "8.2"); },
         {{S::Error, "order", "8.1"}, {S::Error, "order", "8.1"}, {S::Error, "order", "2.3"}}},
        {"eyelids swapped", [](auto& s) { swapPositions(s, "3.1", "3.3"); }, {{S::Error, "order", "3.1"}}},
        {"inner lips level (lips in contact)",
         [](auto& s) { spot(s, "2.3").position.y = spot(s, "2.2").position.y; },
         {}},
        {"pupil on the skin", [](auto& s) { spot(s, "3.5").surface = "Skin"; }, {{S::Error, "surface", "3.5"}}},
        {"eyelid on the eyeball", [](auto& s) { spot(s, "3.1").surface = "LeftEye"; }, {{S::Error, "surface", "3.1"}}},
        {"tongue tip on the teeth",
         [](auto& s) { spot(s, "6.1").surface = "LowerTeeth"; },
         {{S::Error, "surface", "6.1"}}},
        {"tongue tip on the skin", [](auto& s) { spot(s, "6.1").surface = "Skin"; }, {{S::Warning, "surface", "6.1"}}},
        {"lip point on a separate unnamed surface",
         [](auto& s) { spot(s, "8.5").surface = "polySurface7"; },
         {{S::Warning, "surface", "8.5"}}},
        {"brow on its own mesh", [](auto& s) { spot(s, "4.3").surface = "EyeBrows"; }, {}},
        {"no nose tip: left and right cannot be told",
         [](auto& s) {
             removeSpot(s, "9.3");
             swapPositions(s, "8.3", "8.4");
         },
         {{S::Warning, "frame", ""}, {S::Error, "missing", "9.3"}}},
        {"no eyes: up cannot be told",
         [](auto& s) {
             s.erase(std::remove_if(s.begin(), s.end(), [](const Spot& x) { return x.id[0] == '3' || x.id[0] == '4'; }),
                     s.end());
         },
         {{S::Warning, "frame", ""},
          {S::Error, "missing", "3.1"},
          {S::Error, "missing", "3.2"},
          {S::Error, "missing", "3.3"},
          {S::Error, "missing", "3.4"},
          {S::Error, "missing", "3.5"},
          {S::Error, "missing", "3.6"},
          {S::Error, "missing", "3.7"},
          {S::Error, "missing", "3.8"},
          {S::Error, "missing", "3.11"},
          {S::Error, "missing", "3.12"},
          {S::Error, "missing", "4.3"},
          {S::Error, "missing", "4.4"}}},
        {"two points on one vertex",
         nullptr,
         {{S::Error, "shared-vertex", "2.3"}},
         [](Built& b) {
             FeaturePoint& p = *std::find_if(b.file.points.begin(), b.file.points.end(), [](const FeaturePoint& q) {
                 return q.id() == FeaturePointId{2, 3};
             });
             p.vertex = b.file.find({2, 2})->vertex;
         }},
        {"vertex out of range and position only",
         nullptr,
         {{S::Error, "index", "8.5"}, {S::Error, "index", "8.6"}},
         [](Built& b) {
             for (FeaturePoint& p : b.file.points) {
                 if (p.id() == FeaturePointId{8, 5})
                     p.vertex = 999;
                 if (p.id() == FeaturePointId{8, 6})
                     p.surface = p.vertex = -1;
             }
         }},
        {"model vertex not a number",
         nullptr,
         {{S::Error, "index", "8.5"}},
         [](Built& b) {
             const FeaturePoint* p = b.file.find({8, 5});
             b.positions[std::size_t(p->surface)][std::size_t(p->vertex)].x = std::numeric_limits<float>::quiet_NaN();
         }},
    };
    for (const Case& c : cases) {
        run(c, kUpright, "upright");
        run(c, kZUp, "z-up");
        run(c, kTurned, "turned");
    }
}

TEST(Validate, TheViewersLeftTakenForTheFacesLeftFlagsEverySidedPoint)
{
    std::vector<Spot> spots = neutralFace();
    for (const glm::mat4& pose : {kMirrored, kTurned * kMirrored}) {
        const Built b = build(spots, pose);
        const ValidationReport report = validate(b.file, b.model(), profileOf(spots));
        std::vector<Issue> expected;
        for (const Spot& s : spots) {
            const FeaturePointInfo* info = findFeaturePoint(*parseFeaturePointId(s.id));
            if (info->side == FaceSide::Left || info->side == FaceSide::Right)
                expected.push_back({S::Error, "side", s.id});
        }
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(issuesOf(report), expected) << describe(report);
        EXPECT_FALSE(report.passed());
    }
}

TEST(Validate, GenericSurfaceNamesAreJudgedByStructure)
{
    std::vector<Spot> spots = neutralFace();
    std::map<std::string, std::string> generic = {{"Skin", "polySurface1"},       {"LeftEye", "polySurface2"},
                                                  {"RightEye", "polySurface3"},   {"Tongue", "polySurface4"},
                                                  {"UpperTeeth", "polySurface5"}, {"LowerTeeth", "polySurface6"}};
    for (Spot& s : spots)
        s.surface = generic[s.surface];
    Built b = build(spots);
    EXPECT_TRUE(validate(b.file, b.model(), profileOf(spots)).issues.empty());

    spot(spots, "3.5").surface = "polySurface1";  // the surface carrying most points: the skin
    b = build(spots);
    const ValidationReport report = validate(b.file, b.model(), profileOf(spots));
    EXPECT_EQ(issuesOf(report), (std::vector<Issue>{{S::Error, "surface", "3.5"}})) << describe(report);
    EXPECT_NE(report.issues[0].message.find("the surface carrying most points"), std::string::npos);
}

TEST(Validate, ReportOrderCountsAndLookup)
{
    std::vector<Spot> spots = neutralFace();
    const PointProfile profile = profileOf(spots);
    removeSpot(spots, "9.15");
    spot(spots, "6.1").surface = "Skin";
    swapPositions(spots, "3.7", "3.11");
    const Built b = build(spots);
    const ValidationReport report = validate(b.file, b.model(), profile);
    ASSERT_EQ(report.issues.size(), 3u) << describe(report);
    EXPECT_EQ(report.errorCount(), 2);
    EXPECT_EQ(report.warningCount(), 1);
    EXPECT_FALSE(report.passed());
    // Errors first, then catalogue order.
    EXPECT_EQ(*report.issues[0].point, (FeaturePointId{3, 7}));
    EXPECT_EQ(*report.issues[1].point, (FeaturePointId{9, 15}));
    EXPECT_EQ(report.issues[1].message,
              "9.15 (Bottom middle edge of nose) is not defined; the profile 'test' requires it");
    EXPECT_EQ(report.issues[2].severity, S::Warning);
    ASSERT_EQ(report.issuesFor({3, 7}).size(), 1u);
    EXPECT_EQ(report.issuesFor({3, 7})[0]->rule, "side");
    EXPECT_TRUE(report.issuesFor({2, 1}).empty());
}

TEST(Validate, EmptySetAgainstEmptyModelListsOnlyTheMissingPoints)
{
    const ValidationReport report = validate({}, {}, PointProfile::allStandard());
    EXPECT_EQ(report.errorCount(), 84);
    EXPECT_EQ(report.warningCount(), 0);
}

}  // namespace
}  // namespace fdp
