// The pupil on the eyeball (detect/eyeball_pupil.h): through a cornea shell to the centre of the iris dish behind
// it, the front-most point of an eye that is one ball, one eye of a surface that holds both, and any way the face
// looks.
#include "detect/eyeball_pupil.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace fdp::detect {
namespace {

constexpr float kPi = 3.14159265f;

// Positions and triangles of one surface, several connected parts appended.
struct Eye {
    std::vector<glm::vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    int frontPole[4] = {-1, -1, -1, -1};  // per added part, its vertex on +z

    // A UV sphere of `radius` about `centre` (poles on z), its points shaped by `shape(polar angle, radius)`.
    template <typename Shape>
    void addSphere(const glm::vec3& centre, float radius, Shape shape, int part)
    {
        constexpr int kRings = 24, kSegments = 32;
        const auto first = std::uint32_t(positions.size());
        frontPole[part] = int(positions.size());
        positions.push_back(centre + glm::vec3(0.0f, 0.0f, shape(0.0f, radius)));
        for (int r = 1; r < kRings; ++r)
            for (int s = 0; s < kSegments; ++s) {
                const float polar = kPi * float(r) / kRings, around = 2.0f * kPi * float(s) / kSegments;
                const float z = std::cos(polar) * radius, rho = std::sin(polar) * radius;
                const glm::vec3 onSphere(rho * std::cos(around), rho * std::sin(around), z);
                positions.push_back(centre + glm::normalize(onSphere) * shape(polar, radius));
            }
        positions.push_back(centre + glm::vec3(0.0f, 0.0f, -radius));
        const auto ring = [&](int r, int s) { return first + 1 + std::uint32_t((r - 1) * kSegments + s % kSegments); };
        for (int s = 0; s < kSegments; ++s) {
            triangles.push_back({first, ring(1, s), ring(1, s + 1)});
            triangles.push_back({ring(kRings - 1, s), std::uint32_t(positions.size() - 1), ring(kRings - 1, s + 1)});
            for (int r = 1; r + 1 < kRings; ++r) {
                triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
                triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
            }
        }
    }
    // An eyeball of radius 12 whose iris (25 degrees about the front) is a dish 1.5 deep at its centre.
    void addEyeball(const glm::vec3& centre, int part)
    {
        addSphere(
            centre, 12.0f,
            [](float polar, float radius) {
                const float rim = 25.0f * kPi / 180.0f;
                if (polar >= rim)
                    return radius;
                const float dish = 1.5f * (1.0f - (polar / rim) * (polar / rim));
                return (radius * std::cos(polar) - dish) / std::cos(polar);
            },
            part);
    }
    // A clear shell over it, bulging 2 in front.
    void addCornea(const glm::vec3& centre, int part)
    {
        addSphere(
            centre, 12.4f,
            [](float polar, float radius) {
                const float cap = 35.0f * kPi / 180.0f;
                return polar < cap ? radius + 2.0f * std::cos(0.5f * kPi * polar / cap) : radius;
            },
            part);
    }
    void transform(const glm::mat4& m)
    {
        for (glm::vec3& p : positions)
            p = glm::vec3(m * glm::vec4(p, 1.0f));
    }
    ModelGeometry geometry() const { return {SurfaceGeometry("eye", positions, TriangleView::of(triangles))}; }
};

constexpr float kRadius = 15.0f;  // how far from the guide's point the pupil may be

TEST(EyeballPupil, ThroughTheCorneaToTheCentreOfTheIris)
{
    Eye eye;
    eye.addEyeball({0, 0, 0}, 0);
    eye.addCornea({0, 0, 0}, 1);
    const ModelGeometry model = eye.geometry();
    const assist::MeshIndex index(model);
    // The guide's point on the cornea, as the nearest-vertex snap left it.
    const VertexRef v = eyeballPupil(index, 0, eye.positions[std::size_t(eye.frontPole[1])], {0, 0, 1}, kRadius);
    EXPECT_EQ(v.vertex, eye.frontPole[0]);
    EXPECT_NEAR(index.position(v).z, 12.0f - 1.5f, 1e-3f);
}

TEST(EyeballPupil, AnEyeOfOneBallIsItsFrontMostPoint)
{
    Eye eye;
    eye.addCornea({0, 0, 0}, 0);
    const ModelGeometry model = eye.geometry();
    const assist::MeshIndex index(model);
    EXPECT_EQ(eyeballPupil(index, 0, {1.0f, 2.0f, 13.0f}, {0, 0, 1}, kRadius).vertex, eye.frontPole[0]);
}

TEST(EyeballPupil, OneSurfaceHoldingBothEyesGivesEachItsOwn)
{
    Eye eye;
    eye.addEyeball({-32, 0, 0}, 0);
    eye.addCornea({-32, 0, 0}, 1);
    eye.addEyeball({32, 0, 0}, 2);
    eye.addCornea({32, 0, 0}, 3);
    const ModelGeometry model = eye.geometry();
    const assist::MeshIndex index(model);
    EXPECT_EQ(eyeballPupil(index, 0, {-31, 1, 14}, {0, 0, 1}, kRadius).vertex, eye.frontPole[0]);
    EXPECT_EQ(eyeballPupil(index, 0, {33, -1, 14}, {0, 0, 1}, kRadius).vertex, eye.frontPole[2]);
}

TEST(EyeballPupil, AnyWayTheFaceLooks)
{
    Eye eye;
    eye.addEyeball({0, 0, 0}, 0);
    eye.addCornea({0, 0, 0}, 1);
    // A Blender export: Z up, looking along -y; then turned 30 degrees about its up.
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 30.0f * kPi / 180.0f, glm::vec3(0, 0, 1)) *
                           glm::rotate(glm::mat4(1.0f), 90.0f * kPi / 180.0f, glm::vec3(1, 0, 0));
    eye.transform(turn);
    const glm::vec3 front = glm::normalize(glm::vec3(turn * glm::vec4(0, 0, 1, 0)));
    const ModelGeometry model = eye.geometry();
    const assist::MeshIndex index(model);
    EXPECT_EQ(eyeballPupil(index, 0, eye.positions[std::size_t(eye.frontPole[1])], front, kRadius).vertex,
              eye.frontPole[0]);
}

TEST(EyeballPupil, NothingWhenNoPartIsNearTheGuidesPoint)
{
    Eye eye;
    eye.addEyeball({0, 0, 0}, 0);
    const ModelGeometry model = eye.geometry();
    const assist::MeshIndex index(model);
    EXPECT_EQ(eyeballPupil(index, 0, {100, 0, 0}, {0, 0, 1}, kRadius).surface, -1);
    EXPECT_EQ(eyeballPupil(index, 3, {0, 0, 12}, {0, 0, 1}, kRadius).surface, -1);  // no such surface
}

}  // namespace
}  // namespace fdp::detect
