#include "motion/stretch_relaxation.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>

namespace fdp::motion::detail {
namespace {

// A flat grid of unit squares (21 x 21 vertices unless told), two triangles each, named as skin.
struct Grid {
    int kSide = 21;
    std::vector<glm::vec3> positions;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    ModelGeometry model;

    explicit Grid(int side = 21) : kSide(side)
    {
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                positions.push_back({float(x), float(y), 0.0f});
        for (int y = 0; y + 1 < kSide; ++y)
            for (int x = 0; x + 1 < kSide; ++x) {
                const std::uint32_t a = std::uint32_t(y * kSide + x), b = a + 1, c = a + kSide, d = c + 1;
                triangles.push_back({a, b, d});
                triangles.push_back({a, d, c});
            }
        model.push_back({"Skin", positions, TriangleView::of(triangles)});
    }
    std::uint32_t at(int x, int y) const { return std::uint32_t(y * kSide + x); }

    float worstStretch(const SurfaceDisplacement& d) const
    {
        std::vector<glm::vec3> posed = positions;
        for (std::size_t i = 0; i < d.vertices.size(); ++i)
            posed[d.vertices[i]] += d.offsets[i];
        float worst = 0.0f;
        for (const auto& t : triangles) {
            auto longest = [&](const std::vector<glm::vec3>& p) {
                return std::max(
                    {glm::length(p[t[0]] - p[t[1]]), glm::length(p[t[1]] - p[t[2]]), glm::length(p[t[2]] - p[t[0]])});
            };
            worst = std::max(worst, longest(posed) / longest(positions));
        }
        return worst;
    }
};

// One vertex in the middle pulled 6 units up: its triangles stretch about 4x.
MorphTarget spike(std::uint32_t vertex)
{
    MorphTarget t{31, 200.0f, {}};
    t.surfaces.push_back({0, {vertex}, {{0.0f, 6.0f, 0.0f}}});
    return t;
}

TEST(StretchRelaxation, SpreadsASpikeUntilNoTriangleTearsAndLeavesFarSkinAlone)
{
    Grid grid;
    FdpFile noPoints;
    const FaceParts parts = describeFace(grid.model, noPoints);
    const OpeningMask mask(grid.model, noPoints);
    const RelaxationFace face = relaxationFace(parts, noPoints, mask);
    MorphTarget t = spike(grid.at(10, 10));
    ASSERT_GT(grid.worstStretch(t.surfaces[0]), 3.0f);
    EXPECT_GT(relaxStretch(t, face), 0);
    EXPECT_LE(grid.worstStretch(t.surfaces[0]), 2.9f + 1e-4f);
    for (std::size_t i = 0; i < t.surfaces[0].vertices.size(); ++i) {
        const glm::vec3 p = grid.positions[t.surfaces[0].vertices[i]];
        EXPECT_LT(glm::length(p - glm::vec3(10, 10, 0)), 8.0f) << "moved far skin at " << p.x << "," << p.y;
    }
}

TEST(StretchRelaxation, NeverChangesAFeaturePointsVertexAndLeavesMildMotionAsItIs)
{
    Grid grid;
    FdpFile points;
    FeaturePoint brow;
    brow.group = 4;
    brow.index = 1;
    brow.surface = 0;
    brow.vertex = int(grid.at(10, 10));
    brow.position = {10.0f, 10.0f, 0.0f};
    points.points.push_back(brow);
    const FaceParts parts = describeFace(grid.model, points);
    const OpeningMask mask(grid.model, points);
    const RelaxationFace face = relaxationFace(parts, points, mask);
    MorphTarget t = spike(grid.at(10, 10));
    relaxStretch(t, face);
    const auto& d = t.surfaces[0];
    const auto it = std::find(d.vertices.begin(), d.vertices.end(), grid.at(10, 10));
    ASSERT_NE(it, d.vertices.end());
    EXPECT_EQ(d.offsets[std::size_t(it - d.vertices.begin())], glm::vec3(0.0f, 6.0f, 0.0f));
    EXPECT_LE(grid.worstStretch(d), 2.9f + 1e-4f);

    MorphTarget mild{31, 200.0f, {}};
    mild.surfaces.push_back({0, {grid.at(3, 3)}, {{0.0f, 0.5f, 0.0f}}});
    EXPECT_EQ(relaxStretch(mild, face), 0);
    EXPECT_EQ(mild.surfaces[0].offsets[0], glm::vec3(0.0f, 0.5f, 0.0f));
}

// Two locked neighbours torn apart (a lip vertex in the wrong list and its neighbour): nothing relaxation may change
// mends their edge, so that tear is left for the motion check to show; the skin round them is relaxed, close by.
TEST(StretchRelaxation, LeavesATearBetweenTwoLockedVerticesAndStaysLocal)
{
    Grid grid(41);
    FdpFile points;
    for (int i = 0; i < 2; ++i) {
        FeaturePoint p;
        p.group = 8;
        p.index = 1 + i;
        p.surface = 0;
        p.vertex = int(grid.at(20, 20 + i));
        p.position = {20.0f, 20.0f + float(i), 0.0f};
        points.points.push_back(p);
    }
    const FaceParts parts = describeFace(grid.model, points);
    const OpeningMask mask(grid.model, points);
    const RelaxationFace face = relaxationFace(parts, points, mask);
    MorphTarget t{3, 1024.0f, {}};
    t.surfaces.push_back({0, {grid.at(20, 20), grid.at(20, 21)}, {{0.0f, -3.0f, 0.0f}, {0.0f, 3.0f, 0.0f}}});
    relaxStretch(t, face);
    const auto& d = t.surfaces[0];
    for (std::size_t i = 0; i < d.vertices.size(); ++i) {
        const glm::vec3 p = grid.positions[d.vertices[i]];
        if (d.vertices[i] == grid.at(20, 20)) {
            EXPECT_EQ(d.offsets[i], glm::vec3(0.0f, -3.0f, 0.0f));
        }
        if (d.vertices[i] == grid.at(20, 21)) {
            EXPECT_EQ(d.offsets[i], glm::vec3(0.0f, 3.0f, 0.0f));
        }
        // at most kMaxRings (10) rings round the torn triangles, a ring up to a diagonal (sqrt 2) wide
        EXPECT_LT(glm::length(p - glm::vec3(20, 20.5f, 0)), 17.0f) << "moved far skin at " << p.x << "," << p.y;
    }
    EXPECT_GT(grid.worstStretch(d), 3.0f);  // the locked edge still tears: the check will say so
}

// A tear the relaxation cannot mend (a triangle inside a lip: every corner locked) is left, and the skin round it
// is not smoothed for nothing: the realistic head's open_jaw had two such lip triangles at 2.93x, and the region
// round them grew over 3000 vertices of the jaw's motion.
TEST(StretchRelaxation, LeavesTheSkinAloneRoundATearOnlyLockedVerticesMake)
{
    Grid grid;
    FdpFile noPoints;
    const FaceParts parts = describeFace(grid.model, noPoints);
    const OpeningMask mask(grid.model, noPoints);
    RelaxationFace face = relaxationFace(parts, noPoints, mask);
    const std::uint32_t centre = grid.at(10, 10);
    face.locked[0][centre] = 1;
    for (const auto& t : grid.triangles)
        if (std::find(t.begin(), t.end(), centre) != t.end())
            for (std::uint32_t v : t)
                face.locked[0][v] = 1;
    // A gentle bend of the whole grid, which smoothing would change, and the locked centre pulled 6 units up.
    MorphTarget t{3, 512.0f, {}};
    SurfaceDisplacement d{0, {}, {}};
    for (std::uint32_t v = 0; v < grid.positions.size(); ++v) {
        d.vertices.push_back(v);
        d.offsets.push_back({0.0f, 0.0f, 0.02f * grid.positions[v].x * grid.positions[v].x});
    }
    d.offsets[centre].y = 6.0f;
    t.surfaces.push_back(d);
    ASSERT_GT(grid.worstStretch(t.surfaces[0]), 3.0f);
    EXPECT_EQ(relaxStretch(t, face), 0);
    EXPECT_TRUE(t.surfaces[0].offsets == d.offsets);
}

}  // namespace
}  // namespace fdp::motion::detail
