#include "clone_fixtures.h"

#include "motion/clone.h"
#include "fdp/surface_kind.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace fdp::motion {
namespace {

using testing::Face;

using testing::source;

CloneResult cloneOnto(const Face& target, bool keepOutside, bool relax = true)
{
    CloneInput in;
    in.sourceModel = &source().face->geometry;
    in.sourcePoints = &source().face->points;
    in.sourceMotion = &source().motion;
    in.targetModel = &target.geometry;
    in.targetPoints = &target.points;
    CloneOptions options;
    options.keepLidsOutsideEyes = keepOutside;
    options.relaxStretch = relax;
    return cloneMotion(in, options);
}

std::vector<int> surfacesOf(const Face& face, SurfaceKind kind)
{
    std::vector<int> out;
    for (std::size_t s = 0; s < face.geometry.size(); ++s)
        if (classifySurfaceName(face.geometry[s].name) == kind)
            out.push_back(int(s));
    return out;
}

glm::vec3 centroid(const Face& face, int s)
{
    glm::vec3 sum(0.0f);
    for (const glm::vec3& p : face.geometry[std::size_t(s)].positions)
        sum += p;
    return sum / float(face.geometry[std::size_t(s)].positions.size());
}

// Where a point is against eye surface `eye` of the neutral face (the lid FAPs 19-22 leave the eyes still).
// Touching: within a fiftieth of the eye's radius of its surface; Beside: the eye is not in the point's direction
// from its centre.
enum class Against { Outside, Touching, Inside, Beside };
using InsideEye = std::function<Against(int eye, const glm::vec3& p)>;

// The moved skin vertices of the lid FAPs at full value inside an eye (the nearer one) and outside it at rest,
// counted over 19-22. Skin inside the eye at rest (sunk into the socket round the eyeball, hidden by it) or touching
// it is not.
int lidVerticesInsideEyes(const Face& face, const MotionSet& motion, const InsideEye& inside)
{
    const std::vector<int> eyes = surfacesOf(face, SurfaceKind::Eye);
    const std::vector<int> skin = surfacesOf(face, SurfaceKind::Skin);
    int count = 0;
    for (int fap = 19; fap <= 22; ++fap) {
        const MorphTarget* t = motion.find(fap);
        EXPECT_NE(t, nullptr) << "FAP " << fap;
        if (!t)
            continue;
        for (const SurfaceDisplacement& d : t->surfaces) {
            if (std::find(skin.begin(), skin.end(), d.surface) == skin.end())
                continue;
            const auto& positions = face.geometry[std::size_t(d.surface)].positions;
            for (std::size_t i = 0; i < d.vertices.size(); ++i) {
                const glm::vec3 p = positions[d.vertices[i]];
                int eye = eyes.front();
                for (int e : eyes)
                    if (glm::length(p - centroid(face, e)) < glm::length(p - centroid(face, eye)))
                        eye = e;
                if (inside(eye, p) == Against::Outside && inside(eye, p + d.offsets[i]) == Against::Inside)
                    ++count;
            }
        }
    }
    return count;
}

// The guide with the front of each eyeball (the half in front of its centre, along the face's forward axis)
// stretched forward by `bulge`: a cornea standing out further than the lids' neutral distance from the centre.
struct BulgingEyes {
    std::unique_ptr<Face> face = testing::generatedFace(0, 9000);
    std::map<int, glm::vec3> centre;
    std::map<int, float> radius;  // of the sphere before the bulge, to its flat facets' middles
    glm::vec3 forward{0.0f};
    float bulge = 1.4f;

    BulgingEyes()
    {
        std::map<FeaturePointId, glm::vec3> points;
        for (const FeaturePoint& p : face->points.points)
            points[p.id()] = face->point(formatFeaturePointId(p.id()).c_str());
        forward = buildFaceFrame(points).frame->forward;
        for (int e : surfacesOf(*face, SurfaceKind::Eye)) {
            const glm::vec3 c = centroid(*face, e);
            float smallest = 1e30f;
            for (const auto& tri : face->triangles[std::size_t(e)]) {
                const auto& pos = face->positions[std::size_t(e)];
                const glm::vec3 n = glm::normalize(glm::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]));
                smallest = std::min(smallest, std::abs(glm::dot(pos[tri[0]] - c, n)));
            }
            centre[e] = c;
            radius[e] = smallest;
            for (glm::vec3& p : face->positions[std::size_t(e)]) {
                const float ahead = glm::dot(p - c, forward);
                if (ahead > 0.0f)
                    p += (bulge - 1.0f) * ahead * forward;
            }
        }
        face->rebuildGeometry();
    }

    // Inside the stretched sphere: its point taken back before the stretch is inside the sphere's facets.
    Against inside(int eye, const glm::vec3& p) const
    {
        glm::vec3 q = p - centre.at(eye);
        const float ahead = glm::dot(q, forward);
        if (ahead > 0.0f)
            q -= (1.0f - 1.0f / bulge) * ahead * forward;
        const float r = radius.at(eye), d = glm::length(q);
        return d < r ? Against::Inside : d < 1.02f * r ? Against::Touching : Against::Outside;
    }
};

TEST(EyeClearance, OntoBulgingEyesTheClosedLidsStayOutsideTheEyes)
{
    const BulgingEyes target;
    const auto inside = [&](int eye, const glm::vec3& p) { return target.inside(eye, p); };
    const CloneResult raw = cloneOnto(*target.face, false);
    ASSERT_FALSE(raw.motion.empty());
    // Without the step the guide's lids, turning at their distance from the centre, cut the bulge (not everywhere:
    // the morph through the pupils, which the bulge moved forward, carries some of it onto the lids).
    EXPECT_GE(lidVerticesInsideEyes(*target.face, raw.motion, inside), 4);
    const CloneResult kept = cloneOnto(*target.face, true);
    EXPECT_EQ(lidVerticesInsideEyes(*target.face, kept.motion, inside), 0);
    // Only the lid FAPs change, and only round the eyes (seen without the relaxation, which spreads a change).
    const CloneResult rawOnly = cloneOnto(*target.face, false, false), keptOnly = cloneOnto(*target.face, true, false);
    int changed = 0;
    float farthest = 0.0f;
    for (const MorphTarget& t : rawOnly.motion.targets) {
        const MorphTarget* k = keptOnly.motion.find(t.fap);
        ASSERT_NE(k, nullptr);
        const auto a = testing::dense(t, target.face->geometry), b = testing::dense(*k, target.face->geometry);
        for (std::size_t s = 0; s < a.size(); ++s)
            for (std::size_t v = 0; v < a[s].size(); ++v) {
                if (a[s][v] == b[s][v])
                    continue;
                ++changed;
                EXPECT_TRUE(t.fap == 19 || t.fap == 20 || t.fap == 21 || t.fap == 22 || t.fap == 25 || t.fap == 26)
                    << "FAP " << t.fap;
                float nearest = 1e30f;
                for (const auto& [e, c] : target.centre)
                    nearest =
                        std::min(nearest, glm::length(target.face->geometry[s].positions[v] - c) / target.radius.at(e));
                farthest = std::max(farthest, nearest);
            }
    }
    EXPECT_GT(changed, 0);
    EXPECT_LT(farthest, 2.0f) << "eye radii from the nearer eye's centre";
    // The closed lids still meet.
    const glm::vec3 up = target.face->up();
    for (const auto& [fap, top, bottom] : {std::tuple{19, "3.1", "3.3"}, std::tuple{20, "3.2", "3.4"}}) {
        const FeaturePoint* p = target.face->points.find(*parseFeaturePointId(top));
        const glm::vec3 offset = testing::dense(*kept.motion.find(fap),
                                                target.face->geometry)[std::size_t(p->surface)][std::size_t(p->vertex)];
        const float irisd = glm::length(target.face->point(top) - target.face->point(bottom));
        EXPECT_LT(std::abs(glm::dot(target.face->point(top) + offset - target.face->point(bottom), up)), 0.05f * irisd)
            << "FAP " << fap;
    }
}

// Inside a mesh eye, judged from its vertices: nearer its centre than the farthest of its vertices within a
// narrow cone round the point's direction (less a tolerance for the facets between them).
Against insideByVertices(const Face& face, int eye, const glm::vec3& p)
{
    const glm::vec3 c = centroid(face, eye);
    const glm::vec3 u = glm::normalize(p - c);
    float outer = 0.0f, mean = 0.0f;
    for (const glm::vec3& v : face.geometry[std::size_t(eye)].positions) {
        mean += glm::length(v - c) / float(face.geometry[std::size_t(eye)].positions.size());
        if (glm::dot(glm::normalize(v - c), u) > std::cos(3.0f * 3.14159265f / 180.0f))
            outer = std::max(outer, glm::dot(v - c, u));
    }
    if (outer == 0.0f)
        return Against::Beside;
    const float d = glm::length(p - c);
    return d < outer - 0.02f * mean ? Against::Inside : d < outer + 0.02f * mean ? Against::Touching : Against::Outside;
}

TEST(EyeClearance, OnTheRealisticHeadNoClosedLidIsInsideItsEye)
{
    const auto head = testing::realisticHead();
    if (!head)
        GTEST_SKIP() << testing::headPath() << " is absent";
    ASSERT_EQ(surfacesOf(*head, SurfaceKind::Eye).size(), 2u);
    const auto inside = [&](int eye, const glm::vec3& p) { return insideByVertices(*head, eye, p); };
    const CloneResult raw = cloneOnto(*head, false);
    const CloneResult kept = cloneOnto(*head, true);
    ASSERT_FALSE(kept.motion.empty());
    std::cout << "lid vertices inside an eye at 19-22: " << lidVerticesInsideEyes(*head, raw.motion, inside)
              << " without the step, " << lidVerticesInsideEyes(*head, kept.motion, inside) << " with it\n";
    EXPECT_EQ(lidVerticesInsideEyes(*head, kept.motion, inside), 0);
}

}  // namespace
}  // namespace fdp::motion

namespace fdp::motion {
namespace {

TEST(EyeClearance, OnTheRealisticHeadTheLashesFollowThePushedLid)
{
    const auto head = testing::realisticHead();
    if (!head)
        GTEST_SKIP() << testing::headPath() << " is absent";
    const int lashes = head->surface("eyelashes"), skin = head->surface("skin");
    ASSERT_GE(lashes, 0);
    ASSERT_GE(skin, 0);
    const CloneResult raw = cloneOnto(*head, false, false), kept = cloneOnto(*head, true, false);
    const auto before = testing::dense(*raw.motion.find(19), head->geometry);
    const auto after = testing::dense(*kept.motion.find(19), head->geometry);
    const auto& lashPositions = head->geometry[std::size_t(lashes)].positions;
    const auto& skinPositions = head->geometry[std::size_t(skin)].positions;
    int followed = 0;
    for (std::size_t v = 0; v < lashPositions.size(); ++v) {
        if (before[std::size_t(lashes)][v] == glm::vec3(0.0f))
            continue;
        // The moved skin vertex nearest the lash's vertex at rest: the lash takes the same change.
        std::size_t nearest = 0;
        float best = 1e30f;
        for (std::size_t u = 0; u < skinPositions.size(); ++u)
            if (before[std::size_t(skin)][u] != glm::vec3(0.0f) &&
                glm::length(skinPositions[u] - lashPositions[v]) < best) {
                best = glm::length(skinPositions[u] - lashPositions[v]);
                nearest = u;
            }
        const glm::vec3 lidChange = after[std::size_t(skin)][nearest] - before[std::size_t(skin)][nearest];
        const glm::vec3 lashChange = after[std::size_t(lashes)][v] - before[std::size_t(lashes)][v];
        if (lidChange != glm::vec3(0.0f) && best < 0.007f) {  // within half an eye radius
            EXPECT_LT(glm::length(lashChange - lidChange), 1e-6f) << "lash vertex " << v;
            ++followed;
        }
    }
    EXPECT_GT(followed, 0);
}

}  // namespace
}  // namespace fdp::motion
