// The geometric refinements after the placement (src/detect/feature_refinement.h): the brows under a brow mesh,
// the chin on its midline profile and its corners. On generated faces given brow cards of our own (upright and Z-up),
// on the same faces without cards or with eyelash-like cards (nothing moves), and on the realistic head of
// ../shared/data (skipped when it is absent).

#include "../assist/generated_faces.h"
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
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

namespace fdp::detect {
namespace {

using assist::testing::GeneratedFace;
using Triangle = std::array<std::uint32_t, 3>;

using testing::at;
using testing::displace;
using testing::faceSize;
using testing::placementOf;

// The skin point nearest `p`.
glm::vec3 onSkin(const assist::MeshIndex& index, int skin, const glm::vec3& p)
{
    return index.closestPoint(skin, index.nearestOn(skin, p).vertex, p);
}

// Brow cards for a face: per side a strip of quads `gap` in front of the skin, `width` tall, along a curve through
// the face's true brow points raised by `raise` (all in face sizes), and where the rule should put the brows:
// the skin under each card's inner end, top edge halfway across, outer end.
struct BrowCards {
    std::vector<glm::vec3> positions;
    std::vector<Triangle> triangles;
    glm::vec3 expected[2][3];  // [left, right][inner, top, outer]
};

BrowCards browCards(const assist::MeshIndex& index, int skin, const FdpFile& truth, const detect::FaceFrame& frame,
                    float raise = 0.05f, float gap = 0.02f, float width = 0.06f)
{
    const float size = faceSize(truth);
    const auto normalAt = [&](const glm::vec3& p) { return index.normal(index.nearestOn(skin, p)); };
    BrowCards cards;
    const int stations = 10;
    for (int side = 0; side < 2; ++side) {
        const int g = side == 0 ? 1 : 2;  // 4.1 / 4.2
        const glm::vec3 p0 = at(truth, {4, g}) + raise * size * frame.up;
        const glm::vec3 p1 = at(truth, {4, g + 2}) + raise * size * frame.up;
        const glm::vec3 p2 = at(truth, {4, g + 4}) + raise * size * frame.up;
        const auto first = std::uint32_t(cards.positions.size());
        std::vector<glm::vec3> high;
        for (int i = 0; i < stations; ++i) {
            const float t = float(i) / float(stations - 1);
            const glm::vec3 c =
                2.0f * (t - 0.5f) * (t - 1.0f) * p0 - 4.0f * t * (t - 1.0f) * p1 + 2.0f * t * (t - 0.5f) * p2;
            for (float h : {-0.5f, 0.5f}) {
                const glm::vec3 s = onSkin(index, skin, c + h * width * size * frame.up);
                cards.positions.push_back(s + gap * size * normalAt(s));
            }
            high.push_back(cards.positions.back());
        }
        for (std::uint32_t i = 0; i + 1 < std::uint32_t(stations); ++i) {
            const std::uint32_t a = first + 2 * i;
            cards.triangles.push_back({a, a + 2, a + 3});
            cards.triangles.push_back({a, a + 3, a + 1});
        }
        const glm::vec3 inner = 0.5f * (cards.positions[first] + cards.positions[first + 1]);
        const glm::vec3 outer = 0.5f * (cards.positions[first + 2 * stations - 2] + cards.positions.back());
        // The top edge halfway across, between the two stations around it.
        const float halfway = 0.5f * (glm::dot(inner, frame.left) + glm::dot(outer, frame.left));
        glm::vec3 top = high[0];
        for (int i = 0; i + 1 < stations; ++i) {
            const float a = glm::dot(high[i], frame.left), b = glm::dot(high[i + 1], frame.left);
            if ((halfway - a) * (halfway - b) <= 0.0f && a != b)
                top = high[i] + (halfway - a) / (b - a) * (high[i + 1] - high[i]);
        }
        cards.expected[side][0] = onSkin(index, skin, inner);
        cards.expected[side][1] = onSkin(index, skin, top);
        cards.expected[side][2] = onSkin(index, skin, outer);
    }
    return cards;
}

detect::FaceFrame frameOf(const glm::mat3& pose)
{
    return {pose * glm::vec3(0, 0, 1), pose * glm::vec3(0, 1, 0), pose * glm::vec3(1, 0, 0)};
}

const FeaturePointId kBrows[2][3] = {{{4, 1}, {4, 3}, {4, 5}}, {{4, 2}, {4, 4}, {4, 6}}};

class BrowCardPoses : public ::testing::TestWithParam<int> {};

TEST_P(BrowCardPoses, BrowsGoOnTheSkinUnderTheCardsEndsAndTopEdge)
{
    const glm::mat3 pose = GetParam() == 0
                               ? glm::mat3(1.0f)
                               : glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)));
    const GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}), pose);
    const FaceFrame frame = frameOf(pose);
    const float size = faceSize(face.truth);
    const int skin = face.truth.find({4, 1})->surface;
    const assist::MeshIndex skinIndex(face.geometry);
    const BrowCards cards = browCards(skinIndex, skin, face.truth, frame);
    ModelGeometry geometry = face.geometry;
    geometry.push_back({"Eyebrows", cards.positions, TriangleView::of(cards.triangles)});
    const assist::MeshIndex index(geometry);

    Placement placement = placementOf(face.truth);
    const float spacing = index.spacing(skin);
    const std::vector<FeaturePointId> moved =
        refineFeatures(index, frame, size, placement, {.chin = false, .chinCorners = false, .ears = false});
    EXPECT_EQ(moved.size(), 6u);
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k < 3; ++k) {
            const FeaturePointId id = kBrows[side][k];
            const PlacedPoint* p = placement.find(id);
            ASSERT_NE(p, nullptr);
            EXPECT_EQ(p->source, PointSource::Geometry);
            EXPECT_NE(p->reason.find("brow mesh"), std::string::npos) << p->reason;
            EXPECT_EQ(p->point.surface, skin);
            // On the skin vertex under the card's place: within a vertex spacing (the snap) and 1% (the card's
            // end is its middle, the top edge is interpolated between stations here).
            EXPECT_LT(glm::length(at(placement, id) - cards.expected[side][k]), spacing + 0.01f * size)
                << formatFeaturePointId(id) << " is "
                << 100.0f * glm::length(at(placement, id) - cards.expected[side][k]) / size << "% off";
            // The cards lie above the generator's brows: every point moved up.
            EXPECT_GT(glm::dot(at(placement, id) - at(face.truth, id), frame.up), 0.02f * size)
                << formatFeaturePointId(id);
        }
}

INSTANTIATE_TEST_SUITE_P(FeatureRefinement, BrowCardPoses, ::testing::Values(0, 1));

TEST(FeatureRefinement, WithoutABrowMeshNothingMoves)
{
    const GeneratedFace face(assist::testing::faceOptions(5, 12000, 1.0f, {0, 0, 0}));
    const assist::MeshIndex index(face.geometry);
    Placement placement = placementOf(face.truth);
    const std::vector<FeaturePointId> moved = refineFeatures(index, {}, faceSize(face.truth), placement,
                                                             {.chin = false, .chinCorners = false, .ears = false});
    EXPECT_TRUE(moved.empty());
    for (const PlacedPoint& p : placement.points)
        EXPECT_EQ(p.source, PointSource::Guide);
}

// Eyelash cards: strips on each upper lid's margin, leaning forward over the eyeball. Thin, long, near the skin,
// and over the eye, but they touch the eyeball and lie at the lid, not above it.
TEST(FeatureRefinement, EyelashCardsAreNoBrows)
{
    const GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const float size = faceSize(face.truth);
    std::vector<glm::vec3> positions;
    std::vector<Triangle> triangles;
    for (int side = 0; side < 2; ++side) {
        const glm::vec3 ends[3] = {at(face.truth, {3, side == 0 ? 11 : 8}), at(face.truth, {3, side == 0 ? 1 : 2}),
                                   at(face.truth, {3, side == 0 ? 7 : 12})};
        const auto first = std::uint32_t(positions.size());
        for (int i = 0; i < 9; ++i) {
            const float t = float(i) / 8.0f;
            const glm::vec3 c = 2.0f * (t - 0.5f) * (t - 1.0f) * ends[0] - 4.0f * t * (t - 1.0f) * ends[1] +
                                2.0f * t * (t - 0.5f) * ends[2];
            positions.push_back(c + 0.005f * size * glm::vec3(0, 0, 1));
            positions.push_back(c + size * glm::vec3(0.0f, 0.04f, 0.04f));
        }
        for (std::uint32_t i = 0; i < 8; ++i) {
            const std::uint32_t a = first + 2 * i;
            triangles.push_back({a, a + 2, a + 3});
            triangles.push_back({a, a + 3, a + 1});
        }
    }
    ModelGeometry geometry = face.geometry;
    geometry.push_back({"Eyelashes", positions, TriangleView::of(triangles)});
    const assist::MeshIndex index(geometry);
    Placement placement = placementOf(face.truth);
    EXPECT_TRUE(
        refineFeatures(index, {}, size, placement, {.chin = false, .chinCorners = false, .ears = false}).empty());
}

TEST(FeatureRefinement, GivenPointsAreNeverMoved)
{
    const GeneratedFace face(assist::testing::faceOptions(3, 12000, 1.0f, {0, 0, 0}));
    const int skin = face.truth.find({4, 1})->surface;
    const assist::MeshIndex skinIndex(face.geometry);
    const BrowCards cards = browCards(skinIndex, skin, face.truth, {});
    ModelGeometry geometry = face.geometry;
    geometry.push_back({"Eyebrows", cards.positions, TriangleView::of(cards.triangles)});
    const assist::MeshIndex index(geometry);
    Placement placement = placementOf(face.truth);
    for (PlacedPoint& p : placement.points)
        if (p.point.id() == FeaturePointId{4, 1} || p.point.id() == FeaturePointId{2, 1})
            p.source = PointSource::Given;
    const Placement before = placement;
    const std::vector<FeaturePointId> moved = refineFeatures(index, {}, faceSize(face.truth), placement);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{4, 1}), 0);
    EXPECT_EQ(std::count(moved.begin(), moved.end(), FeaturePointId{4, 2}), 1);
    EXPECT_EQ(placement.find({4, 1})->point, before.find({4, 1})->point);
    EXPECT_EQ(placement.find({2, 1})->point, before.find({2, 1})->point);
}

// The generated faces' chins are round or their undersides rise towards the neck, and the chin comes no more
// than a vertex spacing forward of the lip's hollow: neither rule is sure there, so the registration's points
// stay (their truth, the generator's, is the lowest point and the most prominent one along a forward leaned
// 20 degrees down).
TEST(FeatureRefinement, GeneratedChinsAreLeftAsPlaced)
{
    for (int variant : {1, 3, 5, 7, 9}) {
        const GeneratedFace face(assist::testing::faceOptions(variant, 12000, 1.0f, {0, 0, 0}));
        const assist::MeshIndex index(face.geometry);
        Placement placement = placementOf(face.truth);
        EXPECT_TRUE(refineFeatures(index, {}, faceSize(face.truth), placement, {.brows = false, .ears = false}).empty())
            << "variant " << variant;
    }
}

const FeaturePointId kChinCorners[2] = {{2, 11}, {2, 12}};

// A generated face whose chin and neck are cut flat and level 0.03 face sizes above the chin's bottom (every
// skin vertex below raised to that height), then posed: a chin with a flat underside and lower corners.
facegen::FaceModel flatChinFace(int variant, const glm::mat3& pose)
{
    facegen::FaceModel model = facegen::generateFace(assist::testing::faceOptions(variant, 12000, 1.0f, {0, 0, 0}));
    const facegen::Landmark* bottom = model.landmark("2.1");
    const glm::vec3 eye = model.landmark("3.5")->position;
    const float cut = bottom->position.y + 0.03f * glm::length(eye - bottom->position);
    for (glm::vec3& p : model.surfaces[0].positions)
        p.y = std::max(p.y, cut);
    model.surfaces[0].normals.clear();
    for (facegen::Landmark& l : model.landmarks)
        if (l.surface == 0)
            l.position = model.surfaces[0].positions[std::size_t(l.vertex)];
    return GeneratedFace::transformed(std::move(model), pose);
}

// On a flat-bottomed chin the corners go to the chin's lower outline at 2.1's depth, halfway across between 8.7
// and 8.3 (8.8 and 8.4): the lowest skin vertex near that vertical line. Upright and Z-up turned 20 degrees; a
// corner whose mouth corner is missing stays.
class ChinCornerPoses : public ::testing::TestWithParam<int> {};

TEST_P(ChinCornerPoses, CornersGoOnTheFlatChinsLowerOutline)
{
    const glm::mat3 pose = GetParam() == 0
                               ? glm::mat3(1.0f)
                               : glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0)) *
                                           glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::vec3(0, 1, 0)));
    const FaceFrame frame = frameOf(pose);
    for (int variant : {1, 5, 9}) {
        const GeneratedFace face(flatChinFace(variant, pose));
        const assist::MeshIndex index(face.geometry);
        const float size = faceSize(face.truth), spacing = index.spacing(0);
        Placement placement = placementOf(face.truth);
        for (int side = 0; side < 2; ++side)
            displace(placement, index, kChinCorners[side],
                     at(face.truth, kChinCorners[side]) + (side == 0 ? 0.08f : -0.08f) * size * frame.left -
                         0.05f * size * frame.front);
        const std::vector<FeaturePointId> moved =
            refineFeatures(index, frame, size, placement, {.brows = false, .chin = false, .ears = false});
        EXPECT_EQ(moved.size(), 2u) << "variant " << variant;
        const glm::vec3 bottom = at(face.truth, {2, 1});
        const float halfway = 0.25f * (glm::dot(at(face.truth, {8, 7}) - at(face.truth, {8, 8}), frame.left) +
                                       glm::dot(at(face.truth, {8, 3}) - at(face.truth, {8, 4}), frame.left));
        for (int side = 0; side < 2; ++side) {
            const FeaturePointId id = kChinCorners[side];
            EXPECT_EQ(placement.find(id)->source, PointSource::Geometry) << "variant " << variant;
            // Within a spacing and a half of the vertical line (the midline is x = 0 before the pose), and no
            // skin vertex near the line is more than a spacing lower: on the chin's lower outline.
            const glm::vec3 line =
                (side == 0 ? halfway : -halfway) * frame.left + glm::dot(bottom, frame.front) * frame.front;
            const auto offLine = [&](const glm::vec3& p) {
                return glm::length(p - line - glm::dot(p - line, frame.up) * frame.up);
            };
            const glm::vec3 corner = at(placement, id);
            EXPECT_LT(offLine(corner), 1.5f * spacing) << "variant " << variant << " " << formatFeaturePointId(id)
                                                       << " is " << 100.0f * offLine(corner) / size << "% off the line";
            for (const glm::vec3& p : face.geometry[0].positions)
                if (offLine(p) <= spacing)
                    EXPECT_GT(glm::dot(p - corner, frame.up), -spacing) << "variant " << variant;
        }

        // Without 8.3 the left corner has no band across the face: it stays; the right one is still found.
        Placement without = placementOf(face.truth);
        std::erase_if(without.points, [](const PlacedPoint& p) { return p.point.id() == FeaturePointId{8, 3}; });
        for (int side = 0; side < 2; ++side)
            displace(without, index, kChinCorners[side],
                     at(face.truth, kChinCorners[side]) + (side == 0 ? 0.08f : -0.08f) * size * frame.left);
        const glm::vec3 before = at(without, kChinCorners[0]);
        refineFeatures(index, frame, size, without, {.brows = false, .chin = false, .ears = false});
        EXPECT_EQ(at(without, kChinCorners[0]), before) << "variant " << variant;
        EXPECT_EQ(without.find(kChinCorners[0])->source, PointSource::Guide);
        EXPECT_EQ(without.find(kChinCorners[1])->source, PointSource::Geometry);
    }
}

INSTANTIATE_TEST_SUITE_P(FeatureRefinement, ChinCornerPoses, ::testing::Values(0, 1));

// The realistic head has eyebrow cards floating 1-4 mm over its skin and a chin with a nearly flat underside; its
// truth puts the brows under the cards and 2.1 where the chin's front curve meets the underside.
TEST(FeatureRefinement, RealisticHeadBrowsAndChin)
{
    const testing::RealisticHead head;
    if (!head.here)
        GTEST_SKIP() << "the realistic head is not on this machine";
    ASSERT_TRUE(head.ok()) << head.error;
    const FdpFile& truth = head.truth;
    const assist::MeshIndex& index = *head.index;
    const float size = head.size;
    const FaceFrame frame;  // the head looks along +z, up +y

    // Where a browless guide and the registration put them (as detection did before these rules): the brows
    // 8% too high, 2.1 on the chin's underside 7% behind, 2.10 5% low.
    Placement placement = placementOf(truth);
    for (const auto& side : kBrows)
        for (FeaturePointId id : side)
            displace(placement, index, id, at(truth, id) + 0.08f * size * frame.up);
    displace(placement, index, {2, 1}, at(truth, {2, 1}) - 0.07f * size * frame.front);
    displace(placement, index, {2, 10}, at(truth, {2, 10}) - 0.05f * size * frame.up);
    // The chin corners 6% out and 8% back, as the registration put them.
    for (FeaturePointId id : kChinCorners)
        displace(placement, index, id,
                 at(truth, id) + 0.06f * size * glm::sign(at(truth, id).x) * frame.left - 0.08f * size * frame.front);

    refineFeatures(index, frame, size, placement);
    for (const auto& side : kBrows)
        for (FeaturePointId id : side)
            EXPECT_LT(glm::length(at(placement, id) - at(truth, id)), 0.02f * size)
                << formatFeaturePointId(id) << " is " << 100.0f * glm::length(at(placement, id) - at(truth, id)) / size
                << "% off";
    // The corners from 10% off to 7.6%: with the truth's own lip points the halfway line lies 5 mm outside the
    // truth's corners (which are a sixth of the way from 8.7 to 8.3), and the mesh is coarse there.
    for (FeaturePointId id : kChinCorners) {
        EXPECT_EQ(placement.find(id)->source, PointSource::Geometry);
        EXPECT_LT(glm::length(at(placement, id) - at(truth, id)), 0.08f * size) << formatFeaturePointId(id);
    }
    for (FeaturePointId id : {FeaturePointId{2, 1}, FeaturePointId{2, 10}})
        EXPECT_LT(glm::length(at(placement, id) - at(truth, id)), 0.02f * size)
            << formatFeaturePointId(id) << " is " << 100.0f * glm::length(at(placement, id) - at(truth, id)) / size
            << "% off";
}

}  // namespace
}  // namespace fdp::detect
