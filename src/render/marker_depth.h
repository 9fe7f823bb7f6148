#pragma once

#include "render_settings.h"

#include <glm/mat4x4.hpp>

#include <span>
#include <vector>

namespace fdp::render {

struct Viewport;

// How one marker is drawn beyond its kind and colour: the depth cues of the marker pass.
struct MarkerLook {
    float scale = 1.0f;  // of MarkerStyle::size
    // The cluster under the hover ring: the marker in front of it is drawn over the others of the cluster, with a
    // light halo unless the ring already sits on it; those behind it are dimmed and desaturated, dim 0.5 just
    // behind to 1 well behind. Every other marker: false, false, 0.
    bool front = false;
    bool halo = false;
    float dim = 0.0f;
};

struct MarkerView {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};  // orthographic when projection[3][3] is 1, as the shaders tell it
    float targetDepth = 1.0f;    // the eye's distance to the centre of rotation: where markers have their size
                                 // when none of them are in view
};

// The eye depth at which a marker is drawn at MarkerStyle::size: the depth of the point markers the artist is
// looking at, a mean weighted by how near the view's centre each one appears, so that the region in the middle of
// the view keeps the size set whatever the zoom, nearer markers grow and farther ones shrink. Continuous in the
// camera (no marker pops in or out of the mean), and it falls back to `targetDepth` when no point marker is near
// the view. Hover and Candidate follow the cursor and are left out, so moving the mouse never resizes markers.
float markerReferenceDepth(std::span<const Marker> markers, const MarkerView& view, const Viewport& viewport);

// One look per marker, in the order given. Perspective with MarkerStyle::depthScaling: scale is the reference
// depth over the marker's depth, clamped to [farthestScale, nearestScale] (Current never below 1, so the point
// being placed is as easy to find as before); orthographic or without depthScaling: 1. The hover cluster (the
// Defined, Attention, Ghost and Current markers whose shapes overlap the Hover ring, and those overlapping one of
// them) gets emphasis when it holds
// two or more: the nearest is the front one (a Current one keeps its look: no halo, no lift), every other one
// except Current is dimmed by how far behind the front one it lies.
std::vector<MarkerLook> markerLooks(std::span<const Marker> markers, const MarkerView& view, const Viewport& viewport,
                                    const MarkerStyle& style);

// How far right of its centre a marker of this kind reaches, outline included, in device pixels, for a radius
// (half its size, scale applied) in device pixels: where its label starts, and what overlaps the hover ring.
// Mirrors the shapes of the marker fragment shader.
float markerReach(MarkerKind kind, float radius, float dpr);

}  // namespace fdp::render
