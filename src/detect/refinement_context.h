#pragma once

// Internal to fdp_detect: what the geometric refinements (feature_refinement.h) share: the face frame made
// orthonormal with a point on the mirror plane, the placement's points and the vertices they hold.

#include "detect/feature_refinement.h"

#include <glm/vec3.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fdp::detect::refinement {

struct Frame {
    glm::vec3 front{0.0f, 0.0f, 1.0f}, up{0.0f, 1.0f, 0.0f}, left{1.0f, 0.0f, 0.0f};  // orthonormal, right-handed
    glm::vec3 mid{0.0f};                                                              // on the mirror plane
    float size = 1.0f;                                                                // |3.5 - 2.1|
    // Signed distance from the mirror plane, + on the face's left.
    float across(const glm::vec3& p) const;
};

class Context {
public:
    Context(const assist::MeshIndex& target, const Frame& frame, Placement& placement,
            std::vector<FeaturePointId>& moved);

    const assist::MeshIndex& target() const { return m_target; }
    const Frame& frame() const { return m_frame; }
    const Placement& placement() const { return m_placement; }
    // The placed position of `id`, when it is placed.
    std::optional<glm::vec3> position(FeaturePointId id) const;
    // The surface `id` was placed on; -1 when it is not placed or has no vertex.
    int surfaceOf(FeaturePointId id) const;
    // True when `id` is placed by the guide or a landmark (not given), so a refinement may move it.
    bool movable(FeaturePointId id) const;
    // The vertex of `surface` nearest to `p` that no other point holds (`id`'s own vertex may be taken).
    VertexRef freeVertexNear(int surface, const glm::vec3& p, FeaturePointId id) const;
    // True when no point but `id` holds `v`.
    bool isFree(const VertexRef& v, FeaturePointId id) const;
    // Moves a movable point to `v` (on the target); records it in `moved` when the vertex changed.
    void move(FeaturePointId id, const VertexRef& v, float confidence, const std::string& reason);

private:
    PlacedPoint* find(FeaturePointId id);
    const assist::MeshIndex& m_target;
    Frame m_frame;
    Placement& m_placement;
    std::vector<FeaturePointId>& m_moved;
    std::set<VertexRef> m_used;
};

// The frame from the detection's, its left the normal of the mesh's mirror plane (started from the placed
// points), `mid` on that plane; nullopt when the points give no plane or the frame is degenerate.
std::optional<Frame> makeFrame(const assist::MeshIndex& target, const FaceFrame& frame, const Placement& placement,
                               float faceSize);

void refineBrows(Context& context, const RefinementOptions& options);
void refineChin(Context& context, const RefinementOptions& options);
// True when the chin has a flat, level underside on its midline profile (chin_profile.cpp).
bool flatChinUnderside(const Context& context, const RefinementOptions& options);
// The chin's corners 2.11/2.12 on its lower outline, when the chin has a flat underside (jaw_corners.cpp).
void refineChinCorners(Context& context, const RefinementOptions& options);
void refineEars(Context& context, const RefinementOptions& options);
// 6.2-6.4 measured from the tongue's tip (tongue_points.cpp).
void refineTongue(Context& context, const RefinementOptions& options);

}  // namespace fdp::detect::refinement
