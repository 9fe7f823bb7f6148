// The lip classification on small hand-built mouths whose every vertex's true lip is known: cut apart and
// welded across the opening, with the upper lip dipping below the corner line in the middle (thesis figure 2.6)
// or not, upright, turned and z-up; on generated faces whose mouth dips; the admission; the file's lists and
// reopening them.

#include "facegen/face_generator.h"
#include "fdp/lip_classification.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fdp {
namespace {

enum class Truth { Upper, Lower, CornerLine, NotLip };

struct MouthOptions {
    float dip = 0.0f;     // how far the middle of the mouth line lies below the inner corners
    float gap = 0.2f;     // how far the lips part in the middle
    bool welded = false;  // faces bridge the opening between the two contour rows
    glm::mat4 pose{1.0f};
};

// A patch of face, u across (the face's left at +u), v up, z towards the viewer: columns every 0.15 from -3 to 3,
// the inner corners at u = +-1.8, the outer corners at +-2.1, the mouth line between the inner corners cut into
// an upper and a lower contour row (one vertex each), joined beyond them. Vertices are numbered after a few
// filler vertices far away, so indices are not trivial. Surface 0 "Skin" holds the face and, behind it, a patch
// of the back of the head; surface 1 "Teeth" lies right behind the lips.
struct Mouth {
    std::vector<std::vector<glm::vec3>> positions{2};
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles{2};
    std::vector<Truth> truth;  // per vertex of surface 0
    FdpFile file;

    ModelGeometry model() const
    {
        return {{"Skin", positions[0], TriangleView::of(triangles[0])},
                {"Teeth", positions[1], TriangleView::of(triangles[1])}};
    }
};

constexpr int kColumns = 41;  // u = -3 + 0.15 i
constexpr int kRows = 10;     // per lip, from the contour row (0) away from the mouth
constexpr int kLeftInner = 32, kRightInner = 8, kLeftOuter = 34, kRightOuter = 6, kMiddle = 20;

float columnU(int i) { return -3.0f + 0.15f * float(i); }
bool insideCorners(int i) { return i > kRightInner && i < kLeftInner; }

Mouth makeMouth(const MouthOptions& o)
{
    Mouth m;
    auto& skin = m.positions[0];
    const auto add = [&](glm::vec3 p, Truth t) {
        skin.push_back(glm::vec3(o.pose * glm::vec4(p, 1.0f)));
        m.truth.push_back(t);
        return std::uint32_t(skin.size() - 1);
    };
    for (int k = 0; k < 3; ++k)
        add({40.0f + float(k), 40.0f, 0.0f}, Truth::NotLip);
    const auto depth = [](float u, float v) { return 2.0f - 0.1f * u * u - 0.05f * v * v; };
    const auto shape = [&](float u) {
        const float c = std::fabs(u) < 1.8f ? std::cos(u / 1.8f * 1.5707963f) : 0.0f;
        return std::pair(-o.dip * c * c, o.gap * c);  // (mouth line, opening)
    };
    // rows[lip][j][i]
    std::array<std::array<std::array<std::uint32_t, kColumns>, kRows + 1>, 2> rows{};
    for (int lip = 0; lip < 2; ++lip) {
        const float sign = lip == 0 ? 1.0f : -1.0f;
        const float far = lip == 0 ? 3.0f : -3.0f;
        for (int j = 0; j <= kRows; ++j)
            for (int i = 0; i < kColumns; ++i) {
                if (lip == 1 && j == 0 && !insideCorners(i)) {
                    rows[1][0][i] = rows[0][0][i];  // the lips meet at and beyond the corners
                    continue;
                }
                const float u = columnU(i);
                const auto [line, opening] = shape(u);
                const float contour = line + sign * opening * 0.5f;
                const float v = contour + (far - contour) * float(j) / float(kRows);
                const Truth t =
                    j == 0 && !insideCorners(i) ? Truth::CornerLine : (lip == 0 ? Truth::Upper : Truth::Lower);
                rows[lip][j][i] = add({u, v, depth(u, v)}, t);
            }
    }
    auto& tris = m.triangles[0];
    const auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
    };
    for (int lip = 0; lip < 2; ++lip)
        for (int j = 0; j < kRows; ++j)
            for (int i = 0; i + 1 < kColumns; ++i)
                quad(rows[lip][j][i], rows[lip][j][i + 1], rows[lip][j + 1][i + 1], rows[lip][j + 1][i]);
    if (o.welded)
        for (int i = kRightInner; i < kLeftInner; ++i)
            quad(rows[1][0][i], rows[1][0][i + 1], rows[0][0][i + 1], rows[0][0][i]);
    // The back of the head: right behind the face in projection, never part of the lips.
    const std::uint32_t back = std::uint32_t(skin.size());
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
            add({-3.0f + 0.8f * float(i), -3.0f + 0.8f * float(j), -6.0f}, Truth::NotLip);
    for (std::uint32_t j = 0; j + 1 < 8; ++j)
        for (std::uint32_t i = 0; i + 1 < 8; ++i)
            quad(back + j * 8 + i, back + j * 8 + i + 8, back + j * 8 + i + 9, back + j * 8 + i + 1);
    // The teeth: a strip behind the mouth on a surface of their own.
    for (int i = 0; i < 6; ++i)
        for (float v : {-0.3f, 0.3f})
            m.positions[1].push_back(glm::vec3(o.pose * glm::vec4(-1.5f + 0.6f * float(i), v, 1.2f, 1.0f)));
    for (std::uint32_t i = 0; i + 1 < 6; ++i) {
        m.triangles[1].push_back({2 * i, 2 * i + 2, 2 * i + 3});
        m.triangles[1].push_back({2 * i, 2 * i + 3, 2 * i + 1});
    }

    const auto point = [&](const std::string& id, std::uint32_t v) {
        const glm::vec3 p = skin[v];
        m.file.points.push_back(
            {parseFeaturePointId(id)->group, parseFeaturePointId(id)->index, {p.x, p.y, p.z}, 0, int(v)});
    };
    point("2.2", rows[0][0][kMiddle]);
    point("2.3", rows[1][0][kMiddle]);
    point("2.4", rows[0][0][kLeftInner]);
    point("2.5", rows[0][0][kRightInner]);
    point("2.6", rows[0][0][26]);
    point("2.7", rows[0][0][14]);
    point("2.8", rows[1][0][26]);
    point("2.9", rows[1][0][14]);
    point("2.10", rows[1][8][kMiddle]);
    point("8.1", rows[0][3][kMiddle]);
    point("8.2", rows[1][3][kMiddle]);
    point("8.3", rows[0][0][kLeftOuter]);
    point("8.4", rows[0][0][kRightOuter]);
    point("8.5", rows[0][2][27]);
    point("8.6", rows[0][2][13]);
    point("8.7", rows[1][2][27]);
    point("8.8", rows[1][2][13]);
    point("9.15", rows[0][9][kMiddle]);
    return m;
}

LipClassification classified(const LipClassificationResult& r)
{
    EXPECT_TRUE(r.admission.admitted()) << r.admission.message;
    return r.classification.value_or(LipClassification{});
}

// Vertices of surface 0 whose true lip FMC's rule gets wrong: on the upper lip below the corner line or on the
// lower lip above it, in the mouth's own (unposed) coordinates.
std::set<int> misclassifiedByFmc(const Mouth& upright)
{
    std::set<int> wrong;
    for (std::size_t v = 0; v < upright.truth.size(); ++v) {
        const float y = upright.positions[0][v].y;
        if ((upright.truth[v] == Truth::Upper && y < 0.0f) || (upright.truth[v] == Truth::Lower && y >= 0.0f))
            wrong.insert(int(v));
    }
    return wrong;
}

bool nearAnInnerCorner(const Mouth& upright, int v)
{
    const glm::vec3 p = upright.positions[0][std::size_t(v)];
    return std::hypot(std::fabs(p.x) - 1.8f, p.y) < 0.45f;  // 0.1 of the mouth width (4.2)
}

struct GoldenCase {
    const char* name;
    MouthOptions options;
    bool joined;
    std::size_t misclassified;  // how many vertices FMC's rule gets wrong on this mouth
};

class LipGolden : public ::testing::TestWithParam<GoldenCase> {};

glm::mat4 turned()
{
    return glm::rotate(glm::rotate(glm::translate(glm::mat4(1.0f), {5.0f, -2.0f, 7.0f}), 0.6f, {0, 1, 0}), -0.3f,
                       {1, 0, 0});
}
glm::mat4 zUp() { return glm::rotate(glm::mat4(1.0f), 1.5707963f, {1, 0, 0}); }

INSTANTIATE_TEST_SUITE_P(Mouths, LipGolden,
                         ::testing::Values(GoldenCase{"CutLevel", {0.0f, 0.2f, false}, false, 0},
                                           GoldenCase{"CutDipping", {0.6f, 0.2f, false}, false, 30},
                                           GoldenCase{"WeldedLevel", {0.0f, 0.2f, true}, true, 0},
                                           GoldenCase{"WeldedDipping", {0.6f, 0.2f, true}, true, 30},
                                           GoldenCase{"CutDippingTurned", {0.6f, 0.2f, false, turned()}, false, 30},
                                           GoldenCase{"WeldedDippingZUp", {0.6f, 0.2f, true, zUp()}, true, 30},
                                           GoldenCase{"CutDippingDeep", {1.2f, 0.1f, false}, false, 47}),
                         [](const auto& info) { return std::string(info.param.name); });

// The vertices FMC would misclassify are found, each with the right lip, and nothing else is doubtful but the
// corners, where the lips meet and the artist decides.
TEST_P(LipGolden, FindsExactlyWhatFmcGetsWrong)
{
    const GoldenCase& c = GetParam();
    MouthOptions unposed = c.options;
    unposed.pose = glm::mat4(1.0f);
    const Mouth upright = makeMouth(unposed);
    const Mouth mouth = makeMouth(c.options);
    const LipClassificationResult result = classifyLips(mouth.file, mouth.model());
    const LipClassification lips = classified(result);
    EXPECT_EQ(lips.lipsJoinedAcrossOpening, c.joined);
    EXPECT_EQ(lips.surfaces, std::vector<int>{0});

    const std::set<int> wrong = misclassifiedByFmc(upright);
    EXPECT_EQ(wrong.size(), c.misclassified);
    int atCorners = 0;
    for (const LipVertexClass& v : lips.vertices) {
        ASSERT_EQ(v.surface, 0);
        const Truth truth = upright.truth[std::size_t(v.vertex)];
        ASSERT_NE(truth, Truth::NotLip) << "vertex " << v.vertex << " is not near the lips";
        const Lip lip = truth == Truth::Upper ? Lip::Upper : Lip::Lower;
        if (wrong.contains(v.vertex)) {
            EXPECT_TRUE(v.doubtful()) << "vertex " << v.vertex;
            EXPECT_EQ(v.estimate, lip) << "vertex " << v.vertex;
        } else if (v.doubtful()) {
            // Nothing else is doubtful but the corners, where the lips meet and the artist decides.
            EXPECT_TRUE(v.ambiguous && nearAnInnerCorner(upright, v.vertex)) << "vertex " << v.vertex;
            ++atCorners;
        }
        if (!v.ambiguous && truth != Truth::CornerLine) {
            EXPECT_EQ(v.estimate, lip) << "vertex " << v.vertex;
        }
    }
    EXPECT_LE(atCorners, 16);
    // The corners are where the lips meet: each is ambiguous, so the artist sees them.
    for (const char* corner : {"2.4", "2.5"}) {
        const FeaturePoint* p = mouth.file.find(*parseFeaturePointId(corner));
        const int index = lips.indexOf(0, p->vertex);
        ASSERT_GE(index, 0) << corner;
        EXPECT_TRUE(lips.vertices[std::size_t(index)].ambiguous) << corner;
    }
}

// A generated face as the classification sees it: polygons fanned into triangles, the landmarks as points.
struct GeneratedFace {
    facegen::FaceModel face;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    FdpFile file;

    explicit GeneratedFace(const facegen::FaceOptions& options) : face(facegen::generateFace(options))
    {
        for (const facegen::FaceSurface& s : face.surfaces) {
            auto& t = triangles.emplace_back();
            for (const auto& polygon : s.faces)
                for (std::size_t k = 2; k < polygon.size(); ++k)
                    t.push_back({polygon[0], polygon[k - 1], polygon[k]});
        }
        for (const facegen::Landmark& l : face.landmarks) {
            const FeaturePointId id = *parseFeaturePointId(l.id);
            file.points.push_back(
                {id.group, id.index, {l.position.x, l.position.y, l.position.z}, l.surface, l.vertex});
        }
    }
    ModelGeometry model() const
    {
        ModelGeometry g;
        for (std::size_t i = 0; i < face.surfaces.size(); ++i)
            g.push_back({face.surfaces[i].name, face.surfaces[i].positions, TriangleView::of(triangles[i])});
        return g;
    }
};

struct GeneratedCase {
    const char* name;
    float dip;
    glm::vec3 rotation;
};

class LipGoldenGenerated : public ::testing::TestWithParam<GeneratedCase> {};

INSTANTIATE_TEST_SUITE_P(Faces, LipGoldenGenerated,
                         ::testing::Values(GeneratedCase{"Level", 0.0f, {}}, GeneratedCase{"Dipping", 0.6f, {}},
                                           GeneratedCase{"DippingTurned", 0.6f, {15.0f, -35.0f, 10.0f}},
                                           GeneratedCase{"DippingZUp", 0.6f, {-90.0f, 0.0f, 0.0f}}),
                         [](const auto& info) { return std::string(info.param.name); });

// The truth comes from the skin's layout (facegen/skin_mesh.cpp): vertex 0 is the crown, then rows of `columns`
// vertices from the top down, the copies of the mouth line for the lower lip after the rows. The mouth row is the
// row of 2.2 (the upper lip's copy); every vertex before it is upper lip or above, every one after it (the lower
// copies too) lower lip or below; on the mouth row only the vertices between the inner corners are the upper lip's
// (beyond them the row is where the lips meet). The ears come last, far outside the lip region.
TEST_P(LipGoldenGenerated, FindsExactlyWhatFmcGetsWrong)
{
    const GeneratedCase& c = GetParam();
    facegen::FaceOptions options;
    options.targetVertices = 6000;
    options.upperLipDip = c.dip;
    options.rotationDegrees = c.rotation;
    const GeneratedFace face(options);
    const auto& skinFaces = face.face.surfaces[0].faces;
    const int columns = int(std::count_if(skinFaces.begin(), skinFaces.end(),
                                          [](const auto& f) { return std::find(f.begin(), f.end(), 0u) != f.end(); }));
    ASSERT_GT(columns, 8);
    const int mouthRowStart = 1 + (face.file.find({2, 2})->vertex - 1) / columns * columns;

    const LipClassificationResult result = classifyLips(face.file, face.model());
    const LipClassification& lips = result.classification.value();
    EXPECT_FALSE(lips.lipsJoinedAcrossOpening);
    EXPECT_EQ(lips.surfaces, std::vector<int>{0});
    const glm::vec2 corner[2] = {lips.baseLine[0], lips.baseLine[1]};
    int wrongUpper = 0, atCorners = 0;
    for (const LipVertexClass& v : lips.vertices) {
        const glm::vec3 p = face.face.surfaces[0].positions[std::size_t(v.vertex)];
        const glm::vec2 q = lips.frame.project(p);
        const float along =
            glm::dot(q - corner[0], corner[1] - corner[0]) / glm::dot(corner[1] - corner[0], corner[1] - corner[0]);
        if (along < 0.0f || along > 1.0f) {
            // Beyond the inner corners the lips have met; what lies there is corner and cheek skin, where the editor
            // follows FMC's rule and doubts nothing.
            EXPECT_FALSE(v.doubtful()) << "vertex " << v.vertex;
            continue;
        }
        if (v.vertex >= mouthRowStart && v.vertex < mouthRowStart + columns && (along < 1e-3f || along > 1.0f - 1e-3f))
            continue;  // an inner corner, on the row where the lips meet
        const Lip truth = v.vertex < mouthRowStart + columns ? Lip::Upper : Lip::Lower;
        const bool nearCorner =
            std::min(glm::length(q - corner[0]), glm::length(q - corner[1])) < 0.15f * lips.frame.mouthWidth;
        if (v.byFmcRule != truth) {
            // Found: doubtful, and starting on the right lip unless it is a corner's, which the artist decides.
            EXPECT_TRUE(v.doubtful()) << "vertex " << v.vertex;
            EXPECT_TRUE(v.estimate == truth || (v.ambiguous && nearCorner)) << "vertex " << v.vertex;
            wrongUpper += truth == Lip::Upper;
        } else if (v.doubtful()) {
            EXPECT_TRUE(v.ambiguous && nearCorner) << "vertex " << v.vertex;
            ++atCorners;
        }
        if (!v.ambiguous) {
            EXPECT_EQ(v.estimate, truth) << "vertex " << v.vertex;
        }
    }
    // Thesis figure 2.6: with the dip, upper lip vertices lie below the corner line and FMC's rule calls them lower.
    if (c.dip > 0.0f)
        EXPECT_GE(wrongUpper, 10);
    else
        EXPECT_EQ(wrongUpper, 0);
    EXPECT_LE(atCorners, 16);
}

TEST(LipClassification, TheRegionIsTheFrontOfTheLipSurfacesBetweenNoseAndChin)
{
    const Mouth mouth = makeMouth({});
    const LipClassification lips = classified(classifyLips(mouth.file, mouth.model()));
    std::set<int> inRegion;
    for (const LipVertexClass& v : lips.vertices)
        inRegion.insert(v.vertex);
    const float margin = 0.15f * 4.2f;
    for (std::size_t v = 0; v < mouth.positions[0].size(); ++v) {
        const glm::vec3 p = mouth.positions[0][v];
        const bool expected = p.z > 0.0f && std::fabs(p.x) <= 2.1f + margin + 1e-4f &&
                              p.y <= mouth.file.find({9, 15})->position.y + margin &&
                              p.y >= mouth.file.find({2, 10})->position.y - margin;
        const bool edge = std::fabs(std::fabs(p.x) - (2.1f + margin)) < 1e-3f;
        if (!edge) {
            EXPECT_EQ(inRegion.contains(int(v)), expected) << "vertex " << v << " at " << p.x << " " << p.y;
        }
    }
    EXPECT_GT(inRegion.size(), 400u);
    EXPECT_FALSE(inRegion.contains(0));  // filler far away
}

TEST(LipClassification, AVertexCutOffFromBothContoursIsAmbiguous)
{
    Mouth mouth = makeMouth({});
    // A stray triangle in front of the philtrum, joined to nothing.
    auto& skin = mouth.positions[0];
    const std::uint32_t first = std::uint32_t(skin.size());
    for (glm::vec3 p : {glm::vec3{0.0f, 1.0f, 2.5f}, glm::vec3{0.2f, 1.0f, 2.5f}, glm::vec3{0.1f, 1.2f, 2.5f}}) {
        skin.push_back(p);
        mouth.truth.push_back(Truth::NotLip);
    }
    mouth.triangles[0].push_back({first, first + 1, first + 2});
    const LipClassification lips = classified(classifyLips(mouth.file, mouth.model()));
    const int index = lips.indexOf(0, int(first));
    ASSERT_GE(index, 0);
    const LipVertexClass& v = lips.vertices[std::size_t(index)];
    EXPECT_TRUE(v.ambiguous);
    EXPECT_TRUE(std::isinf(v.upperDistance) && std::isinf(v.lowerDistance));
    EXPECT_EQ(v.estimate, Lip::Upper);  // FMC's rule, as nothing better is known
}

struct AdmissionCase {
    std::vector<std::string> drop;
    std::string expected;  // a part of the message
};

TEST(LipAdmission, NamesWhatIsMissing)
{
    const std::vector<AdmissionCase> cases = {
        {{"9.15"}, "Lip mode needs 9.15, which is not defined yet."},
        {{"2.10", "2.2", "8.1"}, "Lip mode needs 2.2, 2.10 and 8.1, which are not defined yet."},
        {{"2.9", "8.8", "2.5"}, "needs 2.5, 2.9 and 8.8"},
    };
    for (const AdmissionCase& c : cases) {
        Mouth mouth = makeMouth({});
        std::erase_if(mouth.file.points, [&](const FeaturePoint& p) {
            return std::find(c.drop.begin(), c.drop.end(), formatFeaturePointId(p.id())) != c.drop.end();
        });
        const LipClassificationResult r = classifyLips(mouth.file, mouth.model());
        EXPECT_FALSE(r.admission.admitted());
        EXPECT_FALSE(r.classification.has_value());
        EXPECT_EQ(r.admission.missing.size(), c.drop.size());
        EXPECT_NE(r.admission.message.find(c.expected), std::string::npos) << r.admission.message;
    }
}

TEST(LipAdmission, PointsOffTheModelAndDegenerateFramesAreRefused)
{
    Mouth mouth = makeMouth({});
    for (FeaturePoint& p : mouth.file.points)
        if (p.id() == FeaturePointId{8, 5})
            p.vertex = 100000;
        else if (p.id() == FeaturePointId{2, 6})
            p.vertex = -1;
    LipAdmission a = checkLipAdmission(mouth.file, mouth.model());
    EXPECT_EQ(a.offModel, (std::vector<FeaturePointId>{{2, 6}, {8, 5}}));
    EXPECT_NE(a.message.find("needs 2.6 and 8.5 on vertices of this model"), std::string::npos) << a.message;

    mouth = makeMouth({});
    for (FeaturePoint& p : mouth.file.points)
        if (p.id() == FeaturePointId{8, 4})
            p.vertex = mouth.file.find({8, 3})->vertex;
    a = checkLipAdmission(mouth.file, mouth.model());
    EXPECT_NE(a.message.find("8.3 and 8.4 are on the same spot"), std::string::npos) << a.message;

    // The profile's own required points count too.
    mouth = makeMouth({});
    const std::array<FeaturePointId, 2> profile = {{{3, 5}, {2, 2}}};
    a = checkLipAdmission(mouth.file, mouth.model(), profile);
    EXPECT_EQ(a.missing, (std::vector<FeaturePointId>{{3, 5}}));
    EXPECT_NE(a.message.find("needs 3.5,"), std::string::npos) << a.message;
}

TEST(LipLists, StoreEveryRegionVertexAndReopenTheAssignment)
{
    const Mouth mouth = makeMouth({0.6f, 0.2f, false});
    const ModelGeometry model = mouth.model();
    const LipClassification lips = classified(classifyLips(mouth.file, model));
    LipAssignment assignment = estimatedAssignment(lips);
    // The artist moves one doubtful vertex to the other lip.
    std::size_t changed = 0;
    while (!lips.vertices[changed].doubtful())
        ++changed;
    assignment[changed] = assignment[changed] == Lip::Upper ? Lip::Lower : Lip::Upper;

    FdpFile file = mouth.file;
    file.upperLip = {{{9.0f, 9.0f, 9.0f}, 0, 1, true}};                             // outside the region: kept
    file.lowerLip = {{{1.0f, 2.0f, 3.0f}, 0, int(lips.vertices[0].vertex), true}};  // replaced
    storeLipAssignment(lips, assignment, model, file);
    EXPECT_EQ(file.upperLip.size() + file.lowerLip.size(), lips.vertices.size() + 1);
    EXPECT_EQ(file.upperLip.back(), (LipVertex{{9.0f, 9.0f, 9.0f}, 0, 1, true}));
    for (const auto* list : {&file.upperLip, &file.lowerLip})
        for (const LipVertex& v : *list) {
            if (v.vertex == 1)
                continue;
            const glm::vec3 p = mouth.positions[0][std::size_t(v.vertex)];
            EXPECT_EQ(v.position, (Position{p.x, p.y, p.z}));
            const int index = lips.indexOf(v.surface, v.vertex);
            ASSERT_GE(index, 0);
            EXPECT_EQ(assignment[std::size_t(index)], list == &file.upperLip ? Lip::Upper : Lip::Lower);
        }

    // Through the file's text and back.
    const ReadResult read = readFdp(writeFdp(file), "lips.fdp");
    ASSERT_FALSE(read.hasErrors());
    const RestoredLipAssignment restored = restoreLipAssignment(lips, read.file);
    EXPECT_EQ(restored.assignment, assignment);
    EXPECT_EQ(restored.fromFile, int(lips.vertices.size()));
    EXPECT_EQ(restored.inBothLists, 0);
    EXPECT_EQ(restored.outsideUpper, (std::vector<LipVertex>{{{9.0f, 9.0f, 9.0f}, 0, 1, true}}));
    EXPECT_TRUE(restored.outsideLower.empty());
}

TEST(LipLists, AFileWithoutListsOrWithContradictionsStartsFromTheEstimate)
{
    const Mouth mouth = makeMouth({0.6f, 0.2f, false});
    const LipClassification lips = classified(classifyLips(mouth.file, mouth.model()));
    RestoredLipAssignment r = restoreLipAssignment(lips, mouth.file);
    EXPECT_EQ(r.assignment, estimatedAssignment(lips));
    EXPECT_EQ(r.fromFile, 0);

    FdpFile file = mouth.file;
    const LipVertexClass& v = lips.vertices[5];
    file.upperLip = {{{}, v.surface, v.vertex, false}};
    file.lowerLip = {{{}, v.surface, v.vertex, false}};
    r = restoreLipAssignment(lips, file);
    EXPECT_EQ(r.inBothLists, 1);
    EXPECT_EQ(r.fromFile, 0);
    EXPECT_EQ(r.assignment, estimatedAssignment(lips));

    // A list of the doubtful vertices only (another tool's file) overrides just those.
    file.upperLip.clear();
    file.lowerLip.clear();
    LipAssignment expected = estimatedAssignment(lips);
    for (std::size_t i = 0; i < lips.vertices.size(); ++i)
        if (lips.vertices[i].doubtful()) {
            file.lowerLip.push_back({{}, lips.vertices[i].surface, lips.vertices[i].vertex, false});
            expected[i] = Lip::Lower;
        }
    r = restoreLipAssignment(lips, file);
    EXPECT_EQ(r.assignment, expected);
    EXPECT_EQ(r.fromFile, lips.doubtfulCount());
}

TEST(LipClassification, TheFrameFollowsThePointsNotTheModelAxes)
{
    const Mouth upright = makeMouth({0.6f, 0.2f, false});
    const LipClassification a = classified(classifyLips(upright.file, upright.model()));
    // x from 8.4 to 8.3; y towards 9.15, which stands a little forward of the corners, made orthogonal to x.
    const glm::vec3 nose = upright.positions[0][std::size_t(upright.file.find({9, 15})->vertex)];
    const glm::vec3 y = glm::normalize(glm::vec3(0.0f, nose.y, nose.z - 2.0f + 0.1f * 2.1f * 2.1f));
    EXPECT_NEAR(glm::length(a.frame.x - glm::vec3(1, 0, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(a.frame.y - y), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(a.frame.z - glm::cross(a.frame.x, y)), 0.0f, 1e-5f);
    EXPECT_NEAR(a.frame.mouthWidth, 4.2f, 1e-4f);
    EXPECT_NEAR(a.baseLine[0].x, -1.8f, 1e-4f);
    EXPECT_NEAR(a.baseLine[1].x, 1.8f, 1e-4f);
    EXPECT_LT(a.upperContour[2].y, 0.0f);
    EXPECT_NEAR(a.mouthLine[2].y, 0.5f * (a.upperContour[2].y + a.lowerContour[2].y), 1e-6f);

    // z-up: every axis turns with the head, every projected coordinate stays.
    const Mouth lying = makeMouth({0.6f, 0.2f, false, zUp()});
    const LipClassification b = classified(classifyLips(lying.file, lying.model()));
    const glm::mat3 turn(zUp());
    EXPECT_NEAR(glm::length(b.frame.x - turn * a.frame.x), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(b.frame.y - turn * a.frame.y), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(b.frame.z - turn * a.frame.z), 0.0f, 1e-5f);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_NEAR(glm::length(b.upperContour[i] - a.upperContour[i]), 0.0f, 1e-4f);
        EXPECT_NEAR(glm::length(b.lowerContour[i] - a.lowerContour[i]), 0.0f, 1e-4f);
    }
}

TEST(TriangleView, ReadsVrmlStyleAndArrayTriangles)
{
    struct VrmlStyle {
        std::uint32_t v[3];
    };
    const std::vector<VrmlStyle> a = {{{1, 2, 3}}, {{4, 5, 6}}};
    const std::vector<std::array<std::uint32_t, 3>> b = {{7, 8, 9}};
    const TriangleView va = TriangleView::of(a), vb = TriangleView::of(b);
    ASSERT_EQ(va.size(), 2u);
    EXPECT_EQ(va[1], (TriangleView::Triangle{4, 5, 6}));
    EXPECT_EQ(vb[0], (TriangleView::Triangle{7, 8, 9}));
    EXPECT_TRUE(TriangleView().empty());

    struct Surface {
        std::string name;
        std::vector<glm::vec3> positions;
        std::vector<VrmlStyle> triangles;
    };
    struct Polygonal {
        std::string name;
        std::vector<glm::vec3> positions;
    };
    struct SceneA {
        std::vector<Surface> surfaces;
    } sceneA{{{"s", {{0, 0, 0}}, a}}};
    struct SceneB {
        std::vector<Polygonal> surfaces;
    } sceneB{{{"p", {{0, 0, 0}}}}};
    EXPECT_EQ(geometryOf(sceneA)[0].triangles.size(), 2u);
    EXPECT_EQ(geometryOf(sceneA)[0].triangles[0], (TriangleView::Triangle{1, 2, 3}));
    EXPECT_TRUE(geometryOf(sceneB)[0].triangles.empty());
}

}  // namespace
}  // namespace fdp
