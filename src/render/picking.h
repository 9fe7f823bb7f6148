#pragma once

#include "camera.h"

#include <glm/vec3.hpp>

#include <functional>
#include <span>

namespace fdp::render {

// The vertices one surface offers for picking, in world space; a hidden surface offers none.
struct PickSurface {
    std::span<const glm::vec3> positions;
    bool pickable = true;
};

struct PickQuery {
    glm::vec2 cursor{0.0f};  // device pixels, top-left origin
    float radius = 8.0f;     // device pixels
    // Solid and textured modes: a vertex behind rendered geometry cannot be picked. Wireframe and x-ray: it can.
    bool occlusion = true;
    // How far (window depth) a vertex may lie behind the rendered surface and still count as visible: the
    // vertex is on that surface, so its own depth equals the buffer's up to rasterisation error.
    float depthTolerance = 2e-4f;
};

// Window depth in [0, 1] of the rendered scene at a device pixel (top-left origin), as the depth buffer holds it.
using DepthSampler = std::function<float(int x, int y)>;

struct PickResult {
    int surface = -1;
    int vertex = -1;
    float depth = 0.0f;           // window depth of the vertex, [0, 1]
    float viewDistance = 0.0f;    // distance from the eye, model units
    float screenDistance = 0.0f;  // from the cursor, device pixels
    bool occluded = false;        // behind geometry (only when the query allows it, in x-ray and wireframe)

    explicit operator bool() const { return surface >= 0; }
};

// The vertex a click at `query.cursor` means: among the vertices of pickable surfaces that project within
// `query.radius` of the cursor (in front of the camera and inside the viewport), the one nearest to the viewer;
// ties in depth go to the one nearest the cursor, then to the lower surface and vertex number. With occlusion,
// vertices behind the depth that `depth` reports, at their own pixel and at the 8 around it, are skipped (so a
// vertex on a silhouette stays pickable); without a sampler no occlusion test is made.
// A pure function of its inputs; safe to call from any thread. Returns an empty result when nothing is near (or
// the viewport is empty, or the radius is negative or NaN).
// Details: "inside the viewport" means the projection lies in [0, width] x [0, height]; depth is sampled at the
// vertex's own pixel (floor of its projection, clamped to the viewport); `depth` is only ever called on the
// calling thread (so it may read back from the GL context current there), at most once per pixel, usually once
// per pick. From 100k vertices on, the scan is shared with one helper thread (one per process, started on first
// use, parked between picks). Memory use does not grow with the vertex count.
PickResult pickVertex(const Camera& camera, const Viewport& viewport, std::span<const PickSurface> surfaces,
                      const PickQuery& query, const DepthSampler* depth = nullptr);

}  // namespace fdp::render
