#include "generated_faces.h"

#include "assist/mirror.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace fdp::assist {
namespace {

using testing::GeneratedFace;
using testing::standardGuide;
using testing::turnedTarget;

// The turned target's true mirror plane: x = 0 of the unposed face, turned like it (about 7.1, so through it).
MirrorPlane truePlane()
{
    const glm::vec3 r = glm::radians(glm::vec3(-12.0f, 28.0f, 6.0f));
    glm::dmat4 m(1.0);
    m = glm::rotate(m, double(r.z), {0, 0, 1});
    m = glm::rotate(m, double(r.y), {0, 1, 0});
    m = glm::rotate(m, double(r.x), {1, 0, 0});
    MirrorPlane plane;
    plane.normal = glm::normalize(glm::dvec3(m * glm::dvec4(1, 0, 0, 0)));
    plane.offset = glm::dot(plane.normal, glm::dvec3(turnedTarget().truePosition({7, 1})));
    return plane;
}

void expectNear(const MirrorPlane& found, const MirrorPlane& truth, double angleDegrees, double offset)
{
    EXPECT_GT(glm::dot(found.normal, truth.normal), std::cos(glm::radians(angleDegrees)));
    EXPECT_NEAR(found.offset, truth.offset, offset);
}

TEST(MirrorPlane, FromPointsOfASymmetricFace)
{
    std::map<FeaturePointId, glm::dvec3> points;
    for (const FeaturePointId id : {FeaturePointId{3, 5}, {3, 6}, {8, 3}, {8, 4}, {9, 3}, {2, 1}})
        points[id] = glm::dvec3(turnedTarget().truePosition(id));
    const std::optional<MirrorPlane> plane = mirrorPlaneFromPoints(points);
    ASSERT_TRUE(plane);
    EXPECT_EQ(plane->source, MirrorPlane::Source::Points);
    const double size = glm::length(points[{3, 5}] - points[{2, 1}]);
    expectNear(*plane, truePlane(), 1.0, 0.005 * size);
    EXPECT_LT(plane->residual, 0.01 * size);
}

TEST(MirrorPlane, FromMidlinePointsAloneTakesTheHintForLeft)
{
    std::map<FeaturePointId, glm::dvec3> points;
    for (const FeaturePointId id : {FeaturePointId{9, 3}, {2, 1}, {11, 4}, {8, 1}})
        points[id] = glm::dvec3(turnedTarget().truePosition(id));
    const std::optional<MirrorPlane> plane = mirrorPlaneFromPoints(points, -truePlane().normal);
    ASSERT_TRUE(plane);
    EXPECT_LT(glm::dot(plane->normal, truePlane().normal), -0.99);
    points.erase({11, 4});
    points.erase({8, 1});
    EXPECT_FALSE(mirrorPlaneFromPoints(points));  // two points do not make a plane
}

TEST(MirrorPlane, FromTheMeshWhenTooFewPointsAreAccepted)
{
    const MeshIndex target(turnedTarget().geometry);
    // A start 5 degrees and a twentieth of the head off (a shape alignment does better): reflect-and-match
    // finds the plane.
    MirrorPlane start = truePlane();
    start.normal = glm::normalize(start.normal + glm::dvec3(0.0, 0.09, 0.0));
    start.offset += 0.05 * 0.25 * 1.6;
    const MirrorPlane plane = refineMirrorPlane(target, start);
    EXPECT_EQ(plane.source, MirrorPlane::Source::Mesh);
    expectNear(plane, truePlane(), 1.0, 0.002);

    // estimateMirrorPlane with one accepted point starts from the guide's plane carried by the alignment.
    Similarity guess;
    guess.rotation = glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(25.0), glm::dvec3(0, 1, 0)));
    guess.scale = 1.6;
    guess.translation = glm::dvec3(turnedTarget().truePosition({7, 1}));
    const MirrorPlane estimated =
        estimateMirrorPlane(target, turnedTarget().only({{8, 3}}), standardGuide().truth, guess);
    EXPECT_EQ(estimated.source, MirrorPlane::Source::Mesh);
    expectNear(estimated, truePlane(), 1.0, 0.002);
}

TEST(MirrorPoint, LipCornerToItsPartnerAndPupilToTheOtherEye)
{
    const GeneratedFace& face = turnedTarget();
    const MeshIndex target(face.geometry);
    const MirrorPlane plane = estimateMirrorPlane(target, face.only({{3, 5}, {3, 6}, {8, 3}, {8, 4}, {9, 3}}),
                                                  standardGuide().truth, Similarity{});
    EXPECT_EQ(plane.source, MirrorPlane::Source::Points);
    for (const auto& [from, to] : {std::pair<FeaturePointId, FeaturePointId>{{8, 3}, {8, 4}},
                                   {{3, 5}, {3, 6}},
                                   {{10, 1}, {10, 2}},
                                   {{2, 14}, {2, 13}}}) {
        const FeaturePoint* a = face.truth.find(from);
        const FeaturePoint* b = face.truth.find(to);
        const std::optional<VertexRef> v = mirrorPoint(target, plane, {a->surface, a->vertex});
        ASSERT_TRUE(v) << formatFeaturePointId(from);
        EXPECT_EQ(v->surface, b->surface) << formatFeaturePointId(from);
        EXPECT_EQ(v->vertex, b->vertex) << formatFeaturePointId(from);
    }
    EXPECT_EQ(mirroredSurface(target, plane, face.model.surfaceIndex("LeftEye")), face.model.surfaceIndex("RightEye"));
    EXPECT_EQ(mirroredSurface(target, plane, 0), 0);
    EXPECT_FALSE(mirrorPoint(target, plane, {0, -1}));
    // A used vertex is skipped.
    const FeaturePoint* corner = face.truth.find({8, 3});
    const FeaturePoint* partner = face.truth.find({8, 4});
    const std::optional<VertexRef> other =
        mirrorPoint(target, plane, {corner->surface, corner->vertex}, {{partner->surface, partner->vertex}});
    ASSERT_TRUE(other);
    EXPECT_NE(other->vertex, partner->vertex);
}

TEST(MirrorSide, MirrorsEveryLeftPointWithoutAPartner)
{
    const GeneratedFace& face = turnedTarget();
    const MeshIndex target(face.geometry);
    const FdpFile accepted = face.only({{3, 5}, {3, 6}, {9, 3}, {8, 3}, {3, 7}, {10, 5}, {2, 2}});
    const MirrorPlane plane = estimateMirrorPlane(target, accepted, standardGuide().truth, Similarity{});
    const std::vector<FeaturePoint> mirrored = mirrorSide(target, plane, accepted, FaceSide::Left);
    ASSERT_EQ(mirrored.size(), 3u);  // 8.4, 3.12, 10.6; 3.6 is there already, 9.3 and 2.2 are midline
    for (const FeaturePoint& p : mirrored) {
        const FeaturePoint* truth = face.truth.find(p.id());
        EXPECT_EQ(p.surface, truth->surface) << formatFeaturePointId(p.id());
        EXPECT_EQ(p.vertex, truth->vertex) << formatFeaturePointId(p.id());
    }
    EXPECT_TRUE(mirrorSide(target, plane, accepted, FaceSide::Right).empty());
}

}  // namespace
}  // namespace fdp::assist
