// The ears' lower and contact points on the model's auricle (src/detect/ear_points.cpp, through refineFeatures):
// on generated faces (upright and Z-up, their truth the generator's: the lowest vertex of the ear standing out of
// the head, the lowest and highest of its front edge's contacts with the skin) from points placed off, on the same
// faces without their ears or without ear points (nothing moves), and on the realistic head of ../shared/data
// (skipped when it is absent).

#include "../assist/generated_faces.h"
#include "assist/connected_parts.h"
#include "assist/mesh_index.h"
#include "placement_fixtures.h"
#include "detect/feature_refinement.h"
#include "detect/placement.h"
#include "fdp/fdp_file.h"
#include "vrml/loader.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace fdp::detect {
namespace {

using assist::testing::GeneratedFace;

using testing::at;
using testing::displace;
using testing::faceSize;
using testing::placementOf;

// The points the rule places, per side, and the ones it leaves to the ear fit.
const FeaturePointId kPlaced[] = {{10, 5}, {10, 6}, {10, 7}, {10, 8}, {10, 9}, {10, 10}};
const FeaturePointId kKept[] = {{10, 1}, {10, 2}, {10, 3}, {10, 4}};

constexpr RefinementOptions kEarsOnly{.brows = false, .chin = false, .chinCorners = false};

// The lower and contact points, as a registration leaves them: the lobe's a little up and back, the contacts
// behind and above (the frame's own directions, `size` face sizes).
void misplace(Placement& placement, const assist::MeshIndex& index, const FdpFile& truth, const FaceFrame& frame,
              float size)
{
    for (FeaturePointId id : kPlaced)
        displace(placement, index, id, at(truth, id) + 0.05f * size * (frame.up - frame.front));
}

class GeneratedEarPoses : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedEarPoses, LowerAndContactPointsGoOnTheAuricle)
{
    const glm::mat3 pose = GetParam() == 0
                               ? glm::mat3(1.0f)
                               : assist::testing::stretchThenTurn(glm::vec3(1.0f), glm::vec3(-90.0f, 0.0f, 25.0f));
    const FaceFrame frame{pose * glm::vec3(0, 0, 1), pose * glm::vec3(0, 1, 0), pose * glm::vec3(1, 0, 0)};
    for (int variant : {2, 5}) {
        const GeneratedFace face(assist::testing::faceOptions(variant, 12000, 1.0f, {0, 0, 0}), pose);
        const assist::MeshIndex index(face.geometry);
        const float size = faceSize(face.truth);
        Placement placement = placementOf(face.truth);
        misplace(placement, index, face.truth, frame, size);
        const Placement before = placement;
        refineFeatures(index, frame, size, placement, kEarsOnly);
        for (FeaturePointId id : {FeaturePointId{10, 5}, FeaturePointId{10, 6}}) {
            const PlacedPoint* p = placement.find(id);
            ASSERT_NE(p, nullptr);
            EXPECT_EQ(p->source, PointSource::Geometry) << formatFeaturePointId(id);
            const float was = glm::length(at(before, id) - at(face.truth, id));
            const float after = glm::length(at(placement, id) - at(face.truth, id));
            EXPECT_LT(after, 0.01f * size) << "variant " << variant << " " << formatFeaturePointId(id) << " is "
                                           << 100.0f * after / size << "% off (" << 100.0f * was / size << "%)";
        }
        // The generated ears are parts of their own, pushed into the head: their contacts stay as placed, and so
        // do the top and back.
        for (FeaturePointId id :
             {FeaturePointId{10, 7}, FeaturePointId{10, 8}, FeaturePointId{10, 9}, FeaturePointId{10, 10},
              FeaturePointId{10, 1}, FeaturePointId{10, 2}, FeaturePointId{10, 3}, FeaturePointId{10, 4}})
            EXPECT_EQ(placement.find(id)->point, before.find(id)->point) << formatFeaturePointId(id);
    }
}

INSTANTIATE_TEST_SUITE_P(EarPoints, GeneratedEarPoses, ::testing::Values(0, 1));

// A face whose ears are cut off (their triangles gone, as on a face mask whose ear points the guide still put
// somewhere) or that has no ear points: no auricle, nothing moves.
TEST(EarPoints, WithoutEarsOrEarPointsNothingMoves)
{
    GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const float size = faceSize(face.truth);
    const int skin = face.truth.find({10, 1})->surface;
    const std::vector<std::vector<int>> parts = assist::connectedParts(face.geometry);
    const std::vector<int>& skinParts = parts[std::size_t(skin)];
    const int head = skinParts[std::size_t(face.truth.find({2, 1})->vertex)];
    std::erase_if(face.triangles[std::size_t(skin)],
                  [&](const std::array<std::uint32_t, 3>& t) { return skinParts[t[0]] != head; });
    face.geometry[std::size_t(skin)].triangles = TriangleView::of(face.triangles[std::size_t(skin)]);
    const assist::MeshIndex earless(face.geometry);
    Placement placement = placementOf(face.truth);
    EXPECT_TRUE(refineFeatures(earless, {}, size, placement, kEarsOnly).empty());

    GeneratedFace whole(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const assist::MeshIndex index(whole.geometry);
    Placement noEarPoints = placementOf(whole.truth);
    std::erase_if(noEarPoints.points, [](const PlacedPoint& p) { return p.point.group == 10; });
    EXPECT_TRUE(refineFeatures(index, {}, size, noEarPoints, kEarsOnly).empty());
}

TEST(EarPoints, GivenEarPointsAreNeverMoved)
{
    const GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const assist::MeshIndex index(face.geometry);
    const float size = faceSize(face.truth);
    Placement placement = placementOf(face.truth);
    misplace(placement, index, face.truth, {}, size);
    for (PlacedPoint& p : placement.points)
        if (p.point.id() == FeaturePointId{10, 5})
            p.source = PointSource::Given;
    const Placement before = placement;
    const std::vector<FeaturePointId> moved = refineFeatures(index, {}, size, placement, kEarsOnly);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{10, 5}), 0);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{10, 6}), 1);
    EXPECT_EQ(placement.find({10, 5})->point, before.find({10, 5})->point);
}

// A top of the ear placed on the scalp well above the auricle: the auricle is not the ear the fit placed, and
// that side's points stay; the other side's lobe still moves.
TEST(EarPoints, AnAuricleDisagreeingWithThePlacedTopIsLeft)
{
    const GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const assist::MeshIndex index(face.geometry);
    const float size = faceSize(face.truth);
    Placement placement = placementOf(face.truth);
    misplace(placement, index, face.truth, {}, size);
    displace(placement, index, {10, 1}, at(face.truth, {10, 1}) + glm::vec3(0.0f, 0.2f * size, 0.0f));
    const Placement before = placement;
    const std::vector<FeaturePointId> moved = refineFeatures(index, {}, size, placement, kEarsOnly);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{10, 5}), 0);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{10, 6}), 1);
    EXPECT_EQ(placement.find({10, 5})->point, before.find({10, 5})->point);
}

// The realistic head's ears are part of its skin, the lobes attached to the cheek; from the points as detection
// placed them (the lobe and contacts 9-15% off) the rule puts them on its auricle.
TEST(EarPoints, RealisticHeadLowerAndContactPoints)
{
    const testing::RealisticHead head;
    if (!head.here)
        GTEST_SKIP() << "the realistic head is not on this machine";
    ASSERT_TRUE(head.ok()) << head.error;
    const FdpFile& truth = head.truth;
    const assist::MeshIndex& index = *head.index;
    const float size = head.size;
    const FaceFrame frame;  // the head looks along +z, up +y
    Placement placement = placementOf(truth);
    misplace(placement, index, truth, frame, size);
    const Placement before = placement;
    refineFeatures(index, frame, size, placement, kEarsOnly);
    // The lobe's bottom and the lower contacts on their vertices; the upper contacts nearer the truth (its helix
    // root lies a little deeper in the crease than the attachment line at the standoff).
    for (FeaturePointId id : kPlaced) {
        const float was = glm::length(at(before, id) - at(truth, id));
        const float after = glm::length(at(placement, id) - at(truth, id));
        EXPECT_LT(after, (id.index >= 9 ? 0.07f : 0.01f) * size)
            << formatFeaturePointId(id) << " is " << 100.0f * after / size << "% off";
        EXPECT_LT(after, was) << formatFeaturePointId(id);
    }
}

}  // namespace
}  // namespace fdp::detect
