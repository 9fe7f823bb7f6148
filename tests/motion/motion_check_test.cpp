#include "clone_fixtures.h"

#include "fdp/lip_classification.h"

#include "motion/clone.h"
#include "motion/motion_check.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <string>

namespace fdp::motion {
namespace {

using testing::Face;

struct Guide {
    std::unique_ptr<Face> face = testing::generatedFace(0, 9000);
    MotionSet motion = facegen::generateMotion(*face->generated);
};

const Guide& guide()
{
    static const Guide g;
    return g;
}

MotionSet cloneOnto(const Face& target)
{
    CloneInput in;
    in.sourceModel = &guide().face->geometry;
    in.sourcePoints = &guide().face->points;
    in.sourceMotion = &guide().motion;
    in.targetModel = &target.geometry;
    in.targetPoints = &target.points;
    return cloneMotion(in).motion;
}

TEST(MotionCheck, TheSourceMotionTearsNothing)
{
    const MotionCheckResult r = checkMotion(guide().face->geometry, guide().face->points, guide().motion);
    EXPECT_TRUE(r.ok()) << (r.messages.empty() ? "" : r.messages[0]);
    EXPECT_TRUE(r.tornVertices.empty());
}

TEST(MotionCheck, OneStretchedVertexIsReportedWithItsFapCountAndPlace)
{
    const Face& face = *guide().face;
    const FeaturePoint* cheek = face.points.find({5, 1});
    MotionSet m;
    MorphTarget t;
    t.fap = 39;
    t.value = 100;
    t.surfaces.push_back({cheek->surface, {std::uint32_t(cheek->vertex)}, {glm::vec3(0.3f * face.mouthWidth(), 0, 0)}});
    m.targets.push_back(t);
    const MotionCheckResult r = checkMotion(face.geometry, face.points, m);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(
        std::binary_search(r.tornVertices.begin(), r.tornVertices.end(), VertexRef{cheek->surface, cheek->vertex}));
    for (const StretchedTriangle& s : r.stretched) {
        EXPECT_EQ(s.fap, 39);
        EXPECT_GT(s.stretch, 3.0f);
    }
    ASSERT_EQ(r.messages.size(), 1u);
    const std::string& msg = r.messages[0];
    EXPECT_EQ(msg.rfind("FAP 39 puff_l_cheek tears " + std::to_string(r.stretched.size()) + " triangles near 5.1", 0),
              0u)
        << msg;
    MotionCheckOptions lenient;
    lenient.maxStretch = 1000.0f;
    EXPECT_TRUE(checkMotion(face.geometry, face.points, m, lenient).ok());
}

TEST(OpeningMask, ForgivesTrianglesAcrossTheMouthAndTheEyeSlitsOnly)
{
    auto face = testing::generatedFace(0, 9000);
    // Three extra vertices per case on the skin: one triangle each.
    const glm::vec3 up(0, 1, 0), side(1, 0, 0);
    const float mw = face->mouthWidth();
    const glm::vec3 mouth = 0.5f * (face->point("2.2") + face->point("2.3"));
    const glm::vec3 eye = 0.5f * (face->point("3.1") + face->point("3.3"));
    const std::vector<std::pair<std::array<glm::vec3, 3>, bool>> cases = {
        {{mouth + 0.05f * mw * up, mouth - 0.05f * mw * up, mouth + 0.05f * mw * side}, true},
        {{mouth + 0.1f * mw * up, mouth + 0.2f * mw * up, mouth + 0.15f * mw * up + 0.05f * mw * side}, false},
        {{mouth + 0.05f * mw * up + 1.2f * mw * side, mouth - 0.05f * mw * up + 1.2f * mw * side,
          mouth + 1.25f * mw * side},
         false},
        {{eye + 0.05f * mw * up, eye - 0.05f * mw * up, eye + 0.05f * mw * side}, true},
        {{eye + 0.3f * mw * up, eye + 0.35f * mw * up, eye + 0.3f * mw * up + 0.05f * mw * side}, false},
    };
    auto& skin = face->positions[0];
    const std::uint32_t first = std::uint32_t(skin.size());
    for (const auto& [corners, across] : cases)
        skin.insert(skin.end(), corners.begin(), corners.end());
    face->rebuildGeometry();
    const OpeningMask mask(face->geometry, face->points);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::uint32_t a = first + 3 * std::uint32_t(i);
        EXPECT_EQ(mask.acrossOpening(0, a, a + 1, a + 2), cases[i].second) << "case " << i;
    }
    EXPECT_FALSE(mask.acrossOpening(7, 0, 1, 2));
}

// An upper-lip vertex on the midline well above the mouth line (clear of the opening), the nearest to 2.2.
int upperLipVertex(const Face& face, const LipClassification& lips, const LipAssignment& assignment)
{
    const glm::vec3 mid = face.point("2.2");
    const float mw = face.mouthWidth();
    int best = -1;
    float bestDistance = 0.0f;
    for (std::size_t i = 0; i < lips.vertices.size(); ++i) {
        const LipVertexClass& v = lips.vertices[i];
        if (assignment[i] != Lip::Upper || v.surface != 0)
            continue;
        const glm::vec3 p = face.geometry[0].positions[std::size_t(v.vertex)];
        if (p.y - mid.y < 0.05f * mw || std::abs(p.x - mid.x) > 0.05f * mw)
            continue;
        if (best < 0 || glm::length(p - mid) < bestDistance) {
            best = int(i);
            bestDistance = glm::length(p - mid);
        }
    }
    return best;
}

TEST(MotionCheck, AnUpperLipVertexInTheLowerLipListTears)
{
    auto target = testing::generatedFace(2, 9000);
    const LipClassificationResult lips = classifyLips(target->points, target->geometry);
    ASSERT_TRUE(lips.classification);
    LipAssignment assignment = estimatedAssignment(*lips.classification);
    storeLipAssignment(*lips.classification, assignment, target->geometry, target->points);
    const MotionCheckResult before = checkMotion(target->geometry, target->points, cloneOnto(*target));
    EXPECT_TRUE(before.ok()) << (before.messages.empty() ? "" : before.messages[0]);

    const int moved = upperLipVertex(*target, *lips.classification, assignment);
    ASSERT_GE(moved, 0);
    assignment[std::size_t(moved)] = Lip::Lower;
    storeLipAssignment(*lips.classification, assignment, target->geometry, target->points);
    const MotionCheckResult after = checkMotion(target->geometry, target->points, cloneOnto(*target));
    ASSERT_FALSE(after.ok());
    const VertexRef vertex{0, lips.classification->vertices[std::size_t(moved)].vertex};
    EXPECT_TRUE(std::binary_search(after.tornVertices.begin(), after.tornVertices.end(), vertex));
    // The tear is at that vertex: every torn triangle touches it.
    for (const StretchedTriangle& s : after.stretched) {
        const auto tri = target->geometry[0].triangles[s.triangle];
        EXPECT_TRUE(std::find(tri.begin(), tri.end(), std::uint32_t(vertex.vertex)) != tri.end());
    }
    ASSERT_FALSE(after.messages.empty());
    EXPECT_EQ(after.messages[0].rfind("FAP 3 open_jaw tears", 0), 0u) << after.messages[0];
}

}  // namespace
}  // namespace fdp::motion
