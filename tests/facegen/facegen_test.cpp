#include "facegen/face_generator.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fdp::facegen {
namespace {

const FaceModel& referenceFace()
{
    static const FaceModel model = generateFace(FaceOptions{});
    return model;
}

const Landmark& landmarkOf(const FaceModel& m, const std::string& id)
{
    const Landmark* l = m.landmark(id);
    if (!l)
        throw std::runtime_error("no landmark " + id);
    return *l;
}

glm::vec3 vertexOf(const FaceModel& m, const Landmark& l)
{
    return m.surfaces[std::size_t(l.surface)].positions[std::size_t(l.vertex)];
}

glm::vec3 centroid(const FaceSurface& s)
{
    glm::vec3 c(0.0f);
    for (const glm::vec3& p : s.positions)
        c += p;
    return c / float(s.positions.size());
}

float headHeight(const FaceModel& m) { return landmarkOf(m, "11.4").position.y - landmarkOf(m, "2.1").position.y; }

TEST(FaceGenerator, VertexCountIsNearTheTarget)
{
    for (std::size_t target : {5'000u, 20'000u, 100'000u}) {
        FaceOptions o;
        o.targetVertices = target;
        const FaceModel m = generateFace(o);
        const double ratio = double(m.vertexCount()) / double(target);
        EXPECT_GT(ratio, 0.9) << target;
        EXPECT_LT(ratio, 1.1) << target;
    }
}

TEST(FaceGenerator, HasTheExpectedSurfaces)
{
    const FaceModel& m = referenceFace();
    std::vector<std::string> names;
    for (const FaceSurface& s : m.surfaces)
        names.push_back(s.name);
    EXPECT_EQ(names,
              (std::vector<std::string>{"Skin", "LeftEye", "RightEye", "UpperTeeth", "LowerTeeth", "Tongue", "Hair"}));
    EXPECT_EQ(m.surfaceIndex("Tongue"), 5);
    EXPECT_EQ(m.surfaceIndex("Hair"), 6) << "appended, so older surface numbers stay";
    EXPECT_EQ(m.surfaceIndex("Ears"), -1);
}

TEST(FaceGenerator, IndicesNormalsAndTextureCoordinatesAreValid)
{
    for (const FaceSurface& s : referenceFace().surfaces) {
        SCOPED_TRACE(s.name);
        ASSERT_FALSE(s.positions.empty());
        ASSERT_EQ(s.normals.size(), s.positions.size());
        for (const glm::vec3& n : s.normals)
            ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
        for (const std::vector<std::uint32_t>& f : s.faces) {
            ASSERT_GE(f.size(), 3u);
            ASSERT_EQ(std::set<std::uint32_t>(f.begin(), f.end()).size(), f.size()) << "repeated corner";
            for (std::uint32_t v : f)
                ASSERT_LT(v, s.positions.size());
        }
        ASSERT_FALSE(s.texCoords.empty());
        if (s.texCoordFaces.empty()) {
            EXPECT_EQ(s.texCoords.size(), s.positions.size());
        } else {
            ASSERT_EQ(s.texCoordFaces.size(), s.faces.size());
            for (std::size_t i = 0; i < s.faces.size(); ++i) {
                ASSERT_EQ(s.texCoordFaces[i].size(), s.faces[i].size());
                for (std::uint32_t t : s.texCoordFaces[i])
                    ASSERT_LT(t, s.texCoords.size());
            }
        }
    }
}

TEST(FaceGenerator, EveryEdgeOfAClosedSurfaceHasTwoFaces)
{
    for (const FaceSurface& s : referenceFace().surfaces) {
        if (!s.closed)
            continue;
        SCOPED_TRACE(s.name);
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
        for (const std::vector<std::uint32_t>& f : s.faces)
            for (std::size_t k = 0; k < f.size(); ++k)
                ++directed[{f[k], f[(k + 1) % f.size()]}];
        for (const auto& [edge, count] : directed) {
            ASSERT_EQ(count, 1) << "edge used twice in the same direction";
            ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << "boundary edge in a closed surface";
        }
    }
}

TEST(FaceGenerator, FacesWindCounterClockwiseSeenFromOutside)
{
    const FaceModel& m = referenceFace();
    for (const FaceSurface& s : m.surfaces) {
        if (!s.closed)
            continue;
        SCOPED_TRACE(s.name);
        double volume = 0.0;  // positive when the faces wind outward
        for (const std::vector<std::uint32_t>& f : s.faces)
            for (std::size_t k = 1; k + 1 < f.size(); ++k)
                volume += glm::dot(s.positions[f[0]], glm::cross(s.positions[f[k]], s.positions[f[k + 1]])) / 6.0;
        EXPECT_GT(volume, 0.0);
    }
    // The skin is open at the neck, but it is head-shaped: nearly all vertex normals (which follow the winding)
    // point away from its centre.
    const FaceSurface& skin = m.surfaces[0];
    const glm::vec3 c = centroid(skin);
    std::size_t outward = 0;
    for (std::size_t i = 0; i < skin.positions.size(); ++i)
        outward += glm::dot(skin.normals[i], skin.positions[i] - c) > 0.0f;
    EXPECT_GT(double(outward) / double(skin.positions.size()), 0.9);
    const Landmark& tip = landmarkOf(m, "9.3");
    EXPECT_GT(skin.normals[std::size_t(tip.vertex)].z, 0.7f) << "the nose tip faces forward";
}

TEST(FaceGenerator, TheLipsAreNotConnectedAcrossTheMouth)
{
    const FaceModel& m = referenceFace();
    const FaceSurface& skin = m.surfaces[0];
    const Landmark& upper = landmarkOf(m, "2.2");
    const Landmark& lower = landmarkOf(m, "2.3");
    ASSERT_EQ(upper.surface, 0);
    ASSERT_EQ(lower.surface, 0);
    ASSERT_NE(upper.vertex, lower.vertex);
    const float top = landmarkOf(m, "8.1").position.y;
    const float bottom = landmarkOf(m, "8.2").position.y;
    const float margin = 0.5f * (top - bottom);

    // Connected components of the skin restricted to a box around the mouth.
    const auto component = [&](float halfWidth, std::uint32_t start) {
        const auto inBox = [&](std::uint32_t v) {
            const glm::vec3& p = skin.positions[v];
            return std::abs(p.x) < halfWidth && p.y < top + margin && p.y > bottom - margin &&
                   p.z > 0.5f * upper.position.z;
        };
        std::map<std::uint32_t, std::vector<std::uint32_t>> adjacent;
        for (const std::vector<std::uint32_t>& f : skin.faces)
            for (std::size_t k = 0; k < f.size(); ++k) {
                const std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
                if (inBox(a) && inBox(b)) {
                    adjacent[a].push_back(b);
                    adjacent[b].push_back(a);
                }
            }
        std::set<std::uint32_t> seen{start};
        std::vector<std::uint32_t> todo{start};
        while (!todo.empty()) {
            const std::uint32_t v = todo.back();
            todo.pop_back();
            for (std::uint32_t w : adjacent[v])
                if (seen.insert(w).second)
                    todo.push_back(w);
        }
        return seen;
    };
    const float inner = std::abs(landmarkOf(m, "2.4").position.x);
    const std::set<std::uint32_t> cut = component(0.8f * inner, std::uint32_t(upper.vertex));
    EXPECT_GT(cut.size(), 10u);
    EXPECT_EQ(cut.count(std::uint32_t(lower.vertex)), 0u) << "upper and lower lip share an edge path inside the mouth";
    // The same walk round the lip corners does join them, so the check above can fail.
    const float outer = std::abs(landmarkOf(m, "8.3").position.x);
    EXPECT_EQ(component(1.5f * outer, std::uint32_t(upper.vertex)).count(std::uint32_t(lower.vertex)), 1u);
}

TEST(FaceGenerator, EyelidLandmarksTakeVerticesThatCanBeSeen)
{
    for (std::size_t target : {5'000u, 12'000u, 60'000u}) {
        FaceOptions o;
        o.targetVertices = target;
        const FaceModel m = generateFace(o);
        for (const char* eyeName : {"LeftEye", "RightEye"}) {
            // The eyeball's centre and radius from its bounds (the cornea bulges at the front only).
            const FaceSurface& eye = m.surfaces[std::size_t(m.surfaceIndex(eyeName))];
            glm::vec3 lo(1e9f), hi(-1e9f);
            for (const glm::vec3& p : eye.positions) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            const float radius = 0.5f * (hi.x - lo.x);
            const glm::vec3 centre(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), lo.z + radius);
            const bool left = std::string(eyeName) == "LeftEye";
            for (const char* id : left ? std::vector<const char*>{"3.1", "3.3", "3.7", "3.9", "3.11", "3.13"}
                                       : std::vector<const char*>{"3.2", "3.4", "3.8", "3.10", "3.12", "3.14"}) {
                const Landmark& l = landmarkOf(m, id);
                EXPECT_GE(glm::distance(vertexOf(m, l), centre), radius) << id << " at " << target;
                EXPECT_GE(glm::distance(l.position, centre), radius) << id << " at " << target;
            }
        }
    }
}

TEST(FaceGenerator, TheMouthIsClosedOrBarelyOpen)
{
    const FaceModel& m = referenceFace();
    const float gap = landmarkOf(m, "2.2").position.y - landmarkOf(m, "2.3").position.y;
    EXPECT_GE(gap, 0.0f);
    EXPECT_LT(gap, 0.01f * headHeight(m));
}

TEST(FaceGenerator, LeftIsPlusX)
{
    const FaceModel& m = referenceFace();
    EXPECT_GT(centroid(m.surfaces[std::size_t(m.surfaceIndex("LeftEye"))]).x, 0.0f);
    EXPECT_LT(centroid(m.surfaces[std::size_t(m.surfaceIndex("RightEye"))]).x, 0.0f);
    EXPECT_GT(landmarkOf(m, "8.3").position.x, 0.0f);
    EXPECT_LT(landmarkOf(m, "8.4").position.x, 0.0f);
    EXPECT_GT(landmarkOf(m, "2.4").position.x, 0.0f);
    EXPECT_LT(landmarkOf(m, "2.5").position.x, 0.0f);
    EXPECT_GT(landmarkOf(m, "3.7").position.x, landmarkOf(m, "3.11").position.x) << "3.7: the left eye's outer corner";
    EXPECT_EQ(landmarkOf(m, "3.5").surface, m.surfaceIndex("LeftEye"));
    EXPECT_EQ(landmarkOf(m, "3.6").surface, m.surfaceIndex("RightEye"));
}

TEST(FaceGenerator, LandmarksAreCompleteAndOnTheirSurfaces)
{
    const FaceModel& m = referenceFace();
    std::vector<std::string> expected;
    const auto range = [&](int group, int from, int to) {
        for (int i = from; i <= to; ++i)
            expected.push_back(std::to_string(group) + "." + std::to_string(i));
    };
    range(2, 1, 14);
    range(3, 1, 14);
    range(4, 1, 6);
    range(5, 1, 4);
    range(6, 1, 4);
    range(7, 1, 1);
    range(8, 1, 10);
    range(9, 1, 15);
    range(10, 1, 10);
    range(11, 1, 6);
    std::vector<std::string> ids;
    for (const Landmark& l : m.landmarks)
        ids.push_back(l.id);
    EXPECT_EQ(ids, expected) << "all of them, each once, sorted by group and number";
    EXPECT_EQ(ids.size(), 84u);

    const float h = headHeight(m);
    EXPECT_NEAR(h, 0.25f, 0.025f);
    for (const Landmark& l : m.landmarks) {
        SCOPED_TRACE(l.id);
        ASSERT_GE(l.surface, 0);
        ASSERT_LT(std::size_t(l.surface), m.surfaces.size());
        ASSERT_GE(l.vertex, 0);
        ASSERT_LT(std::size_t(l.vertex), m.surfaces[std::size_t(l.surface)].positions.size());
        EXPECT_LT(glm::length(vertexOf(m, l) - l.position), 1e-5f * h) << "the vertex is not on the point";
    }
    EXPECT_EQ(landmarkOf(m, "9.8").surface, m.surfaceIndex("UpperTeeth"));
    EXPECT_EQ(landmarkOf(m, "9.11").surface, m.surfaceIndex("LowerTeeth"));
    EXPECT_EQ(landmarkOf(m, "6.1").surface, m.surfaceIndex("Tongue"));
    EXPECT_EQ(landmarkOf(m, "11.5").surface, m.surfaceIndex("Hair"));
    for (const char* id : {"7.1", "10.1", "10.10", "11.4"})
        EXPECT_EQ(landmarkOf(m, id).surface, m.surfaceIndex("Skin")) << id;
}

TEST(FaceGenerator, LandmarksAreMirrorSymmetricAndInAnatomicalOrder)
{
    const FaceModel& m = referenceFace();
    const float tolerance = 1e-4f;
    const std::pair<const char*, const char*> pairs[] = {
        {"2.4", "2.5"},   {"2.6", "2.7"},   {"2.8", "2.9"},   {"2.11", "2.12"}, {"2.13", "2.14"}, {"3.1", "3.2"},
        {"3.3", "3.4"},   {"3.5", "3.6"},   {"3.7", "3.12"},  {"3.11", "3.8"},  {"3.9", "3.10"},  {"3.13", "3.14"},
        {"4.1", "4.2"},   {"4.3", "4.4"},   {"4.5", "4.6"},   {"5.1", "5.2"},   {"5.3", "5.4"},   {"6.3", "6.4"},
        {"8.3", "8.4"},   {"8.5", "8.6"},   {"8.7", "8.8"},   {"8.10", "8.9"},  {"9.1", "9.2"},   {"9.5", "9.4"},
        {"9.7", "9.6"},   {"9.13", "9.14"}, {"11.3", "11.2"}, {"10.1", "10.2"}, {"10.3", "10.4"}, {"10.5", "10.6"},
        {"10.7", "10.8"}, {"10.9", "10.10"}};
    for (const auto& [left, right] : pairs) {
        SCOPED_TRACE(std::string(left) + " / " + right);
        const glm::vec3 l = landmarkOf(m, left).position;
        const glm::vec3 r = landmarkOf(m, right).position;
        EXPECT_GT(l.x, 0.0f);
        EXPECT_NEAR(l.x, -r.x, tolerance);
        EXPECT_NEAR(l.y, r.y, tolerance);
        EXPECT_NEAR(l.z, r.z, tolerance);
    }
    for (const char* id : {"2.1", "2.2",  "2.3",  "2.10", "6.1",  "6.2",  "8.1",  "8.2",  "9.3", "9.8",
                           "9.9", "9.10", "9.11", "9.12", "9.15", "11.1", "11.4", "11.6", "7.1", "11.5"})
        EXPECT_NEAR(landmarkOf(m, id).position.x, 0.0f, tolerance) << id;

    const auto y = [&](const char* id) { return landmarkOf(m, id).position.y; };
    const auto z = [&](const char* id) { return landmarkOf(m, id).position.z; };
    EXPECT_GT(y("11.4"), y("11.1"));
    EXPECT_GT(y("11.1"), y("4.3"));
    EXPECT_GT(y("4.3"), y("3.1"));
    EXPECT_GT(y("3.1"), y("3.5"));
    EXPECT_GT(y("3.5"), y("3.3"));
    EXPECT_GT(y("3.5"), y("9.3"));
    EXPECT_GT(y("9.3"), y("9.15"));
    EXPECT_GT(y("9.15"), y("8.1"));
    EXPECT_GT(y("8.1"), y("2.2"));
    EXPECT_GT(y("2.3"), y("8.2"));
    EXPECT_GT(y("8.2"), y("2.10"));
    EXPECT_GT(y("2.10"), y("2.1"));
    EXPECT_GT(z("9.3"), z("8.1")) << "the nose sticks out along +z";
    EXPECT_GT(z("9.3"), z("3.5"));
    EXPECT_GT(z("3.5"), z("3.7")) << "the outer eye corner is set back";
    EXPECT_GT(z("8.1"), z("9.10")) << "the teeth are behind the lips";
    EXPECT_GT(z("9.10"), z("9.11")) << "the upper incisors close in front of the lower ones";
    EXPECT_GT(z("9.11"), z("6.1")) << "the tongue is behind the teeth";
    EXPECT_GT(z("9.3"), 0.0f);
    EXPECT_LT(z("11.6"), 0.0f);
    // The lip corner is at the lip line's height (neutral face) and the cheek centre at the corner's height.
    EXPECT_NEAR(y("8.3"), 0.5f * (y("2.2") + y("2.3")), 0.004f * headHeight(m));
    EXPECT_NEAR(y("5.1"), y("8.3"), 1e-4f);
    // 3.1 and 3.3 lie halfway between the eye corners.
    EXPECT_NEAR(landmarkOf(m, "3.1").position.x,
                0.5f * (landmarkOf(m, "3.7").position.x + landmarkOf(m, "3.11").position.x), 1e-4f);
}

TEST(FaceGenerator, VariantsChangeProportionsButNotStructure)
{
    FaceOptions o;
    o.targetVertices = 8000;
    const FaceModel a = generateFace(o);
    o.variant = 1;
    const FaceModel b = generateFace(o);
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
    for (std::size_t i = 0; i < a.surfaces.size(); ++i)
        EXPECT_EQ(a.surfaces[i].name, b.surfaces[i].name);
    ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
    const auto width = [](const FaceModel& m) { return m.landmark("8.3")->position.x - m.landmark("8.4")->position.x; };
    const auto eyes = [](const FaceModel& m) { return m.landmark("3.5")->position.x - m.landmark("3.6")->position.x; };
    const auto nose = [](const FaceModel& m) { return m.landmark("9.3")->position.z - m.landmark("9.15")->position.z; };
    EXPECT_TRUE(std::abs(width(a) - width(b)) > 1e-4f || std::abs(eyes(a) - eyes(b)) > 1e-4f ||
                std::abs(nose(a) - nose(b)) > 1e-4f);
    EXPECT_NE(a.surfaces[0].positions[100], b.surfaces[0].positions[100]);
    // Several variants keep every landmark and a sane mouth.
    for (int v : {2, 3, -7, 123456}) {
        o.variant = v;
        const FaceModel c = generateFace(o);
        EXPECT_EQ(c.landmarks.size(), a.landmarks.size()) << v;
        EXPECT_GT(c.landmark("8.3")->position.x, 0.0f) << v;
        EXPECT_GT(c.landmark("8.1")->position.y, c.landmark("8.2")->position.y) << v;
        EXPECT_GT(c.landmark("9.3")->position.z, c.landmark("8.1")->position.z) << v;
    }
}

TEST(FaceGenerator, IsDeterministic)
{
    FaceOptions o;
    o.targetVertices = 6000;
    o.variant = 4;
    const FaceModel a = generateFace(o);
    const FaceModel b = generateFace(o);
    ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
    for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
        EXPECT_EQ(a.surfaces[i].positions, b.surfaces[i].positions);
        EXPECT_EQ(a.surfaces[i].faces, b.surfaces[i].faces);
    }
    std::ostringstream ta, tb;
    writeVrml(a, ta);
    writeVrml(b, tb);
    EXPECT_EQ(ta.str(), tb.str());
}

TEST(FaceGenerator, ScaleAndPoseMoveEverythingTogether)
{
    FaceOptions o;
    o.targetVertices = 4000;
    const FaceModel a = generateFace(o);
    o.scale = 2.0f;
    o.rotationDegrees = {0.0f, 90.0f, 0.0f};
    const FaceModel b = generateFace(o);
    EXPECT_NEAR(glm::length(b.landmark("9.3")->position - b.landmark("11.6")->position),
                2.0f * glm::length(a.landmark("9.3")->position - a.landmark("11.6")->position), 1e-4f);
    // Turned 90 degrees about y, the gaze (+z) now points along +x.
    const glm::vec3 gaze = b.landmark("9.3")->position - b.landmark("11.6")->position;
    EXPECT_GT(gaze.x, 0.9f * glm::length(gaze));
    for (const Landmark& l : b.landmarks)
        EXPECT_LT(glm::length(vertexOf(b, l) - l.position), 0.03f * 0.5f) << l.id;
}

TEST(FaceGenerator, OptionsDropNormalsAndTextureCoordinates)
{
    FaceOptions o;
    o.targetVertices = 3000;
    o.normals = false;
    o.texCoords = false;
    const FaceModel m = generateFace(o);
    for (const FaceSurface& s : m.surfaces) {
        EXPECT_TRUE(s.normals.empty());
        EXPECT_TRUE(s.texCoords.empty());
        EXPECT_TRUE(s.texCoordFaces.empty());
    }
    std::ostringstream text;
    writeVrml(m, text);
    EXPECT_EQ(text.str().find("normal Normal"), std::string::npos);
    EXPECT_EQ(text.str().find("texCoord "), std::string::npos);
    EXPECT_EQ(text.str().find("texCoordIndex"), std::string::npos);
}

TEST(FaceGenerator, TinyTargetsStillGiveACompleteHead)
{
    FaceOptions o;
    o.targetVertices = 100;
    const FaceModel m = generateFace(o);
    EXPECT_EQ(m.surfaces.size(), 7u);
    EXPECT_EQ(m.landmarks.size(), referenceFace().landmarks.size());
    EXPECT_GT(m.vertexCount(), 300u);
}

TEST(FaceGenerator, SkinUnwrapHasNoFaceAcrossTheSeam)
{
    const FaceSurface& skin = referenceFace().surfaces[0];
    ASSERT_FALSE(skin.texCoordFaces.empty());
    for (const std::vector<std::uint32_t>& t : skin.texCoordFaces) {
        float lo = 1e9f, hi = -1e9f;
        for (std::uint32_t i : t) {
            lo = std::min(lo, skin.texCoords[i].x);
            hi = std::max(hi, skin.texCoords[i].x);
        }
        ASSERT_LT(hi - lo, 0.25f);
    }
}

TEST(VrmlWriter, WritesAnExporterStyleFile)
{
    FaceOptions o;
    o.targetVertices = 2000;
    const FaceModel m = generateFace(o);
    std::ostringstream out;
    writeVrml(m, out);
    const std::string text = out.str();
    ASSERT_EQ(text.rfind("#VRML V2.0 utf8\n", 0), 0u);
    EXPECT_EQ(text.substr(16, text.find('\n', 16) - 16), generatorStamp(o));
    for (const FaceSurface& s : m.surfaces) {
        EXPECT_NE(text.find("DEF " + s.name + " Transform {"), std::string::npos) << s.name;
        EXPECT_NE(text.find("geometry DEF " + s.name + "-FACES IndexedFaceSet {"), std::string::npos) << s.name;
    }
    for (const char* field :
         {"coordIndex [", "normalIndex [", "texCoordIndex [", "creaseAngle", "diffuseColor", "normalPerVertex TRUE"})
        EXPECT_NE(text.find(field), std::string::npos) << field;

    // The skin's points read back within 6 significant digits.
    const std::size_t start = text.find("[", text.find("DEF Skin-COORD")) + 1;
    const char* p = text.data() + start;
    const char* end = text.data() + text.size();
    const std::vector<glm::vec3>& points = m.surfaces[0].positions;
    for (std::size_t i = 0; i < std::min<std::size_t>(points.size(), 500); ++i) {
        for (int c = 0; c < 3; ++c) {
            while (p < end && (*p == ' ' || *p == '\n' || *p == ','))
                ++p;
            float v = 0.0f;
            const auto r = std::from_chars(p, end, v);
            ASSERT_EQ(r.ec, std::errc()) << "point " << i;
            p = r.ptr;
            EXPECT_NEAR(v, points[i][c], 1e-5f * std::max(1.0f, std::abs(points[i][c])) + 1e-9f);
        }
    }
}

TEST(VrmlWriter, NumbersUseSixSignificantDigits)
{
    FaceModel m;
    FaceSurface s;
    s.name = "Probe";
    s.positions = {{0.123456789f, -1234567.0f, 1.5e-7f}, {-0.0f, 100.0f, 2.5f}, {0.0001f, 123456.5f, -7.25e12f}};
    s.faces = {{0, 1, 2}};
    m.surfaces.push_back(s);
    std::ostringstream out;
    writeVrml(m, out);
    EXPECT_NE(out.str().find("0.123457 -1.23457e+06 1.5e-07,"), std::string::npos);
    EXPECT_NE(out.str().find("0 100 2.5,"), std::string::npos);
    EXPECT_NE(out.str().find("0.0001 123456 -7.25e+12,"), std::string::npos);
}

TEST(VrmlWriter, WriteFileReportsFailure)
{
    std::string error;
    EXPECT_FALSE(writeVrmlFile(referenceFace(), "/nonexistent-dir/face.wrl", &error));
    EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace fdp::facegen
