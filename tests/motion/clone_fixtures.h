#pragma once

// Faces for the cloning and motion-check tests: generated faces (with triangles, as a VRML scene has them, and
// their true points), the realistic head when ../shared/data has it, and a synthetic source motion: smooth
// analytic morph targets on a generated face for a few FAPs of every kind (the jaw with the lips apart, an
// eyelid, a lip corner, a brow, an eyeball turn, the head's pitch).

#include "facegen/face_fdp.h"
#include "facegen/face_generator.h"
#include "fdp/face_frame.h"
#include "fdp/fdp_file.h"
#include "fdp/lip_classification.h"
#include "fdp/model_geometry.h"
#include "motion/fap_table.h"
#include "motion/motion_set.h"
#include "vrml/loader.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fdp::motion::testing {

// A model with its geometry view and points; positions owned here (generated) or by the scene (loaded).
struct Face {
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<std::string> names;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
    std::optional<vrml::Scene> scene;
    ModelGeometry geometry;
    FdpFile points;

    Face() = default;
    Face(const Face&) = delete;

    glm::vec3 point(const char* id) const
    {
        const FeaturePoint* p = points.find(*parseFeaturePointId(id));
        return geometry[std::size_t(p->surface)].positions[std::size_t(p->vertex)];
    }
    int surface(const std::string& name) const
    {
        for (std::size_t s = 0; s < geometry.size(); ++s)
            if (geometry[s].name == name)
                return int(s);
        return -1;
    }
    float mouthWidth() const { return glm::length(point("8.3") - point("8.4")); }
    glm::vec3 up() const
    {
        std::map<FeaturePointId, glm::vec3> map;
        for (const FeaturePoint& p : points.points)
            map[p.id()] = geometry[std::size_t(p.surface)].positions[std::size_t(p.vertex)];
        return buildFaceFrame(map).frame->up;
    }
    void rebuildGeometry()
    {
        geometry.clear();
        for (std::size_t s = 0; s < positions.size(); ++s)
            geometry.push_back({names[s], positions[s], TriangleView::of(triangles[s])});
    }
};

// `linear` is applied to every position and point after generation (a turn and a non-uniform scale).
inline std::unique_ptr<Face> generatedFace(int variant, std::size_t vertices, const glm::mat3& linear = glm::mat3(1))
{
    facegen::FaceOptions options;
    options.variant = variant;
    options.targetVertices = vertices;
    options.normals = false;
    options.texCoords = false;
    facegen::FaceModel model = facegen::generateFace(options);
    auto face = std::make_unique<Face>();
    for (facegen::FaceSurface& s : model.surfaces) {
        for (glm::vec3& p : s.positions)
            p = linear * p;
        face->names.push_back(s.name);
        face->positions.push_back(s.positions);
        auto& tris = face->triangles.emplace_back();
        for (const std::vector<std::uint32_t>& f : s.faces)
            for (std::size_t k = 2; k < f.size(); ++k)
                tris.push_back({f[0], f[k - 1], f[k]});
    }
    for (facegen::Landmark& l : model.landmarks)
        l.position = linear * l.position;
    face->points = facegen::toFdpFile(model, "face");
    face->rebuildGeometry();
    return face;
}

inline const std::string& headPath()
{
    static const std::string path = std::string(FDP_SHARED_DATA_DIR) + "/makehuman-head.wrl";
    return path;
}

// Null when the head or its truth is absent.
inline std::unique_ptr<Face> realisticHead()
{
    if (!std::filesystem::exists(headPath()))
        return nullptr;
    vrml::LoadResult loaded = vrml::loadFile(headPath());
    const ReadResult truth = readFdpFile(std::string(FDP_TEST_DATA_DIR) + "/fdp/makehuman-head-truth.fdp");
    if (!loaded.ok() || !truth.loaded)
        return nullptr;
    auto face = std::make_unique<Face>();
    face->scene = std::move(loaded.scene);
    face->geometry = geometryOf(*face->scene);
    face->points = truth.file;
    return face;
}

inline float smoothstep(float e0, float e1, float x)
{
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

inline glm::vec3 rotate(const glm::vec3& p, const glm::vec3& pivot, const glm::vec3& axis, float angle)
{
    const glm::vec3 d = p - pivot;
    const float c = std::cos(angle), s = std::sin(angle);
    return pivot + d * c + glm::cross(axis, d) * s + axis * glm::dot(axis, d) * (1.0f - c);
}

// The synthetic motion of a generated face in the neutral axes (y up, gaze +z, the face's left +x).
class SyntheticMotion {
public:
    explicit SyntheticMotion(const Face& face) : m_face(face)
    {
        m_mw = face.mouthWidth();
        m_mns = glm::length(face.point("9.15") - face.point("2.2"));
        m_irisd = glm::length(face.point("3.1") - face.point("3.3"));
        const LipClassificationResult lips = classifyLips(face.points, face.geometry);
        const LipAssignment a = estimatedAssignment(*lips.classification);
        for (std::size_t i = 0; i < a.size(); ++i)
            m_lip[{lips.classification->vertices[i].surface, lips.classification->vertices[i].vertex}] = a[i];
    }

    MotionSet build() const
    {
        MotionSet m;
        for (std::size_t s = 0; s < m_face.geometry.size(); ++s)
            m.surfaces.push_back({std::string(m_face.geometry[s].name), m_face.geometry[s].positions.size()});
        add(m, 3, [&](int s, int v, glm::vec3 p) { return jaw(s, v, p) * glm::vec3(0, -0.8f * m_mns, -0.2f * m_mns); });
        add(m, 12, [&](int, int, glm::vec3 p) { return bump(p, "2.4", 0.3f * m_mw) * glm::vec3(0, 0.3f * m_mns, 0); });
        add(m, 19, [&](int s, int, glm::vec3 p) { return s == 0 ? lid(p) : glm::vec3(0.0f); });
        add(m, 23, [&](int s, int, glm::vec3 p) {
            const glm::vec3 c = m_face.point("3.5") - glm::vec3(0, 0, 0.5f * m_irisd);
            return s == m_face.surface("LeftEye") ? rotate(p, c, {0, 1, 0}, 0.4f) - p : glm::vec3(0.0f);
        });
        add(m, 31, [&](int, int, glm::vec3 p) { return bump(p, "4.1", 0.4f * m_mw) * glm::vec3(0, 0.2f * m_mns, 0); });
        add(m, 48, [&](int, int, glm::vec3 p) { return rotate(p, m_face.point("7.1"), {1, 0, 0}, 0.25f) - p; });
        return m;
    }

private:
    void add(MotionSet& m, int fap, const std::function<glm::vec3(int, int, glm::vec3)>& offset) const
    {
        MorphTarget t;
        t.fap = fap;
        t.value = findFap(fap)->fullValue;
        for (std::size_t s = 0; s < m_face.geometry.size(); ++s) {
            SurfaceDisplacement d;
            d.surface = int(s);
            for (std::size_t v = 0; v < m_face.geometry[s].positions.size(); ++v) {
                const glm::vec3 o = offset(int(s), int(v), m_face.geometry[s].positions[v]);
                if (glm::length(o) > 1e-7f) {
                    d.vertices.push_back(std::uint32_t(v));
                    d.offsets.push_back(o);
                }
            }
            if (!d.vertices.empty())
                t.surfaces.push_back(std::move(d));
        }
        m.targets.push_back(std::move(t));
    }

    float bump(const glm::vec3& p, const char* id, float width) const
    {
        const glm::vec3 d = p - m_face.point(id);
        return std::exp(-glm::dot(d, d) / (width * width));
    }

    // The mouth line's height at x: through the inner corners and the middles of the inner contours.
    float lineHeight(float x) const
    {
        const char* upper[] = {"2.5", "2.7", "2.2", "2.6", "2.4"};
        const char* lower[] = {"2.5", "2.9", "2.3", "2.8", "2.4"};
        glm::vec2 knots[5];
        for (int i = 0; i < 5; ++i) {
            const glm::vec3 m = 0.5f * (m_face.point(upper[i]) + m_face.point(lower[i]));
            knots[i] = {m.x, m.y};
        }
        if (x <= knots[0].x)
            return knots[0].y;
        for (int i = 1; i < 5; ++i)
            if (x <= knots[i].x)
                return knots[i - 1].y +
                       (x - knots[i - 1].x) / (knots[i].x - knots[i - 1].x) * (knots[i].y - knots[i - 1].y);
        return knots[4].y;
    }

    float jaw(int s, int v, const glm::vec3& p) const
    {
        const std::string& name = std::string(m_face.geometry[std::size_t(s)].name);
        if (name == "LowerTeeth" || name == "Tongue")
            return 1.0f;
        if (s != 0)
            return 0.0f;
        const float xr = m_face.point("2.5").x, xl = m_face.point("2.4").x;
        const float xm = 0.5f * (xl + xr), half = 0.5f * (xl - xr);
        const float beyond = std::max(0.0f, std::abs(p.x - xm) - half);
        const float w = 0.12f * m_mw + 0.5f * beyond;
        float b = smoothstep(w, -w, p.y - lineHeight(p.x));
        const float zBack = m_face.point("10.9").z, zChin = m_face.point("2.10").z;
        b *= smoothstep(zBack, zBack + 0.6f * (zChin - zBack), p.z);
        b *= 1.0f - smoothstep(m_face.point("2.1").y - 0.3f * m_mns, m_face.point("2.1").y - 1.2f * m_mns, p.y);
        const float u = (p.x - xm) / half;
        const float c = std::max(0.0f, 1.0f - u * u);
        auto it = m_lip.find({s, v});
        if (it != m_lip.end())
            b = it->second == Lip::Lower ? std::max(b, c) : std::min(b, 1.0f - c);
        return b;
    }

    // The upper lid (above the slit through the corners and the middle of the lid centres) closes onto the lower.
    glm::vec3 lid(const glm::vec3& p) const
    {
        const glm::vec3 inner = m_face.point("3.11"), outer = m_face.point("3.7");
        const glm::vec3 top = m_face.point("3.1"), bottom = m_face.point("3.3");
        const glm::vec3 mid = 0.5f * (top + bottom);
        const float s = (p.x - inner.x) / (outer.x - inner.x);
        if (s <= 0.0f || s >= 1.0f || p.z < m_face.point("3.5").z - 1.5f * m_irisd)
            return glm::vec3(0.0f);
        const float sm = (mid.x - inner.x) / (outer.x - inner.x);
        const float slit =
            s < sm ? inner.y + s / sm * (mid.y - inner.y) : mid.y + (s - sm) / (1.0f - sm) * (outer.y - mid.y);
        if (p.y <= slit)
            return glm::vec3(0.0f);
        const float lateral = std::sqrt(std::max(0.0f, 1.0f - (2.0f * s - 1.0f) * (2.0f * s - 1.0f)));
        const float above = std::max(0.0f, p.y - top.y);
        const float vertical = std::exp(-(above * above) / (0.8f * m_irisd * 0.8f * m_irisd));
        return glm::vec3(0, -(top.y - bottom.y) * lateral * vertical, 0);
    }

    const Face& m_face;
    float m_mw = 0, m_mns = 0, m_irisd = 0;
    std::map<std::pair<int, int>, Lip> m_lip;
};

// Offsets of one morph target as dense per-surface arrays (zero where it moves nothing).
inline std::vector<std::vector<glm::vec3>> dense(const MorphTarget& t, const ModelGeometry& model)
{
    std::vector<std::vector<glm::vec3>> out(model.size());
    for (std::size_t s = 0; s < model.size(); ++s)
        out[s].assign(model[s].positions.size(), glm::vec3(0.0f));
    for (const SurfaceDisplacement& d : t.surfaces)
        for (std::size_t i = 0; i < d.vertices.size(); ++i)
            out[std::size_t(d.surface)][d.vertices[i]] = d.offsets[i];
    return out;
}

}  // namespace fdp::motion::testing
