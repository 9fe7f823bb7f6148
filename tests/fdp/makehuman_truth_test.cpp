// The hand-placed ground truth of the realistic head (tests/data/fdp/makehuman-head-truth.fdp, placed as
// docs/assisted-placement.md "The realistic head's truth" says) against the head itself, which is not ours to ship:
// it is read from ../shared/data/ and the checks that need it skip when it is absent.

#include "fdp/fdp_file.h"
#include "fdp/feature_points.h"
#include "fdp/model_geometry.h"
#include "fdp/profile.h"
#include "fdp/validate.h"
#include "vrml/loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

namespace fdp {
namespace {

const std::string kTruth = std::string(FDP_TEST_DATA_DIR) + "/fdp/makehuman-head-truth.fdp";
const std::string kHead = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";

FdpFile readTruth()
{
    const ReadResult r = readFdpFile(kTruth);
    EXPECT_TRUE(r.loaded) << kTruth;
    for (const FdpDiagnostic& d : r.diagnostics)
        ADD_FAILURE() << d.format();
    return r.file;
}

// The surface a point belongs on, by the head's surface names (fdptool info lists them).
std::string expectedSurface(FeaturePointId id)
{
    if (id == FeaturePointId{3, 5})
        return "eye_L";
    if (id == FeaturePointId{3, 6})
        return "eye_R";
    if (id.group == 6)
        return "tongue";
    if (id == FeaturePointId{9, 8} || id == FeaturePointId{9, 10})
        return "teeth_upper";
    if (id == FeaturePointId{9, 9} || id == FeaturePointId{9, 11})
        return "teeth_lower";
    return "skin";
}

TEST(MakehumanTruth, DefinesEveryStandardPointButTheHairThickness)
{
    const FdpFile truth = readTruth();
    EXPECT_EQ(truth.headerRest, "makehuman-head.wrl 0 0 0 0 0 0");
    EXPECT_EQ(truth.points.size(), std::size_t(kStandardPointCount - 1));
    const FeaturePointId hairThickness{11, 5};
    for (const FeaturePointInfo& info : standardFeaturePoints())
        EXPECT_EQ(truth.find(info.id) != nullptr, info.id != hairThickness) << formatFeaturePointId(info.id);
}

TEST(MakehumanTruth, EveryPointIsAVertexOfTheHeadAtItsStoredPosition)
{
    if (!std::filesystem::exists(kHead))
        GTEST_SKIP() << kHead << " is not on this machine";
    const vrml::LoadResult head = vrml::loadFile(kHead);
    ASSERT_TRUE(head.ok()) << head.errorMessage();
    const ModelGeometry model = geometryOf(*head.scene);
    const FdpFile truth = readTruth();
    ASSERT_FALSE(truth.points.empty());

    for (const FeaturePoint& p : truth.points) {
        const std::string id = formatFeaturePointId(p.id());
        ASSERT_GE(p.surface, 0) << id;
        ASSERT_LT(std::size_t(p.surface), model.size()) << id;
        const SurfaceGeometry& surface = model[std::size_t(p.surface)];
        EXPECT_EQ(surface.name, expectedSurface(p.id())) << id;
        ASSERT_GE(p.vertex, 0) << id;
        ASSERT_LT(std::size_t(p.vertex), surface.positions.size()) << id;
        const glm::vec3 v = surface.positions[std::size_t(p.vertex)];
        EXPECT_NEAR(p.position.x, v.x, 1e-6f) << id;
        EXPECT_NEAR(p.position.y, v.y, 1e-6f) << id;
        EXPECT_NEAR(p.position.z, v.z, 1e-6f) << id;
    }

    // Nothing but the hair thickness is missing, and nothing else is found: sides, order, surfaces, shared vertices.
    const ValidationReport report = validate(truth, model, PointProfile::allStandard());
    ASSERT_EQ(report.issues.size(), 1u);
    EXPECT_EQ(report.issues[0].rule, "missing");
    EXPECT_EQ(report.issues[0].point, (FeaturePointId{11, 5}));
}

TEST(MakehumanTruth, LeftPointsLieOnThePlusXSideAndPairsAreMirrorImages)
{
    const FdpFile truth = readTruth();
    ASSERT_FALSE(truth.points.empty());
    // The midline: the mean x of the mirror pairs' midpoints (the head is symmetric about x = 0). Not of the midline
    // points: the teeth have no vertex on x = 0, so 9.8-9.11 sit on the left incisors' mesial edges.
    double midline = 0.0;
    int pairCount = 0;
    for (const FeaturePoint& p : truth.points)
        if (findFeaturePoint(p.id())->side == FaceSide::Left)
            if (const FeaturePoint* partner = truth.find(*findFeaturePoint(p.id())->partner)) {
                midline += 0.5 * (double(p.position.x) + partner->position.x);
                ++pairCount;
            }
    ASSERT_GT(pairCount, 0);
    midline /= pairCount;
    EXPECT_NEAR(midline, 0.0, 1e-4);

    for (const FeaturePoint& p : truth.points) {
        const FeaturePointInfo& info = *findFeaturePoint(p.id());
        const std::string id = formatFeaturePointId(p.id());
        switch (info.side) {
            case FaceSide::Left: EXPECT_GT(p.position.x, midline + 0.002) << id; break;
            case FaceSide::Right: EXPECT_LT(p.position.x, midline - 0.002) << id; break;
            case FaceSide::Midline: EXPECT_NEAR(p.position.x, midline, 0.002) << id; break;  // teeth: up to 1.8 mm
            case FaceSide::Unknown: ADD_FAILURE() << id << " is not a standard point"; break;
        }
        if (info.side != FaceSide::Left)
            continue;
        const FeaturePoint* partner = truth.find(*info.partner);
        ASSERT_NE(partner, nullptr) << id;
        EXPECT_NEAR(p.position.x, 2.0 * midline - partner->position.x, 1e-5) << id;
        EXPECT_NEAR(p.position.y, partner->position.y, 1e-5) << id;
        EXPECT_NEAR(p.position.z, partner->position.z, 1e-5) << id;
    }
}

}  // namespace
}  // namespace fdp
