// The guide's choice of view, as a table over a head-sized box, and the camera poses it turns into.
#include "views/guide_camera.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

namespace fdp {
namespace {

using render::ViewPreset;

// A head about 0.25 tall, face towards +z, the face's left at +x.
const glm::vec3 kMin(-0.085f, -0.14f, -0.11f), kMax(0.085f, 0.13f, 0.11f);

struct Row {
    const char* id;
    glm::vec3 point;
    int surface;
    ViewPreset preset;
    int yawSign;    // -1, 0, +1: the extra turn
    int pitchSign;  // +1: from above
    bool isolates;
};

class GuideCameraTable : public ::testing::TestWithParam<Row> {};

TEST_P(GuideCameraTable, ChoosesTheView)
{
    const Row& row = GetParam();
    GuideShotInput in;
    in.id = *parseFeaturePointId(row.id);
    in.point = row.point;
    in.surface = row.surface;
    in.modelMin = kMin;
    in.modelMax = kMax;
    in.surfaceMin = row.point - glm::vec3(0.02f, 0.005f, 0.03f);
    in.surfaceMax = row.point + glm::vec3(0.02f, 0.005f, 0.01f);
    const GuideShot shot = chooseGuideShot(in);
    EXPECT_EQ(shot.preset, row.preset);
    EXPECT_EQ(shot.yawDegrees > 1.0f ? 1 : shot.yawDegrees < -1.0f ? -1 : 0, row.yawSign);
    EXPECT_EQ(shot.pitchDegrees > 1.0f ? 1 : shot.pitchDegrees < -1.0f ? -1 : 0, row.pitchSign);
    EXPECT_EQ(shot.isolatedSurface, row.isolates ? row.surface : -1);
    const std::string_view id = row.id;
    EXPECT_EQ(shot.xray, id == "7.1" || id == "2.2" || id == "2.7");

    // Not the whole head, not too close: the framed radius is a fraction of the head's.
    const float head = 0.5f * glm::length(kMax - kMin);
    EXPECT_GT(shot.radius, 0.05f * head);
    EXPECT_LT(shot.radius, 0.6f * head);

    // Wherever it looks from, the point lands well inside a 400 x 300 view.
    render::Camera camera;
    camera.frame(kMin, kMax);
    applyPose(camera, poseOf(shot));
    const render::Viewport viewport{400, 300, 1.0f};
    bool visible = false;
    const glm::vec3 screen = camera.worldToScreen(row.point, viewport, &visible);
    EXPECT_TRUE(visible);
    EXPECT_GT(screen.x, 0.1f * 400);
    EXPECT_LT(screen.x, 0.9f * 400);
    EXPECT_GT(screen.y, 0.1f * 300);
    EXPECT_LT(screen.y, 0.9f * 300);
}

INSTANTIATE_TEST_SUITE_P(Points, GuideCameraTable,
                         ::testing::Values(Row{"8.3", {0.025f, -0.06f, 0.1f}, 0, ViewPreset::Front, 0, 0, false},
                                           Row{"2.2", {0.0f, -0.065f, 0.095f}, 0, ViewPreset::Front, 0, 0, false},
                                           Row{"2.7", {-0.012f, -0.065f, 0.094f}, 0, ViewPreset::Front, 0, 0, false},
                                           Row{"2.1", {0.0f, -0.12f, 0.08f}, 0, ViewPreset::Front, 0, 0, false},
                                           Row{"3.5", {0.03f, 0.03f, 0.09f}, 1, ViewPreset::Front, 0, 0, false},
                                           Row{"3.6", {-0.03f, 0.03f, 0.09f}, 2, ViewPreset::Front, 0, 0, false},
                                           Row{"10.1", {0.08f, 0.04f, 0.0f}, 0, ViewPreset::Left, 0, 0, false},
                                           Row{"10.6", {-0.08f, -0.01f, 0.0f}, 0, ViewPreset::Right, 0, 0, false},
                                           Row{"11.6", {0.0f, 0.03f, -0.11f}, 0, ViewPreset::Left, 1, 0, true},
                                           Row{"7.1", {0.0f, -0.06f, -0.03f}, -1, ViewPreset::Left, 0, 0, false},
                                           Row{"11.4", {0.0f, 0.13f, 0.0f}, 0, ViewPreset::Front, 0, 1, true},
                                           Row{"11.5", {0.0f, 0.135f, 0.0f}, 6, ViewPreset::Front, 0, 1, false},
                                           Row{"6.1", {0.0f, -0.055f, 0.07f}, 5, ViewPreset::Front, 0, 1, true},
                                           Row{"9.10", {0.0f, -0.05f, 0.085f}, 3, ViewPreset::Front, 0, 1, true},
                                           Row{"9.9", {0.0f, -0.07f, 0.08f}, 4, ViewPreset::Front, 0, 1, true},
                                           Row{"2.13", {0.07f, -0.07f, 0.0f}, 0, ViewPreset::Front, 1, 0, false},
                                           Row{"2.14", {-0.07f, -0.07f, 0.0f}, 0, ViewPreset::Front, -1, 0, false},
                                           Row{"5.2", {-0.05f, -0.03f, 0.07f}, 0, ViewPreset::Front, -1, 0, false},
                                           Row{"9.3", {0.0f, -0.01f, 0.115f}, 0, ViewPreset::Front, 0, 0, false}),
                         [](const ::testing::TestParamInfo<Row>& info) {
                             std::string name = info.param.id;
                             for (char& c : name)
                                 if (c == '.')
                                     c = '_';
                             return "fp" + name;
                         });

TEST(GuideCameraTest, TheTongueOnNoSurfaceIsNotIsolated)
{
    GuideShotInput in;
    in.id = {6, 1};
    in.surface = -1;
    EXPECT_EQ(chooseGuideShot(in).isolatedSurface, -1);
}

TEST(GuideCameraTest, PoseRoundTripsThroughTheCamera)
{
    render::Camera camera;
    camera.frame(kMin, kMax);
    const CameraPose pose{60.0f, 30.0f, glm::vec3(0.01f, 0.02f, 0.03f), 0.05f};
    applyPose(camera, pose);
    const CameraPose back = poseOf(camera);
    EXPECT_NEAR(back.yawDegrees, 60.0f, 0.01f);
    EXPECT_NEAR(back.pitchDegrees, 30.0f, 0.01f);
    EXPECT_NEAR(glm::distance(back.target, pose.target), 0.0f, 1e-6f);
    EXPECT_NEAR(back.radius, 0.05f, 1e-5f);
    // Yaw 90 is the Left preset: the eye on the face's left, +x.
    applyPose(camera, {90.0f, 0.0f, glm::vec3(0.0f), 0.1f});
    EXPECT_GT(camera.eye().x, 0.0f);
    EXPECT_NEAR(camera.eye().z, 0.0f, 1e-4f);
    // Pitch up to 90 is from above.
    applyPose(camera, {0.0f, 90.0f, glm::vec3(0.0f), 0.1f});
    EXPECT_GT(camera.eye().y, 0.99f * camera.distance());
}

TEST(GuideCameraTest, InterpolationTurnsTheShortWayRound)
{
    const CameraPose a{170.0f, 0.0f, glm::vec3(0.0f), 1.0f};
    const CameraPose b{-170.0f, 20.0f, glm::vec3(1.0f), 4.0f};
    const CameraPose half = interpolate(a, b, 0.5f);
    EXPECT_NEAR(std::abs(half.yawDegrees), 180.0f, 1e-3f);
    EXPECT_NEAR(half.pitchDegrees, 10.0f, 1e-4f);
    EXPECT_NEAR(half.radius, 2.0f, 1e-4f);
    EXPECT_NEAR(half.target.x, 0.5f, 1e-6f);
    EXPECT_NEAR(interpolate(a, b, 1.0f).radius, 4.0f, 1e-5f);
}

}  // namespace
}  // namespace fdp
