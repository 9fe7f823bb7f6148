// The tongue's points measured from its tip (detect/tongue_points.h): 6.2 on the top of the midline and 6.3/6.4
// at the borders, at the depth asked for behind the tip, however the face is turned; nothing when the tongue is
// shorter than that.
#include "detect/tongue_points.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace fdp::detect {
namespace {

constexpr float kPi = 3.14159265f;

// An ellipsoid tongue: 20 to each side, 8 up and down, 40 long; its tip at the origin, lying back along -z.
struct Tongue {
    std::vector<glm::vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    explicit Tongue(const glm::mat4& pose)
    {
        constexpr int kRings = 40, kSegments = 48;
        for (int r = 0; r <= kRings; ++r)
            for (int s = 0; s < kSegments; ++s) {
                const float polar = kPi * float(r) / kRings, around = 2.0f * kPi * float(s) / kSegments;
                const glm::vec3 p(20.0f * std::sin(polar) * std::cos(around), 8.0f * std::sin(polar) * std::sin(around),
                                  -40.0f + 40.0f * std::cos(polar));
                positions.push_back(glm::vec3(pose * glm::vec4(p, 1.0f)));
            }
        for (int r = 0; r < kRings; ++r)
            for (int s = 0; s < kSegments; ++s) {
                const auto at = [&](int rr, int ss) { return std::uint32_t(rr * kSegments + ss % kSegments); };
                triangles.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1)});
                triangles.push_back({at(r, s), at(r + 1, s + 1), at(r, s + 1)});
            }
    }
    ModelGeometry geometry() const { return {SurfaceGeometry("tongue", positions, TriangleView::of(triangles))}; }
};

void expectPointsAt20(const glm::mat4& pose)
{
    const Tongue tongue(pose);
    const ModelGeometry model = tongue.geometry();
    const assist::MeshIndex index(model);
    const auto axis = [&](const glm::vec3& v) { return glm::normalize(glm::vec3(pose * glm::vec4(v, 0.0f))); };
    const glm::vec3 tip(pose * glm::vec4(0, 0, 0, 1));
    const std::optional<TonguePoints> t =
        tonguePointsBehindTip(index, 0, tip, 20.0f, axis({0, 0, 1}), axis({0, 1, 0}), axis({1, 0, 0}));
    ASSERT_TRUE(t.has_value());
    // In the tongue's own frame: at z = -20 its section is 17.3 to each side and 6.9 high.
    const glm::mat4 back = glm::inverse(pose);
    const auto local = [&](const VertexRef& v) { return glm::vec3(back * glm::vec4(index.position(v), 1.0f)); };
    const float spacing = index.spacing(0);
    EXPECT_NEAR(local(t->middle).x, 0.0f, spacing);
    EXPECT_NEAR(local(t->middle).y, 6.93f, spacing);
    EXPECT_NEAR(local(t->middle).z, -20.0f, spacing);
    EXPECT_NEAR(local(t->left).x, 17.3f, spacing);
    EXPECT_NEAR(local(t->left).z, -20.0f, spacing);
    EXPECT_NEAR(local(t->right).x, -17.3f, spacing);
    EXPECT_NEAR(local(t->right).z, -20.0f, spacing);
}

TEST(TonguePoints, OnTheTopAndAtTheBordersAtTheDepthBehindTheTip) { expectPointsAt20(glm::mat4(1.0f)); }

TEST(TonguePoints, AZUpFaceTurnedThirtyDegrees)
{
    expectPointsAt20(glm::rotate(glm::mat4(1.0f), 30.0f * kPi / 180.0f, glm::vec3(0, 0, 1)) *
                     glm::rotate(glm::mat4(1.0f), 90.0f * kPi / 180.0f, glm::vec3(1, 0, 0)));
}

TEST(TonguePoints, NothingWhenTheTongueIsShorterThanTheDepth)
{
    const Tongue tongue{glm::mat4(1.0f)};
    const ModelGeometry model = tongue.geometry();
    const assist::MeshIndex index(model);
    EXPECT_FALSE(tonguePointsBehindTip(index, 0, {0, 0, 0}, 79.0f, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}).has_value());
    EXPECT_FALSE(tonguePointsBehindTip(index, 2, {0, 0, 0}, 20.0f, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}).has_value());
}

}  // namespace
}  // namespace fdp::detect
