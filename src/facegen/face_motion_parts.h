#pragma once

// Internal to fdp_facegen: what face_motion.cpp and the region files (face_motion_*.cpp) share. Every region
// works in the unposed head (head centimetres, anatomy.h); generateMotion places the offsets at the end.

#include "anatomy.h"
#include "face_generator.h"
#include "head_placement.h"
#include "motion/fap_table.h"
#include "motion/fap_units.h"
#include "motion/motion_set.h"
#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace fdp::facegen::detail {

inline float smoothstep(float e0, float e1, float x)
{
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// A compact bump: 1 at 0, falling smoothly to 0 at |x| >= 1.
inline float bump(float x)
{
    const float q = 1.0f - x * x;
    return q > 0.0f ? q * q : 0.0f;
}

// A falloff's weight at its own FAP point, which the offsets are divided by so the point moves by exactly the full
// value. Floored: a point its falloff hardly reaches then moves less, rather than the whole region by far more.
inline float ownWeight(float w) { return std::max(w, 0.25f); }

// Rotation by `angle` radians about the unit `axis` through `centre` (Rodrigues).
inline glm::vec3 rotateAbout(const glm::vec3& p, const glm::vec3& centre, const glm::vec3& axis, float angle)
{
    const glm::vec3 d = p - centre;
    const float c = std::cos(angle), s = std::sin(angle);
    return centre + d * c + glm::cross(axis, d) * s + axis * glm::dot(axis, d) * (1.0f - c);
}

struct MotionContext {
    MotionContext(const FaceModel& model, const Anatomy& anatomy);

    const FaceModel& model;
    Anatomy a;
    SkinShape shape;
    HeadPlacement place;
    motion::FapUnits units;                    // model units per FAP unit
    std::vector<std::vector<glm::vec3>> head;  // every vertex, unposed, head centimetres

    // The landmark's vertex in head centimetres (the origin when the model has no such landmark).
    glm::vec3 point(const std::string& id) const;
    // The FAP's full value as a length in head centimetres, or as an angle in radians (AU).
    float amount(const motion::FapInfo& fap) const;
    // The mouth line's height at x (the lip line, lowered in the middle by FaceOptions::upperLipDip).
    // Valid once the constructor has measured the mouth's points.
    float mouthLineY(float x) const;
    glm::vec3 eyeCentre(int eye) const { return shape.eyeCenter(eye); }
    SkinPart part(std::uint32_t v) const { return model.skinParts[v]; }

    float cornerX = 1.0f;                                 // |x| of the outer lip corners (8.3, 8.4)
    float innerX = 1.0f;                                  // of the inner ones (2.4, 2.5)
    float upperLipHeight = 0.85f, lowerLipHeight = 1.0f;  // of the vermilion at the middle, cm
    float mouthZ = 10.0f;                                 // 2.2's depth
    float mouthMiddleY = -7.8f, mouthCornerY = -7.8f;     // the mouth line at the middle and at the inner corners
};

// One morph target in head centimetres while it is built: the regions add surfaces in ascending order.
struct TargetDraft {
    int fap = 0;
    std::vector<motion::SurfaceDisplacement> surfaces;

    // offset(v, p) for every vertex v (head position p) of `surface`; zero offsets are left out.
    template <typename F>
    void add(const MotionContext& c, int surface, F&& offset)
    {
        motion::SurfaceDisplacement d;
        d.surface = surface;
        const std::vector<glm::vec3>& ps = c.head[std::size_t(surface)];
        for (std::uint32_t v = 0; v < ps.size(); ++v) {
            const glm::vec3 o = offset(v, ps[v]);
            if (o.x != 0.0f || o.y != 0.0f || o.z != 0.0f) {
                d.vertices.push_back(v);
                d.offsets.push_back(o);
            }
        }
        if (!d.vertices.empty())
            surfaces.push_back(std::move(d));
    }
};

// The regions, each appending its targets (any order; generateMotion sorts them).
void addJawMotion(const MotionContext& c, std::vector<TargetDraft>& out);
void addLipMotion(const MotionContext& c, std::vector<TargetDraft>& out);
void addEyeMotion(const MotionContext& c, std::vector<TargetDraft>& out);
void addFaceMotion(const MotionContext& c, std::vector<TargetDraft>& out);  // brows, cheeks, nose, ears
void addTongueMotion(const MotionContext& c, std::vector<TargetDraft>& out);
void addHeadMotion(const MotionContext& c, std::vector<TargetDraft>& out);

// A point on the jaw's hinge axis (along x, through both jaw joints in front of the ears), head centimetres.
glm::vec3 jawHinge(const MotionContext& c);

}  // namespace fdp::facegen::detail
