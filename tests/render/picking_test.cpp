// Tests of pickVertex: a table of hand-made cases (one row each), then differential tests against a brute-force
// reference on large random clouds (which also run the two-thread path), and the sampler's call budget.

#include "render/camera.h"
#include "render/picking.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

namespace fdp::render {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// The table. The camera is the default one: target at the origin, eye at (0, 0, 3), looking along -z, +y up, so
// a vertex at view depth D has z = 3 - D. Vertices are given by their screen offset from the cursor and their
// view depth, and placed by plain trigonometry (not by the camera under test).

enum class Sampler {
    None,
    Background,      // depth 1 everywhere: nothing occludes
    WallLeft,        // a wall at view depth `wall` over the pixels left of the cursor's, background elsewhere
    WallEverywhere,  // the wall over every pixel
};

struct Vertex {
    int surface;
    float dx, dy;  // device pixels from the cursor
    float depth;   // view depth, model units (negative: behind the eye)
};

struct PickCase {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<int> unpickable = {};  // surfaces that offer no vertices (hidden, or isolated away)
    Projection projection = Projection::Perspective;
    Viewport viewport{200, 200, 1.0f};
    glm::vec2 cursor{-1.0f, -1.0f};  // negative: the viewport's centre
    float radius = 8.0f;
    bool occlusion = true;
    Sampler sampler = Sampler::None;
    float wall = 0.0f;
    // Offsets are pixels at the target's depth (fixed world x, y) instead of on the screen: shows the
    // difference between the projections.
    bool planeOffsets = false;
    // Expected.
    int surface = -1;
    int vertex = -1;
    bool occluded = false;
};

std::ostream& operator<<(std::ostream& os, const PickCase& row) { return os << row.name; }

const std::vector<PickCase>& pickCases()
{
    static const std::vector<PickCase> rows = {
        {.name = "NearestToTheViewerWins",
         .vertices = {{0, 1, 0, 3.5f}, {0, -2, 1, 2.5f}, {0, 0, 0, 3.0f}, {0, 10, 0, 2.2f}},
         .surface = 0,
         .vertex = 1},
        {.name = "NearestAcrossSurfaces",
         .vertices = {{0, 1, 1, 3.0f}, {1, -3, 2, 2.9f}, {2, 4, -4, 3.9f}},
         .surface = 1,
         .vertex = 0},
        {.name = "OutsideTheRadiusIgnored",
         .vertices = {{0, 8.5f, 0, 2.5f}, {0, 6.0f, 5.9f, 2.4f}, {0, 5.6f, 5.6f, 3.5f}},
         .surface = 0,
         .vertex = 2},
        {.name = "OnlyOutsideTheRadius", .vertices = {{0, 8.5f, 0, 2.5f}, {0, -7, 7, 3.0f}}},
        {.name = "BehindTheCameraIgnored",
         .vertices = {{0, 0, 0, -1.0f}, {0, 0.5f, 0, 3.8f}},
         .surface = 0,
         .vertex = 1},
        {.name = "OnlyBehindTheCamera", .vertices = {{0, 0, 0, -1.0f}, {0, 2, 1, -0.5f}}},
        {.name = "BeyondTheFarPlaneIgnored", .vertices = {{0, 0, 0, 1e4f}, {0, 1, 0, 3.5f}}, .surface = 0, .vertex = 1},
        {.name = "OffScreenIgnored",
         .vertices = {{0, -5, 0, 2.5f}, {0, 6, 0, 3.5f}},
         .cursor = {3.0f, 100.0f},
         .surface = 0,
         .vertex = 1},
        {.name = "OnlyOffScreen", .vertices = {{0, 0, 6, 2.5f}}, .cursor = {100.0f, 197.0f}},
        {.name = "CursorOutsideTheViewport", .vertices = {{0, -8, 0, 3.0f}}, .cursor = {210.0f, 100.0f}},
        {.name = "UnpickableSurfaceIgnored",
         .vertices = {{0, 0, 0, 2.2f}, {1, 1, 1, 3.5f}, {2, 0, 1, 2.1f}},
         .unpickable = {0, 2},
         .surface = 1,
         .vertex = 0},
        {.name = "OccludedSkippedWithOcclusion",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .sampler = Sampler::WallLeft,
         .wall = 2.3f,
         .surface = 0,
         .vertex = 1},
        {.name = "OccludedPickedWithoutOcclusion",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .occlusion = false,
         .sampler = Sampler::WallLeft,
         .wall = 2.3f,
         .surface = 0,
         .vertex = 0,
         .occluded = true},
        {.name = "VisibleWithoutOcclusionIsNotOccluded",
         .vertices = {{0, 2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .occlusion = false,
         .sampler = Sampler::WallLeft,
         .wall = 2.3f,
         .surface = 0,
         .vertex = 0,
         .occluded = false},
        {.name = "OnTheRenderedSurfaceIsVisible",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .sampler = Sampler::WallLeft,
         .wall = 2.6f,
         .surface = 0,
         .vertex = 0},
        {.name = "NoSamplerNoOcclusionTest",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .surface = 0,
         .vertex = 0},
        {.name = "BackgroundOccludesNothing",
         .vertices = {{0, -2, 0, 3.9f}, {0, 3, 0, 2.2f}},
         .sampler = Sampler::Background,
         .surface = 0,
         .vertex = 1},
        {.name = "AllOccluded",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}, {1, 0, 0, 2.5f}},
         .sampler = Sampler::WallEverywhere,
         .wall = 2.2f},
        {.name = "DepthTieGoesToTheNearestToTheCursor",
         .vertices = {{0, 5, 0, 3.0f}, {0, 0, -2, 3.0f}, {0, -3, 3, 3.0f}},
         .surface = 0,
         .vertex = 1},
        {.name = "FullTieGoesToTheLowerSurfaceThenVertex",
         .vertices = {{1, 2, 1, 3.0f}, {0, 6, 0, 3.0f}, {0, 2, 1, 3.0f}, {0, 2, 1, 3.0f}},
         .surface = 0,
         .vertex = 1},
        {.name = "EmptyScene", .vertices = {}},
        {.name = "OnlyEmptySurfaces", .vertices = {{2, 0, 0, 3.0f}}, .unpickable = {2}},
        {.name = "RadiusInDevicePixelsAtRatio2",
         .vertices = {{0, 12, 0, 2.5f}, {0, 7, 0, 3.5f}},
         .viewport = {400, 400, 2.0f},
         .surface = 0,
         .vertex = 1},
        {.name = "RadiusZeroNeedsAnExactHit", .vertices = {{0, 1, 0, 2.5f}}, .radius = 0.0f},
        {.name = "OrthographicNearestWins",
         .vertices = {{0, 3, 0, 3.5f}, {0, 1, 0, 2.5f}, {0, 0, 0, 3.9f}},
         .projection = Projection::Orthographic,
         .surface = 0,
         .vertex = 1},
        {.name = "OrthographicHasNoForeshortening",
         .vertices = {{0, 10, 0, 3.9f}},
         .projection = Projection::Orthographic,
         .planeOffsets = true},
        {.name = "PerspectiveForeshortensTheSamePoint",
         .vertices = {{0, 10, 0, 3.9f}},
         .planeOffsets = true,
         .surface = 0,
         .vertex = 0},
        {.name = "OrthographicOcclusion",
         .vertices = {{0, -2, 0, 2.6f}, {0, 3, 0, 3.2f}},
         .projection = Projection::Orthographic,
         .sampler = Sampler::WallLeft,
         .wall = 2.3f,
         .surface = 0,
         .vertex = 1},
    };
    return rows;
}

// Window depth of view depth D, from the OpenGL projection formulas and the camera's clip planes.
float windowDepth(const Camera& c, float d)
{
    const double n = c.nearPlane(), f = c.farPlane();
    if (c.projection() == Projection::Orthographic)
        return float((d - n) / (f - n));
    return float(f * (d - n) / ((f - n) * d));
}

class PickTable : public ::testing::TestWithParam<PickCase> {};

INSTANTIATE_TEST_SUITE_P(Cases, PickTable, ::testing::ValuesIn(pickCases()),
                         [](const auto& info) { return info.param.name; });

TEST_P(PickTable, PicksTheExpectedVertex)
{
    const PickCase& row = GetParam();
    Camera camera;
    camera.setProjection(row.projection);
    const Viewport& vp = row.viewport;
    const glm::vec2 cursor = row.cursor.x < 0.0f ? glm::vec2(vp.width / 2.0f, vp.height / 2.0f) : row.cursor;
    const float tanHalf = std::tan(0.5f * camera.fieldOfViewY());

    int surfaceCount = 0;
    for (const Vertex& v : row.vertices)
        surfaceCount = std::max(surfaceCount, v.surface + 1);
    std::vector<std::vector<glm::vec3>> positions(static_cast<std::size_t>(surfaceCount));
    for (const Vertex& v : row.vertices) {
        const float scaleDepth = row.projection == Projection::Orthographic || row.planeOffsets ? 3.0f : v.depth;
        const float pixelSize = 2.0f * scaleDepth * tanHalf / float(vp.height);
        const glm::vec2 pixel = cursor + glm::vec2(v.dx, v.dy);
        positions[std::size_t(v.surface)].push_back(glm::vec3(
            (pixel.x - vp.width / 2.0f) * pixelSize, -(pixel.y - vp.height / 2.0f) * pixelSize, 3.0f - v.depth));
    }
    std::vector<PickSurface> surfaces;
    for (int s = 0; s < surfaceCount; ++s) {
        const bool unpickable = std::count(row.unpickable.begin(), row.unpickable.end(), s) > 0;
        surfaces.push_back({positions[std::size_t(s)], !unpickable});
    }

    const float wall = windowDepth(camera, row.wall);
    const int cursorPixel = int(std::floor(cursor.x));
    int calls = 0;
    const DepthSampler sampler = [&](int x, int y) {
        ++calls;
        EXPECT_GE(x, 0);
        EXPECT_LT(x, vp.width);
        EXPECT_GE(y, 0);
        EXPECT_LT(y, vp.height);
        switch (row.sampler) {
            case Sampler::WallLeft: return x < cursorPixel ? wall : 1.0f;
            case Sampler::WallEverywhere: return wall;
            default: return 1.0f;
        }
    };
    PickQuery query;
    query.cursor = cursor;
    query.radius = row.radius;
    query.occlusion = row.occlusion;

    const PickResult r = pickVertex(camera, vp, surfaces, query, row.sampler == Sampler::None ? nullptr : &sampler);
    EXPECT_EQ(r.surface, row.surface);
    EXPECT_EQ(r.vertex, row.vertex);
    EXPECT_EQ(r.occluded, row.occluded);
    EXPECT_EQ(bool(r), row.surface >= 0);
    // One read for a visible candidate, at most nine for a hidden one, and the table has at most three.
    EXPECT_LE(calls, 27) << "a pick reads only a few depth samples";
    if (!r)
        return;
    const glm::vec3 p = positions[std::size_t(r.surface)][std::size_t(r.vertex)];
    EXPECT_NEAR(r.viewDistance, glm::length(p - camera.eye()), 1e-5f);
    const glm::vec3 s = camera.worldToScreen(p, vp);
    EXPECT_NEAR(r.depth, s.z, 1e-6f);
    EXPECT_NEAR(r.screenDistance, glm::length(glm::vec2(s) - cursor), 1e-3f);
    EXPECT_LE(r.screenDistance, row.radius + 1e-4f);
}

// ---------------------------------------------------------------------------------------------------------------
// Differential tests: a straightforward reference built on Camera::worldToScreen.

struct Cloud {
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<PickSurface> surfaces;
};

// Clumps of points around the scene (so radii catch many at once), spread over three surfaces of which the
// middle one is not pickable, plus exact duplicates across surfaces (seams).
Cloud makeCloud(std::size_t n, unsigned seed)
{
    Cloud cloud;
    cloud.positions.resize(3);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::normal_distribution<float> g(0.0f, 0.02f);
    std::vector<glm::vec3> centres;
    for (int i = 0; i < 64; ++i)
        centres.emplace_back(u(rng), u(rng), u(rng));
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 c = centres[i % centres.size()];
        const glm::vec3 p = c + glm::vec3(g(rng), g(rng), g(rng));
        cloud.positions[i % 3].push_back(p);
        if (i % 97 == 0)
            cloud.positions[(i + 2) % 3].push_back(p);
    }
    for (std::size_t s = 0; s < 3; ++s)
        cloud.surfaces.push_back({cloud.positions[s], s != 1});
    return cloud;
}

struct Reference {
    int surface = -1, vertex = -1;
    float depth = 0.0f;
};

// Every vertex through Camera::worldToScreen, once per camera; the reference then filters and sorts.
struct Projected {
    std::vector<std::vector<glm::vec3>> screen;
    std::vector<std::vector<char>> visible;
};

Projected project(const Camera& camera, const Viewport& vp, const Cloud& cloud)
{
    Projected out;
    for (const auto& ps : cloud.positions) {
        out.screen.emplace_back();
        out.visible.emplace_back();
        for (const glm::vec3& p : ps) {
            bool visible = false;
            out.screen.back().push_back(camera.worldToScreen(p, vp, &visible));
            out.visible.back().push_back(visible);
        }
    }
    return out;
}

Reference referencePick(const Projected& projected, const Viewport& vp, const Cloud& cloud, const PickQuery& q,
                        const DepthSampler* sampler)
{
    using Key = std::tuple<float, float, int, int>;
    std::vector<Key> candidates;
    for (std::size_t s = 0; s < cloud.surfaces.size(); ++s) {
        if (!cloud.surfaces[s].pickable)
            continue;
        for (std::size_t i = 0; i < projected.screen[s].size(); ++i) {
            const glm::vec3 w = projected.screen[s][i];
            if (!projected.visible[s][i] || w.x < 0 || w.y < 0 || w.x > float(vp.width) || w.y > float(vp.height)) {
                continue;
            }
            const glm::vec2 d = glm::vec2(w) - q.cursor;
            const float d2 = d.x * d.x + d.y * d.y;
            if (d2 > q.radius * q.radius)
                continue;
            candidates.emplace_back(w.z, d2, int(s), int(i));
        }
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [depth, d2, s, i] : candidates) {
        if (sampler && q.occlusion) {
            const glm::vec3 w = projected.screen[std::size_t(s)][std::size_t(i)];
            // Visible when the vertex is not behind the depth at its pixel or at one of the 8 around it.
            bool visible = false;
            for (int dy = -1; dy <= 1 && !visible; ++dy)
                for (int dx = -1; dx <= 1 && !visible; ++dx) {
                    const int x = std::clamp(int(std::floor(w.x)) + dx, 0, vp.width - 1);
                    const int y = std::clamp(int(std::floor(w.y)) + dy, 0, vp.height - 1);
                    visible = depth <= (*sampler)(x, y) + q.depthTolerance;
                }
            if (!visible)
                continue;
        }
        return {s, i, depth};
    }
    return {};
}

void expectSamePick(const PickResult& got, const Reference& want, const std::string& what)
{
    if (got.surface == want.surface && got.vertex == want.vertex)
        return;
    // Only a tie within rounding may come out differently.
    ASSERT_TRUE(got && want.surface >= 0)
        << what << ": got " << got.surface << "/" << got.vertex << ", want " << want.surface << "/" << want.vertex;
    EXPECT_NEAR(got.depth, want.depth, 1e-6f) << what;
}

class PickDifferential : public ::testing::TestWithParam<std::tuple<Projection, std::size_t>> {};

INSTANTIATE_TEST_SUITE_P(Clouds, PickDifferential,
                         ::testing::Combine(::testing::Values(Projection::Perspective, Projection::Orthographic),
                                            ::testing::Values(std::size_t(3000), std::size_t(600000))),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param) == Projection::Perspective ? "Perspective"
                                                                                                   : "Orthographic") +
                                    "_" + std::to_string(std::get<1>(info.param));
                         });

TEST_P(PickDifferential, MatchesTheBruteForceReference)
{
    const auto [projection, n] = GetParam();
    const Cloud cloud = makeCloud(n, unsigned(n));
    const Viewport vp{640, 480, 1.0f};
    Camera camera;
    camera.setProjection(projection);
    camera.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    camera.orbit({320.0f, 240.0f}, {350.0f, 220.0f}, vp);
    // Clumps of depth: some pixels show a surface in front of many candidates, others nothing.
    // Only ever called on this thread, even when the scan is split.
    const std::thread::id caller = std::this_thread::get_id();
    const DepthSampler sampler = [caller](int x, int y) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        return ((x / 3 + y / 5) % 4 == 0) ? 0.2f : 1.0f;
    };

    const Projected projected = project(camera, vp, cloud);

    std::mt19937 rng(99);
    std::uniform_real_distribution<float> ux(-20.0f, 660.0f), uy(-20.0f, 500.0f), ur(0.0f, 30.0f);
    const int picks = n > 100000 ? 20 : 60;
    int hits = 0;
    for (int k = 0; k < picks; ++k) {
        PickQuery q;
        // Half of the cursors sit on a vertex, so that most picks find something.
        const auto& ps = cloud.positions[0];
        q.cursor = k % 2 ? glm::vec2(ux(rng), uy(rng))
                         : glm::vec2(camera.worldToScreen(ps[std::size_t(k) * 7919 % ps.size()], vp));
        q.radius = k % 5 == 0 ? 2.0f : ur(rng);
        for (const bool occlusion : {true, false}) {
            q.occlusion = occlusion;
            for (const DepthSampler* s : {static_cast<const DepthSampler*>(nullptr), &sampler}) {
                const PickResult got = pickVertex(camera, vp, cloud.surfaces, q, s);
                const Reference want = referencePick(projected, vp, cloud, q, s);
                expectSamePick(got, want,
                               "pick " + std::to_string(k) + (occlusion ? " occlusion" : "") + (s ? " sampler" : ""));
                hits += got ? 1 : 0;
            }
        }
    }
    EXPECT_GT(hits, picks);
}

TEST(Pick, ConcurrentPicksAgree)
{
    // Several threads picking at once share the one helper thread or scan alone; all get the same answers.
    const Cloud cloud = makeCloud(400000, 11);
    const Viewport vp{640, 480, 1.0f};
    Camera camera;
    camera.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    std::vector<PickQuery> queries(6);
    for (std::size_t k = 0; k < queries.size(); ++k) {
        queries[k].cursor = glm::vec2(camera.worldToScreen(cloud.positions[0][k * 1000], vp));
        queries[k].radius = 6.0f;
    }
    std::vector<PickResult> expected;
    for (const PickQuery& q : queries)
        expected.push_back(pickVertex(camera, vp, cloud.surfaces, q));
    std::vector<std::thread> threads;
    std::vector<int> mismatches(4, 0);
    for (std::size_t t = 0; t < mismatches.size(); ++t) {
        threads.emplace_back([&, t] {
            for (int round = 0; round < 3; ++round) {
                for (std::size_t k = 0; k < queries.size(); ++k) {
                    const PickResult r = pickVertex(camera, vp, cloud.surfaces, queries[k]);
                    if (r.surface != expected[k].surface || r.vertex != expected[k].vertex)
                        ++mismatches[t];
                }
            }
        });
    }
    for (std::thread& t : threads)
        t.join();
    for (const int m : mismatches)
        EXPECT_EQ(m, 0);
    for (const PickResult& r : expected)
        EXPECT_TRUE(r);
}

TEST(Pick, ReadsEachDepthPixelAtMostOnceAndRescansPastManyHiddenCandidates)
{
    // A thousand candidates left of the cursor, all behind a wall, and one visible vertex farther away on the
    // right: the pick must go past more candidates than it keeps at once, and sample each pixel only once.
    Camera camera;
    const Viewport vp{200, 200, 1.0f};
    const float pixelSize = camera.pixelSizeAtTarget(vp);
    std::vector<glm::vec3> points;
    std::mt19937 rng(5);
    // Hidden points stay more than a pixel inside the wall: within a pixel of its edge they count as showing.
    std::uniform_real_distribution<float> ux(-7.0f, -1.5f), uy(-5.0f, 5.0f), uz(0.0f, 0.5f);
    for (int i = 0; i < 1000; ++i)
        points.emplace_back(ux(rng) * pixelSize, uy(rng) * pixelSize, uz(rng));
    points.emplace_back(3.0f * pixelSize, 0.0f, -0.8f);
    const PickSurface surface{points, true};

    std::set<std::pair<int, int>> seen;
    int calls = 0;
    const float wall = camera.worldToScreen(glm::vec3(0.0f, 0.0f, 1.0f), vp).z;
    const DepthSampler sampler = [&](int x, int y) {
        ++calls;
        EXPECT_TRUE(seen.insert({x, y}).second) << "pixel " << x << "," << y << " read twice";
        return x < 100 ? wall : 1.0f;
    };
    PickQuery q;
    q.cursor = {100.0f, 100.0f};
    const PickResult r = pickVertex(camera, vp, {&surface, 1}, q, &sampler);
    EXPECT_EQ(r.vertex, 1000);
    EXPECT_FALSE(r.occluded);
    EXPECT_LE(calls, 17 * 17 + 1);
}

TEST(Pick, SamplesTheVertexPixelClampedToTheViewport)
{
    Camera camera;
    const Viewport vp{100, 80, 1.0f};
    // A vertex projecting exactly onto the bottom-right corner (100, 80) is inside the viewport; its pixel is
    // clamped to (99, 79). Nudge the position by ulps until it lands there exactly.
    const float pixelSize = camera.pixelSizeAtTarget(vp);
    glm::vec3 corner(50.0f * pixelSize, -40.0f * pixelSize, 0.0f);
    for (int axis = 0; axis < 2; ++axis) {
        const float want = axis == 0 ? 100.0f : 80.0f;
        for (int i = 0; i < 10000 && camera.worldToScreen(corner, vp)[axis] != want; ++i) {
            const bool tooFar = camera.worldToScreen(corner, vp)[axis] > want;
            const bool decrease = axis == 0 ? tooFar : !tooFar;  // screen y runs against world y
            corner[axis] = std::nextafter(corner[axis], decrease ? -1.0f : 1.0f);
        }
    }
    ASSERT_EQ(glm::vec2(camera.worldToScreen(corner, vp)), glm::vec2(100.0f, 80.0f));
    const std::vector<glm::vec3> points{corner};
    const PickSurface surface{points, true};
    std::vector<std::pair<int, int>> reads;
    const DepthSampler sampler = [&](int x, int y) {
        reads.emplace_back(x, y);
        return 1.0f;
    };
    PickQuery q;
    q.cursor = {98.0f, 78.0f};
    const PickResult r = pickVertex(camera, vp, {&surface, 1}, q, &sampler);
    ASSERT_TRUE(r);
    ASSERT_EQ(reads.size(), 1u);
    EXPECT_EQ(reads[0], std::make_pair(99, 79));
}

TEST(Pick, EmptySamplerMeansNoOcclusionTest)
{
    Camera camera;
    const Viewport vp{100, 100, 1.0f};
    const std::vector<glm::vec3> points{glm::vec3(0.0f)};
    const PickSurface surface{points, true};
    const DepthSampler empty;
    PickQuery q;
    q.cursor = {50.0f, 50.0f};
    const PickResult r = pickVertex(camera, vp, {&surface, 1}, q, &empty);
    EXPECT_TRUE(r);
    EXPECT_FALSE(r.occluded);
}

TEST(Pick, DegenerateViewportPicksNothing)
{
    Camera camera;
    const std::vector<glm::vec3> points{glm::vec3(0.0f)};
    const PickSurface surface{points, true};
    PickQuery q;
    EXPECT_FALSE(pickVertex(camera, Viewport{0, 0, 1.0f}, {&surface, 1}, q));
    q.radius = NAN;
    EXPECT_FALSE(pickVertex(camera, Viewport{100, 100, 1.0f}, {&surface, 1}, q));
}

}  // namespace
}  // namespace fdp::render

namespace fdp::render {
namespace {

// A vertex on a silhouette: its own pixel holds a nearer part of its surface (the buffer is nearer than the
// vertex by more than the tolerance), but the pixel next to it shows the background. It must stay pickable;
// the same vertex with the surface all around it must not.
TEST(Pick, SilhouetteVertexIsPickableButAVertexInsideACoverIsNot)
{
    Camera camera;
    camera.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
    const Viewport vp{200, 200, 1.0f};
    const std::vector<glm::vec3> points{glm::vec3(0.0f)};
    const PickSurface surface{points, true};
    const glm::vec3 at = camera.worldToScreen(points[0], vp);
    const int px = int(std::floor(at.x));
    const float nearer = at.z - 0.01f;
    PickQuery q;
    q.cursor = {at.x, at.y};
    const DepthSampler silhouette = [&](int x, int) { return x <= px ? nearer : 1.0f; };
    EXPECT_EQ(pickVertex(camera, vp, {&surface, 1}, q, &silhouette).vertex, 0);
    const DepthSampler covered = [&](int, int) { return nearer; };
    EXPECT_EQ(pickVertex(camera, vp, {&surface, 1}, q, &covered).vertex, -1);
}

}  // namespace
}  // namespace fdp::render
