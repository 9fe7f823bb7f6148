// The generated face's MPEG-4 motion (facegen/face_motion.h): every expressible FAP, each moving its point by its
// full value in the face's own FAP units, without tearing the skin, with the lids meeting, the lips not crossing
// and the jaw carrying the lower teeth and the tongue; on several variants and on a turned, scaled face.
#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "facegen/face_motion.h"
#include "motion/fap_table.h"
#include "motion/fap_units.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>

namespace fdp::facegen {
namespace {

using motion::FapInfo;
using motion::MorphTarget;
using motion::MotionSet;

struct Case {
    FaceModel model;
    MotionSet motion;
    motion::FapUnits units;
    glm::mat3 pose{1.0f};  // neutral axes to the model's (FaceOptions::rotationDegrees: x, then y, then z)
};

glm::mat3 poseOf(const glm::vec3& degrees)
{
    const glm::vec3 r = degrees * (std::numbers::pi_v<float> / 180.0f);
    const glm::mat3 rx{{1, 0, 0}, {0, std::cos(r.x), std::sin(r.x)}, {0, -std::sin(r.x), std::cos(r.x)}};
    const glm::mat3 ry{{std::cos(r.y), 0, -std::sin(r.y)}, {0, 1, 0}, {std::sin(r.y), 0, std::cos(r.y)}};
    const glm::mat3 rz{{std::cos(r.z), std::sin(r.z), 0}, {-std::sin(r.z), std::cos(r.z), 0}, {0, 0, 1}};
    return rz * ry * rx;
}

FaceOptions options(int variant, std::size_t vertices = 6000)
{
    FaceOptions o;
    o.variant = variant;
    o.targetVertices = vertices;
    o.normals = false;
    return o;
}

FaceOptions turnedOptions()
{
    FaceOptions o = options(2);
    o.scale = 3.5f;
    o.rotationDegrees = {20.0f, -35.0f, 10.0f};
    return o;
}

// Variants 0..4 and one turned, scaled face, made once.
const std::vector<Case>& cases()
{
    static const std::vector<Case> all = [] {
        std::vector<Case> out;
        std::vector<FaceOptions> list;
        for (int v = 0; v <= 4; ++v)
            list.push_back(options(v));
        list.push_back(turnedOptions());
        for (const FaceOptions& o : list) {
            Case c;
            c.model = generateFace(o);
            c.motion = generateMotion(c.model);
            c.units = motion::measureFapUnits(toFdpFile(c.model, "face"));
            c.pose = poseOf(o.rotationDegrees);
            out.push_back(std::move(c));
        }
        return out;
    }();
    return all;
}

std::string name(const Case& c)
{
    return "variant " + std::to_string(c.model.options.variant) + (c.model.options.scale != 1.0f ? " turned" : "");
}

// Every surface posed at one FAP's full value.
std::vector<std::vector<glm::vec3>> posed(const Case& c, const MorphTarget& t)
{
    std::vector<std::vector<glm::vec3>> out;
    for (const FaceSurface& s : c.model.surfaces)
        out.push_back(s.positions);
    motion::Pose pose;
    if (t.fap != 0)
        pose[t.fap] = t.value;
    motion::addPose(c.motion, pose, out);
    return out;
}

glm::vec3 offsetOf(const MorphTarget& t, int surface, std::uint32_t vertex)
{
    for (const motion::SurfaceDisplacement& d : t.surfaces)
        if (d.surface == surface) {
            const auto it = std::lower_bound(d.vertices.begin(), d.vertices.end(), vertex);
            if (it != d.vertices.end() && *it == vertex)
                return d.offsets[std::size_t(it - d.vertices.begin())];
        }
    return glm::vec3(0.0f);
}

glm::vec3 at(const Case& c, const std::vector<std::vector<glm::vec3>>& positions, const std::string& id)
{
    const Landmark* l = c.model.landmark(id);
    return positions[std::size_t(l->surface)][std::size_t(l->vertex)];
}

double headHeight(const Case& c) { return 0.25 * c.model.options.scale; }

TEST(FaceMotion, EveryExpressibleFapIsThereAtItsFullValue)
{
    const std::vector<int> missing = unexpressedFaps();
    for (const Case& c : cases()) {
        EXPECT_EQ(c.motion.surfaces.size(), c.model.surfaces.size());
        for (const FapInfo& f : motion::lowLevelFaps()) {
            const bool expected = std::find(missing.begin(), missing.end(), f.number) == missing.end();
            const MorphTarget* t = c.motion.find(f.number);
            EXPECT_EQ(t != nullptr, expected) << name(c) << " FAP " << f.number << " " << f.name;
            if (t) {
                EXPECT_EQ(t->value, f.fullValue) << name(c) << " FAP " << f.number;
            }
        }
    }
}

// The centre of an eyeball (the mean of its vertices sits a little forward of it, for the cornea; its bounding
// box's middle does not).
glm::vec3 boxCentre(const std::vector<glm::vec3>& ps)
{
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : ps) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return 0.5f * (lo + hi);
}

float angleBetween(const glm::vec3& a, const glm::vec3& b)
{
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

// A rotation FAP's angle as it shows on the model: the turn of a vector between two points it moves.
float shownAngle(const Case& c, const MorphTarget& t, const FapInfo& f)
{
    const std::vector<std::vector<glm::vec3>> p = posed(c, t);
    const auto turn = [&](const glm::vec3& a0, const glm::vec3& b0, const glm::vec3& a1, const glm::vec3& b1) {
        return angleBetween(b0 - a0, b1 - a1);
    };
    const std::vector<std::vector<glm::vec3>> rest = posed(c, MorphTarget{});
    const auto neutral = [&](const std::string& id) { return at(c, rest, id); };
    if (f.group == motion::FapGroup::Eyes) {
        const int eye = f.point == "3.5" ? 1 : 2;
        const glm::vec3 centre = boxCentre(c.model.surfaces[std::size_t(eye)].positions);
        return angleBetween(neutral(std::string(f.point)) - centre, at(c, p, std::string(f.point)) - centre);
    }
    if (f.number == 48)
        return turn(neutral("9.3"), neutral("11.4"), at(c, p, "9.3"), at(c, p, "11.4"));
    if (f.number == 47) {
        // About the dorsum's midline through 6.2, along the tongue.
        const glm::vec3 along = c.pose * glm::vec3(0, 0, 1);
        const glm::vec3 axisPoint = neutral("6.2") + glm::dot(neutral("6.3") - neutral("6.2"), along) * along;
        return angleBetween(neutral("6.3") - axisPoint, at(c, p, "6.3") - axisPoint);
    }
    return turn(neutral("3.6"), neutral("3.5"), at(c, p, "3.6"), at(c, p, "3.5"));
}

TEST(FaceMotion, EachFapMovesItsPointByItsFullValueAlongItsDirection)
{
    for (const Case& c : cases()) {
        for (const MorphTarget& t : c.motion.targets) {
            const FapInfo& f = *motion::findFap(t.fap);
            if (f.rotation) {
                const float expected = std::abs(float(double(f.fullValue) * c.units.au));
                EXPECT_NEAR(shownAngle(c, t, f), expected, 0.03f * expected) << name(c) << " FAP " << f.name;
                continue;
            }
            const Landmark* l = c.model.landmark(std::string(f.point));
            ASSERT_NE(l, nullptr);
            const glm::vec3 o = offsetOf(t, l->surface, std::uint32_t(l->vertex));
            const double amount = double(f.fullValue) * c.units.of(f.unit);
            const glm::vec3 dir = c.pose * f.direction;
            const double along = glm::dot(o, dir);
            EXPECT_NEAR(along, amount, 0.03 * std::abs(amount)) << name(c) << " FAP " << f.name;
            // The jaw turns about its hinge, so the chin also goes back, and the lids turn about the eyeballs'
            // centres; everything else moves straight.
            const double across = glm::length(o - float(along) * dir);
            const double turning = f.number == 3 ? 1.5 : (f.number >= 19 && f.number <= 22 ? 0.6 : 0.15);
            EXPECT_LT(across, turning * std::abs(amount)) << name(c) << " FAP " << f.name;
        }
    }
}

// Triangles of the skin's polygons (fans), ears included.
std::vector<std::array<std::uint32_t, 3>> skinTriangles(const Case& c)
{
    std::vector<std::array<std::uint32_t, 3>> out;
    for (const std::vector<std::uint32_t>& f : c.model.surfaces[0].faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            out.push_back({f[0], f[k], f[k + 1]});
    return out;
}

float longestEdge(const std::vector<glm::vec3>& p, const std::array<std::uint32_t, 3>& t)
{
    return std::max(
        {glm::distance(p[t[0]], p[t[1]]), glm::distance(p[t[1]], p[t[2]]), glm::distance(p[t[2]], p[t[0]])});
}

TEST(FaceMotion, NoSkinTriangleStretchesMoreThanThreeTimesAtAnyFullValue)
{
    for (const Case& c : cases()) {
        const std::vector<std::array<std::uint32_t, 3>> triangles = skinTriangles(c);
        const std::vector<glm::vec3>& rest = c.model.surfaces[0].positions;
        for (const MorphTarget& t : c.motion.targets) {
            const std::vector<glm::vec3> p = posed(c, t)[0];
            float worst = 0.0f;
            std::size_t worstTriangle = 0;
            for (std::size_t i = 0; i < triangles.size(); ++i) {
                const float ratio = longestEdge(p, triangles[i]) / std::max(longestEdge(rest, triangles[i]), 1e-12f);
                if (ratio > worst) {
                    worst = ratio;
                    worstTriangle = i;
                }
            }
            EXPECT_LT(worst, 3.0f) << name(c) << " FAP " << motion::findFap(t.fap)->name << " at skin vertex "
                                   << triangles[worstTriangle][0];
        }
    }
}

TEST(FaceMotion, ClosedUpperLidsMeetTheLowerLids)
{
    for (const Case& c : cases()) {
        const double irisd0 = 1024.0 * c.units.irisd;
        for (auto [fap, upper, lower] : {std::tuple{19, "3.1", "3.3"}, std::tuple{20, "3.2", "3.4"}}) {
            const MorphTarget* t = c.motion.find(fap);
            ASSERT_NE(t, nullptr);
            const std::vector<std::vector<glm::vec3>> p = posed(c, *t);
            EXPECT_LT(glm::distance(at(c, p, upper), at(c, p, lower)), 0.15 * irisd0) << name(c) << " FAP " << fap;
            // Open, they are an iris apart.
            const std::vector<std::vector<glm::vec3>> rest = posed(c, MorphTarget{});
            EXPECT_GT(glm::distance(at(c, rest, upper), at(c, rest, lower)), 0.8 * irisd0);
        }
    }
}

TEST(FaceMotion, LidsSlideOverTheEyeballAtTheirOwnDistanceFromItsCentre)
{
    for (const Case& c : cases()) {
        // Closing, and following the eyeball's look down (pitch).
        for (auto [fap, eye] : {std::pair{19, 1}, std::pair{20, 2}, std::pair{21, 1}, std::pair{22, 2},
                                std::pair{25, 1}, std::pair{26, 2}}) {
            // The eyeball's centre: the middle of its equator, its back pole a radius behind (the cornea bulges
            // in front, so the middle of its box is a little forward). The rings miss the equator slightly, so
            // the radius is a little short: distances are kept to 1% of it (a lid is 15% of it thick).
            const std::vector<glm::vec3>& ball = c.model.surfaces[std::size_t(eye)].positions;
            const glm::vec3 inBall = glm::transpose(c.pose) * boxCentre(ball);
            float back = 1e30f, radius = 0.0f;
            for (const glm::vec3& p : ball) {
                const glm::vec3 q = glm::transpose(c.pose) * p;
                back = std::min(back, q.z);
                radius = std::max(radius, std::abs(q.x - inBall.x));
            }
            const glm::vec3 centre = c.pose * glm::vec3(inBall.x, inBall.y, back + radius);
            const MorphTarget* t = c.motion.find(fap);
            ASSERT_NE(t, nullptr);
            ASSERT_FALSE(t->surfaces.empty());
            const motion::SurfaceDisplacement& d = t->surfaces[0];
            ASSERT_EQ(d.surface, 0);
            const std::vector<glm::vec3>& skin = c.model.surfaces[0].positions;
            for (std::size_t i = 0; i < d.vertices.size(); ++i) {
                const glm::vec3& p = skin[d.vertices[i]];
                ASSERT_NEAR(glm::distance(p + d.offsets[i], centre), glm::distance(p, centre), 1e-2f * radius)
                    << name(c) << " FAP " << fap << " skin vertex " << d.vertices[i];
            }
            // The upper lid goes down, whether closing or looking down.
            const Landmark* lid = c.model.landmark(eye == 1 ? "3.1" : "3.2");
            if (fap != 21 && fap != 22) {
                EXPECT_LT(glm::dot(offsetOf(*t, 0, std::uint32_t(lid->vertex)), c.pose * glm::vec3(0, 1, 0)),
                          -0.1f * radius)
                    << name(c) << " FAP " << fap;
            }
        }
    }
}

TEST(FaceMotion, TheLipsNeverCrossAtAnyFullValue)
{
    for (const Case& c : cases()) {
        const glm::vec3 up = c.pose * glm::vec3(0, 1, 0);
        const double slack = 0.05 * 1024.0 * c.units.mns;
        for (const MorphTarget& t : c.motion.targets) {
            const std::vector<std::vector<glm::vec3>> p = posed(c, t);
            for (auto [upper, lower] : {std::pair{"2.2", "2.3"}, std::pair{"2.6", "2.8"}, std::pair{"2.7", "2.9"}})
                EXPECT_GT(glm::dot(at(c, p, upper) - at(c, p, lower), up), -slack)
                    << name(c) << " FAP " << motion::findFap(t.fap)->name << ": " << upper << " under " << lower;
        }
    }
}

TEST(FaceMotion, TheJawCarriesTheLowerTeethAndTongueRigidlyButNotTheUpperTeeth)
{
    for (const Case& c : cases()) {
        const MorphTarget* open = c.motion.find(3);
        ASSERT_NE(open, nullptr);
        const std::vector<std::vector<glm::vec3>> p = posed(c, *open);
        const double drop = 1024.0 * c.units.mns;
        for (int surface : {4, 5}) {
            const std::vector<glm::vec3>& rest = c.model.surfaces[std::size_t(surface)].positions;
            // Rigid: distances to the chin (2.1, which the jaw carries exactly) and within the part kept.
            const glm::vec3 chin0 = at(c, posed(c, MorphTarget{}), "2.1");
            const glm::vec3 chin1 = at(c, p, "2.1");
            for (std::size_t v = 0; v < rest.size(); v += 7) {
                EXPECT_NEAR(glm::distance(p[std::size_t(surface)][v], chin1), glm::distance(rest[v], chin0),
                            1e-4 * headHeight(c))
                    << name(c) << " surface " << surface << " vertex " << v;
                EXPECT_GT(glm::distance(p[std::size_t(surface)][v], rest[v]), 0.3 * drop);
            }
        }
        for (const motion::SurfaceDisplacement& d : open->surfaces)
            EXPECT_TRUE(d.surface != 3 && d.surface != 1 && d.surface != 2 && d.surface != 6)
                << name(c) << ": open_jaw moves surface " << d.surface;
        // The upper lip stays.
        EXPECT_LT(glm::length(offsetOf(*open, 0, std::uint32_t(c.model.landmark("2.2")->vertex))), 0.02 * drop);
        EXPECT_LT(glm::length(offsetOf(*open, 0, std::uint32_t(c.model.landmark("8.1")->vertex))), 0.02 * drop);
    }
}

TEST(FaceMotion, LipFapsMoveOnlyTheirOwnLip)
{
    for (const Case& c : cases()) {
        for (const MorphTarget& t : c.motion.targets) {
            const FapInfo& f = *motion::findFap(t.fap);
            if (f.group != motion::FapGroup::Lips || f.point == "2.4" || f.point == "2.5" || f.point == "8.3" ||
                f.point == "8.4")
                continue;
            const SkinPart own = c.model.landmark(std::string(f.point))->id == "2.3" || f.point == "2.8" ||
                                         f.point == "2.9" || f.point == "8.2" || f.point == "8.7" || f.point == "8.8"
                                     ? SkinPart::Lower
                                     : SkinPart::Upper;
            for (const motion::SurfaceDisplacement& d : t.surfaces) {
                ASSERT_EQ(d.surface, 0) << name(c) << " " << f.name;
                for (std::uint32_t v : d.vertices)
                    ASSERT_EQ(c.model.skinParts[v], own) << name(c) << " " << f.name << " moves skin vertex " << v;
            }
        }
    }
}

// The skin's open edges (the neck's cut; the ears are closed but for their buried roots).
std::set<std::uint32_t> openEdgeVertices(const FaceModel& m)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const std::vector<std::uint32_t>& f : m.surfaces[0].faces)
        for (std::size_t k = 0; k < f.size(); ++k) {
            const std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    std::set<std::uint32_t> out;
    const glm::vec3 mouth = m.surfaces[0].positions[std::size_t(m.landmark("2.2")->vertex)];
    const float far = 0.3f * 0.25f * m.options.scale;  // from the mouth's cut
    for (const auto& [edge, n] : uses)
        if (n == 1 && m.skinParts[edge.first] != SkinPart::LeftEar && m.skinParts[edge.first] != SkinPart::RightEar &&
            glm::distance(m.surfaces[0].positions[edge.first], mouth) > far) {
            out.insert(edge.first);
            out.insert(edge.second);
        }
    return out;
}

TEST(FaceMotion, HeadTurnsKeepTheNecksCutAndMoveTheWholeHead)
{
    const Case& c = cases()[0];
    const std::set<std::uint32_t> cut = openEdgeVertices(c.model);
    ASSERT_GT(cut.size(), 20u);
    for (int fap : {48, 49, 50}) {
        const MorphTarget* t = c.motion.find(fap);
        ASSERT_NE(t, nullptr);
        for (std::uint32_t v : cut)
            EXPECT_EQ(glm::length(offsetOf(*t, 0, v)), 0.0f) << "FAP " << fap << " moves the cut at " << v;
        std::size_t surfaces = 0;
        for (const motion::SurfaceDisplacement& d : t->surfaces)
            surfaces += d.vertices.empty() ? 0 : 1;
        EXPECT_EQ(surfaces, c.model.surfaces.size()) << "FAP " << fap;
    }
}

TEST(FaceMotion, SmallFapsAreSparse)
{
    for (const Case& c : cases())
        for (int fap : {21, 41, 61, 63, 65, 43}) {
            const MorphTarget* t = c.motion.find(fap);
            ASSERT_NE(t, nullptr);
            std::size_t moved = 0;
            for (const motion::SurfaceDisplacement& d : t->surfaces)
                moved += d.vertices.size();
            EXPECT_LT(moved, c.model.vertexCount() / 10) << name(c) << " FAP " << fap;
            EXPECT_GT(moved, 0u);
        }
}

TEST(FaceMotion, ATurnedScaledFaceGetsTheSameMotionTurnedAndScaled)
{
    const FaceModel neutralFace = generateFace(options(2));
    const MotionSet neutral = generateMotion(neutralFace);
    const Case& turned = cases().back();
    ASSERT_EQ(neutral.targets.size(), turned.motion.targets.size());
    const float scale = turned.model.options.scale;
    for (const MorphTarget& t : neutral.targets) {
        const MorphTarget* u = turned.motion.find(t.fap);
        ASSERT_NE(u, nullptr);
        float largest = 0.0f;
        for (const motion::SurfaceDisplacement& d : t.surfaces)
            for (const glm::vec3& o : d.offsets)
                largest = std::max(largest, glm::length(o));
        for (const Landmark& l : neutralFace.landmarks) {
            const glm::vec3 expected = scale * (turned.pose * offsetOf(t, l.surface, std::uint32_t(l.vertex)));
            const glm::vec3 got = offsetOf(*u, l.surface, std::uint32_t(l.vertex));
            EXPECT_LT(glm::distance(got, expected), 0.01f * scale * largest)
                << "FAP " << motion::findFap(t.fap)->name << " at " << l.id;
        }
    }
}

TEST(FaceMotion, TheSameOptionsGiveTheSameMotion)
{
    const FaceModel face = generateFace(options(3, 30000));
    const MotionSet a = generateMotion(face);
    const MotionSet b = generateMotion(generateFace(options(3, 30000)));
    ASSERT_EQ(a.targets.size(), b.targets.size());
    for (std::size_t i = 0; i < a.targets.size(); ++i) {
        ASSERT_EQ(a.targets[i].surfaces.size(), b.targets[i].surfaces.size());
        for (std::size_t s = 0; s < a.targets[i].surfaces.size(); ++s) {
            EXPECT_EQ(a.targets[i].surfaces[s].vertices, b.targets[i].surfaces[s].vertices);
            EXPECT_TRUE(a.targets[i].surfaces[s].offsets == b.targets[i].surfaces[s].offsets);
        }
    }
}

TEST(FaceMotion, AModelWithoutItsSkinPartsGetsNoMotion)
{
    FaceModel face = generateFace(options(0, 2000));
    face.skinParts.clear();
    EXPECT_TRUE(generateMotion(face).empty());
}

}  // namespace
}  // namespace fdp::facegen
