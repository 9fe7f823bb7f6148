// Re-matching a .fdp against a re-modelled face (thesis chapter 6.1), one table row per situation.

#include "fdp/rematch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fdp {
namespace {

using O = MatchOutcome;

struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
};
using Meshes = std::vector<Mesh>;

ModelGeometry view(const Meshes& meshes)
{
    ModelGeometry model;
    for (const Mesh& m : meshes)
        model.push_back({m.name, m.positions});
    return model;
}

// n distinct vertices on a zigzag, about n units wide and 4 high.
Mesh zigzag(std::string name, int n, float z = 0.0f)
{
    Mesh m{std::move(name), {}};
    for (int i = 0; i < n; ++i)
        m.positions.push_back({float(i), float((i * 7) % 5), z});
    return m;
}

Mesh withFront(Mesh m, int added)
{
    for (int j = 0; j < added; ++j)
        m.positions.insert(m.positions.begin(), glm::vec3(100.0f + float(j), 100.0f, 0.0f));
    return m;
}

Mesh withBack(Mesh m, int added)
{
    for (int j = 0; j < added; ++j)
        m.positions.push_back(glm::vec3(-50.0f - float(j), 0.0f, 0.0f));
    return m;
}

Mesh moved(Mesh m, int vertex, glm::vec3 by)
{
    m.positions[std::size_t(vertex)] += by;
    return m;
}

// An item of the file: a point ("8.3"), an upper lip vertex ("UL") or a lower one ("LL"), on `surface.vertex`
// of the model before re-modelling, at that vertex's position.
struct Place {
    const char* item;
    int surface, vertex;
};

FdpFile fileOn(const Meshes& before, const std::vector<Place>& places, bool records)
{
    FdpFile file;
    for (const Place& p : places) {
        const glm::vec3 v = before[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        const Position position{v.x, v.y, v.z};
        const std::string item = p.item;
        if (item == "UL" || item == "LL") {
            (item == "UL" ? file.upperLip : file.lowerLip).push_back({position, p.surface, p.vertex, true});
        } else {
            const FeaturePointId id = *parseFeaturePointId(item);
            file.points.push_back({id.group, id.index, position, p.surface, p.vertex});
        }
    }
    if (records)
        file.surfaces = surfaceRecords(view(before));
    return file;
}

struct Expect {
    const char* item;  // "8.3", or "UL0" / "LL1" for a lip vertex by list position
    O outcome;
    int surface = -1, vertex = -1;
};

struct Case {
    const char* name;
    Meshes before, after;
    std::vector<Place> places;
    bool records;
    std::vector<Expect> expect;
};

void check(const Case& c)
{
    SCOPED_TRACE(c.name);
    const FdpFile file = fileOn(c.before, c.places, c.records);
    const ModelGeometry model = view(c.after);
    const RematchResult r = rematch(file, model);
    for (const Expect& e : c.expect) {
        SCOPED_TRACE(e.item);
        const std::string item = e.item;
        O outcome{};
        int surface = -2, vertex = -2;
        if (item.rfind("UL", 0) == 0 || item.rfind("LL", 0) == 0) {
            const bool upper = item[0] == 'U';
            const int index = std::stoi(item.substr(2));
            bool found = false;
            for (const LipMatch& m : r.report.lips)
                if (m.upper == upper && m.listIndex == index) {
                    outcome = m.outcome, surface = m.newSurface, vertex = m.newVertex, found = true;
                }
            ASSERT_TRUE(found);
        } else {
            const FeaturePointId id = *parseFeaturePointId(item);
            bool found = false;
            for (const PointMatch& m : r.report.points)
                if (m.id == id) {
                    outcome = m.outcome, surface = m.newSurface, vertex = m.newVertex, found = true;
                }
            ASSERT_TRUE(found);
            const FeaturePoint* p = r.file.find(id);
            ASSERT_NE(p, nullptr);
            EXPECT_EQ(p->surface, surface);
            EXPECT_EQ(p->vertex, vertex);
            if (e.outcome == O::Kept) {  // nothing changed, not even within the tolerance
                EXPECT_EQ(p->position, file.find(id)->position);
            } else if (surface >= 0) {  // the file now holds the vertex's own position
                const glm::vec3 v = model[std::size_t(surface)].positions[std::size_t(vertex)];
                EXPECT_EQ(p->position, (Position{v.x, v.y, v.z}));
            } else {  // flagged: position-only, at the old position
                EXPECT_EQ(p->position, file.find(id)->position);
            }
        }
        EXPECT_EQ(outcomeName(outcome), outcomeName(e.outcome));
        EXPECT_EQ(surface, e.surface);
        EXPECT_EQ(vertex, e.vertex);
    }
    EXPECT_EQ(r.file.surfaces, surfaceRecords(model));  // the result belongs to the current model
}

const Mesh kSkin = zigzag("Skin", 20);
const Mesh kEye = zigzag("LeftEye", 6, 10.0f);

TEST(Rematch, ThesisCase1VerticesAddedBeforeAPoint)
{
    for (bool records : {true, false})
        check({"added before",
               {kSkin},
               {withFront(kSkin, 3)},
               {{"2.1", 0, 5}, {"8.3", 0, 10}},
               records,
               {{"2.1", O::Reindexed, 0, 8}, {"8.3", O::Reindexed, 0, 13}}});
}

TEST(Rematch, ThesisCase2VertexMovedCountUnchanged)
{
    // Without records the heuristic trusts the index: 2.1 on the same surface was kept, and the move is small.
    for (bool records : {true, false})
        check({"small move",
               {kSkin},
               {moved(kSkin, 10, {0.4f, 0.0f, 0.0f})},
               {{"2.1", 0, 5}, {"8.3", 0, 10}},
               records,
               {{"2.1", O::Kept, 0, 5}, {"8.3", O::PositionUpdated, 0, 10}}});
    // A large move: the records prove the layout held; without them it is not trusted.
    check({"large move, records",
           {kSkin},
           {moved(kSkin, 10, {0.0f, 0.0f, 5.0f})},
           {{"2.1", 0, 5}, {"8.3", 0, 10}},
           true,
           {{"8.3", O::PositionUpdated, 0, 10}}});
    check({"large move, no records",
           {kSkin},
           {moved(kSkin, 10, {0.0f, 0.0f, 5.0f})},
           {{"2.1", 0, 5}, {"8.3", 0, 10}},
           false,
           {{"8.3", O::NeedsRepositioning}}});
    // Without records a lone point has no witness that the surface's numbering held.
    check({"lone point, no records",
           {kSkin},
           {moved(kSkin, 10, {0.4f, 0.0f, 0.0f})},
           {{"8.3", 0, 10}},
           false,
           {{"8.3", O::NeedsRepositioning}}});
}

TEST(Rematch, ThesisCase3VerticesAddedAndAPointMoved)
{
    for (bool records : {true, false})
        check({"added and moved",
               {kSkin},
               {withFront(moved(kSkin, 10, {0.4f, 0.0f, 0.0f}), 3)},
               {{"2.1", 0, 5}, {"8.3", 0, 10}, {"8.4", 0, 12}},
               records,
               {{"2.1", O::Reindexed, 0, 8}, {"8.3", O::NeedsRepositioning}, {"8.4", O::Reindexed, 0, 15}}});
    // Vertices appended at the end keep the indices: the records say the count changed, so the moved point is
    // flagged; without records the kept neighbours vouch for it.
    check({"appended, records",
           {kSkin},
           {withBack(moved(kSkin, 10, {0.4f, 0.0f, 0.0f}), 2)},
           {{"2.1", 0, 5}, {"8.3", 0, 10}},
           true,
           {{"2.1", O::Kept, 0, 5}, {"8.3", O::NeedsRepositioning}}});
    check({"appended, no records",
           {kSkin},
           {withBack(moved(kSkin, 10, {0.4f, 0.0f, 0.0f}), 2)},
           {{"2.1", 0, 5}, {"8.3", 0, 10}},
           false,
           {{"2.1", O::Kept, 0, 5}, {"8.3", O::PositionUpdated, 0, 10}}});
}

TEST(Rematch, SurfacesReordered)
{
    check({"swapped",
           {kSkin, kEye},
           {kEye, kSkin},
           {{"2.1", 0, 5}, {"3.5", 1, 2}},
           true,
           {{"2.1", O::Reindexed, 1, 5}, {"3.5", O::Reindexed, 0, 2}}});
    // The pupil moved as well: surface 1 is now the skin (another name and count), so it cannot be updated.
    check({"swapped and moved",
           {kSkin, kEye},
           {moved(kEye, 2, {0.1f, 0.0f, 0.0f}), kSkin},
           {{"2.1", 0, 5}, {"3.5", 1, 2}},
           true,
           {{"3.5", O::NeedsRepositioning}}});
}

TEST(Rematch, CoincidentDuplicatesPreferTheRecordedSurfaceAndTheIndexShift)
{
    Mesh seam = kSkin;
    seam.positions[6] = seam.positions[5];  // an exporter's duplicated seam vertex
    // 2.1 moves unambiguously by +2; the duplicates 5 and 6 follow the same shift, each to its own twin.
    check({"seam",
           {seam},
           {withFront(seam, 2)},
           {{"2.1", 0, 0}, {"8.3", 0, 5}, {"UL", 0, 5}, {"LL", 0, 6}, {"LL", 0, 5}},
           false,
           {{"2.1", O::Reindexed, 0, 2},
            {"8.3", O::Reindexed, 0, 7},
            {"UL0", O::Reindexed, 0, 7},
            {"LL0", O::Reindexed, 0, 8},
            {"LL1", O::Reindexed, 0, 7}}});
    // Another surface now holds a vertex at the same place, listed first: the point stays on "Skin".
    Mesh patch{"Patch", {kSkin.positions[4], glm::vec3(50.0f)}};
    check({"same place on another surface",
           {kSkin},
           {patch, withFront(kSkin, 1)},
           {{"8.3", 0, 4}},
           true,
           {{"8.3", O::Reindexed, 1, 5}}});
    // Shifted by one, the old index of the second twin holds the first: the shift of 2.1 says it moved on.
    check({"twin at the old index",
           {seam},
           {withFront(seam, 1)},
           {{"2.1", 0, 0}, {"UL", 0, 5}, {"LL", 0, 6}},
           false,
           {{"2.1", O::Reindexed, 0, 1}, {"UL0", O::Reindexed, 0, 6}, {"LL0", O::Reindexed, 0, 7}}});
    // No witness of the shift: a twin at the old index is kept, and the other point takes the twin left free.
    check({"claimed twin",
           {seam},
           {withFront(seam, 1)},
           {{"8.3", 0, 5}, {"8.4", 0, 6}},
           false,
           {{"8.3", O::Reindexed, 0, 7}, {"8.4", O::Kept, 0, 6}}});
}

TEST(Rematch, PositionOnlyPointsAreReindexedWhenTheirPositionIsFound)
{
    const Meshes after = {kSkin};
    FdpFile file;
    file.oldFormat = true;
    file.points.push_back({2, 1, {3.0f, 1.0f, 0.0f}, -1, -1});  // vertex 3 of the zigzag
    file.points.push_back({8, 3, {3.5f, 1.0f, 0.0f}, -1, -1});  // nowhere
    const RematchResult r = rematch(file, view(after));
    ASSERT_EQ(r.report.points.size(), 2u);
    EXPECT_EQ(r.report.points[0].outcome, O::Reindexed);
    EXPECT_EQ(r.report.points[0].oldVertex, -1);
    EXPECT_EQ(r.file.find({2, 1})->vertex, 3);
    EXPECT_EQ(r.report.points[1].outcome, O::NeedsRepositioning);
    EXPECT_TRUE(r.file.find({8, 3})->positionOnly());
    EXPECT_EQ(r.file.find({8, 3})->position, (Position{3.5f, 1.0f, 0.0f}));
    EXPECT_TRUE(r.file.oldFormat);
}

TEST(Rematch, LipVerticesWithoutPositionAreKeptWhenTheIndexIsValid)
{
    FdpFile file;
    file.upperLip.push_back({{}, 0, 4, false});
    file.upperLip.push_back({{}, 0, 40, false});  // past the end
    file.lowerLip.push_back({{}, 3, 0, false});   // no surface 3
    const RematchResult r = rematch(file, view({kSkin}));
    ASSERT_EQ(r.report.lips.size(), 3u);
    EXPECT_EQ(r.report.lips[0].outcome, O::Kept);
    EXPECT_EQ(r.report.lips[1].outcome, O::NeedsRepositioning);
    EXPECT_EQ(r.report.lips[2].outcome, O::NeedsRepositioning);
    EXPECT_FALSE(r.report.lips[2].upper);
    ASSERT_EQ(r.file.upperLip.size(), 1u);  // flagged lip vertices are removed
    EXPECT_TRUE(r.file.upperLip[0].hasPosition);
    EXPECT_EQ(r.file.upperLip[0].position, (Position{4.0f, 3.0f, 0.0f}));
    EXPECT_TRUE(r.file.lowerLip.empty());
}

TEST(Rematch, EmptyModelFlagsEverything)
{
    FdpFile file = fileOn({kSkin}, {{"2.1", 0, 5}, {"UL", 0, 6}}, true);
    const RematchResult r = rematch(file, {});
    EXPECT_EQ(r.report.count(O::NeedsRepositioning), 2);
    EXPECT_TRUE(r.report.anyFlagged());
    EXPECT_TRUE(r.file.find({2, 1})->positionOnly());
    EXPECT_TRUE(r.file.upperLip.empty());
    EXPECT_TRUE(r.file.surfaces.empty());
}

TEST(Rematch, NonFiniteModelVerticesAreNeverTargetsAndNonFiniteStoredPositionsNeverMatch)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    Mesh broken = kSkin;
    broken.positions[7] = glm::vec3(nan, 0.0f, 0.0f);
    check({"nan vertex",
           {kSkin},
           {broken},
           {{"2.1", 0, 5}, {"8.3", 0, 7}},
           true,
           {{"2.1", O::Kept, 0, 5}, {"8.3", O::NeedsRepositioning}}});

    FdpFile file = fileOn({kSkin}, {{"2.1", 0, 5}, {"8.3", 0, 7}}, true);
    file.points[1].position.y = nan;
    RematchResult r = rematch(file, view({kSkin}));
    EXPECT_EQ(r.report.points[1].outcome, O::PositionUpdated);  // the records vouch for the index
    file.surfaces.clear();
    r = rematch(file, view({kSkin}));
    EXPECT_EQ(r.report.points[1].outcome, O::NeedsRepositioning);
}

TEST(Rematch, SurfaceIndexOutOfRange)
{
    FdpFile file = fileOn({kSkin, kEye}, {{"2.1", 0, 5}, {"3.5", 1, 2}, {"3.6", 1, 3}}, false);
    Mesh eye = moved(kEye, 3, {0.0f, 0.0f, 0.5f});
    const RematchResult r = rematch(file, view({eye}));  // the skin was deleted; the eye is now surface 0
    EXPECT_EQ(r.report.points[0].outcome, O::NeedsRepositioning);
    EXPECT_EQ(r.report.points[1].outcome, O::Reindexed);
    EXPECT_EQ(r.report.points[1].newSurface, 0);
    EXPECT_EQ(r.report.points[1].newVertex, 2);
    EXPECT_EQ(r.report.points[2].outcome, O::NeedsRepositioning);
}

TEST(Rematch, ToleranceAbsorbsExporterRoundingOnly)
{
    Mesh rounded = kSkin;
    rounded.positions[10].x += 1e-5f;  // 6 significant digits of an exporter; diagonal ~19.6
    check({"rounding", {kSkin}, {rounded}, {{"8.3", 0, 10}}, false, {{"8.3", O::Kept, 0, 10}}});
    FdpFile file = fileOn({kSkin}, {{"8.3", 0, 10}}, false);
    RematchOptions strict;
    strict.tolerance = 1e-7f;
    EXPECT_EQ(rematch(file, view({rounded}), strict).report.points[0].outcome, O::NeedsRepositioning);
}

TEST(Rematch, ReportIsInCatalogueOrderAndKeepsTheRestOfTheFile)
{
    FdpFile file = fileOn({kSkin}, {{"8.3", 0, 10}, {"2.1", 0, 5}}, false);
    file.comments = {"# artist: A"};
    file.headerRest = "face 0 0 0 0 0 0";
    const RematchResult r = rematch(file, view({kSkin}));
    ASSERT_EQ(r.report.points.size(), 2u);
    EXPECT_EQ(r.report.points[0].id, (FeaturePointId{2, 1}));
    EXPECT_EQ(r.file.comments, file.comments);
    EXPECT_EQ(r.file.headerRest, file.headerRest);
    EXPECT_FALSE(r.report.anyChanged());
    EXPECT_EQ(r.file.points, file.points);
}

TEST(RematchReport, Summary)
{
    RematchReport report;
    EXPECT_EQ(report.summary(), "no points");
    report.points = {{{2, 1}, O::Kept},
                     {{2, 2}, O::Kept},
                     {{3, 5}, O::Reindexed},
                     {{8, 1}, O::PositionUpdated},
                     {{8, 3}, O::NeedsRepositioning},
                     {{9, 3}, O::NeedsRepositioning}};
    EXPECT_EQ(report.summary(), "2 points kept, 1 re-indexed, 1 position updated, 2 need re-positioning (8.3, 9.3)");
    report.points.resize(1);
    report.points.push_back({{8, 3}, O::NeedsRepositioning});
    report.lips = {{true, 0, O::Kept}, {true, 1, O::Reindexed}, {false, 4, O::NeedsRepositioning}};
    EXPECT_EQ(report.summary(),
              "1 point kept, 1 needs re-positioning (8.3); lip vertices: 1 kept, 1 re-indexed, 1 removed (LL 4)");
    EXPECT_EQ(report.count(O::NeedsRepositioning), 2);
    EXPECT_EQ(report.count(O::Kept), 2);
    EXPECT_TRUE(report.anyChanged());
    EXPECT_EQ(outcomeName(O::PositionUpdated), "position updated");
}

// 100k vertices and 200 items re-indexed after vertices were added (its speed: bench/rematch_bench.cpp).
TEST(Rematch, LargeModelReindexesEveryItem)
{
    Mesh big{"Skin", {}};
    for (int i = 0; i < 100'000; ++i)
        big.positions.push_back({float(i % 317) * 0.01f, float((i / 317) % 317) * 0.01f, float(i / 100'489) * 0.01f});
    std::vector<Place> places;
    const char* ids[] = {"2.1", "2.2", "2.3", "2.4", "2.5", "2.6", "2.7", "2.8", "2.9", "2.10"};
    for (int k = 0; k < 10; ++k)
        places.push_back({ids[k], 0, 997 * k + 13});
    for (int k = 0; k < 190; ++k)
        places.push_back({k % 2 ? "UL" : "LL", 0, 501 * k + 7});
    const FdpFile file = fileOn({big}, places, true);
    const Mesh after = withFront(big, 50);
    const RematchResult r = rematch(file, view({after}));
    EXPECT_EQ(r.report.count(O::Reindexed), 200);
    EXPECT_EQ(r.file.find({2, 4})->vertex, 997 * 3 + 13 + 50);
}

}  // namespace
}  // namespace fdp
