#pragma once

// Validation's motion check: every FAP at its full value on the cloned motion, looking for what an animator
// would see as broken. A skin triangle stretched more than `maxStretch` times its neutral edge length is a tear,
// unless it lies across the mouth opening or an eyelid slit (judged from the neutral feature points, not from
// the lip lists, so a vertex in the wrong lip list is caught). Plain C++20 + GLM, no Qt.

#include "motion_set.h"
#include "fdp/fdp_file.h"
#include "fdp/model_geometry.h"
#include "fdp/vertex_ref.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fdp::motion {

struct MotionCheckOptions {
    float maxStretch = 3.0f;
};

struct StretchedTriangle {
    int fap = 0;
    int surface = 0;
    std::uint32_t triangle = 0;  // index into the surface's triangles
    float stretch = 0.0f;        // longest edge's posed / neutral length
};

struct MotionCheckResult {
    std::vector<StretchedTriangle> stretched;  // worst per triangle over all FAPs
    std::vector<VertexRef> tornVertices;       // vertices of stretched triangles, ascending, unique
    // One per FAP that tears: "FAP 3 open_jaw tears 12 triangles near 2.2 (Middle point of inner upper lip
    // contour): worst 5.2x its neutral length, at Skin vertex 4462." (the point nearest the worst triangle).
    std::vector<std::string> messages;
    bool ok() const { return stretched.empty(); }
};

MotionCheckResult checkMotion(const ModelGeometry& model, const FdpFile& points, const MotionSet& motion,
                              const MotionCheckOptions& options = {});

// Across the mouth opening or an eyelid slit: a triangle of `surface` whose corners lie on both sides of the lip
// line between the inner lip corners, or of an eye's slit between its corners. Keeps a view of `model`, which must
// outlive it.
class OpeningMask {
public:
    OpeningMask(const ModelGeometry& model, const FdpFile& points);
    bool acrossOpening(int surface, std::uint32_t a, std::uint32_t b, std::uint32_t c) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> m_impl;
};

}  // namespace fdp::motion
