#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fdp::render {

enum class RenderMode {
    Textured,        // materials, lighting and textures
    Solid,           // neutral clay shading, materials' colours ignored: shape reads best
    SolidWireframe,  // solid with the edges drawn over it
    Wireframe,       // edges only; hidden vertices can be picked
    Points,          // vertices only
};

// How a feature point marker is drawn. The renderer knows no feature point ids or states: the caller maps
// its points to these kinds.
enum class MarkerKind : std::uint8_t {
    Defined,    // accepted
    Current,    // the point being placed (pulses)
    Candidate,  // picked, not accepted yet
    Attention,  // needs the artist (flagged by re-matching, low confidence, ...)
    Hover,      // the vertex a click would pick
    Ghost,      // a suggestion
    // Lip mode: the lip region's vertices, smaller than point markers, by class; doubtful ones are diamonds so
    // that shape tells them apart as well as colour. Selected rings a vertex whatever its class.
    LipUpper,
    LipLower,
    LipDoubtful,
    Selected,
};

struct Marker {
    glm::vec3 position{0.0f};
    MarkerKind kind = MarkerKind::Defined;
    std::string label;  // drawn next to the marker when labels are on; digits, letters and '.'
    // Drawn whole wherever the mesh lies in front of it, as with x-ray: for what the artist must see whatever
    // covers it (a posed face's stretched triangle, which folds into the skin around it). Off: hidden behind the
    // mesh unless x-ray is on.
    bool onTop = false;
};

struct MarkerStyle {
    glm::vec4 defined{0.20f, 0.85f, 0.35f, 1.0f};
    glm::vec4 current{1.00f, 0.80f, 0.10f, 1.0f};
    glm::vec4 candidate{0.20f, 0.75f, 1.00f, 1.0f};
    glm::vec4 attention{1.00f, 0.25f, 0.25f, 1.0f};
    glm::vec4 hover{1.00f, 1.00f, 1.00f, 0.9f};
    glm::vec4 ghost{0.75f, 0.55f, 1.00f, 0.6f};
    glm::vec4 lipUpper{0.25f, 0.60f, 1.00f, 1.0f};
    glm::vec4 lipLower{1.00f, 0.45f, 0.20f, 1.0f};
    glm::vec4 lipDoubtful{1.00f, 0.15f, 0.75f, 1.0f};
    glm::vec4 selected{1.00f, 1.00f, 1.00f, 1.0f};
    float size = 9.0f;  // diameter in device-independent pixels, at the depth of the markers the view centres on
    // Perspective: markers nearer than those in the middle of the view are drawn larger, farther ones smaller,
    // as the mesh around them, within these fractions of `size` (marker_depth.h). Orthographic: always `size`.
    bool depthScaling = true;
    float nearestScale = 1.5f;
    float farthestScale = 0.5f;
    bool labels = false;
};

struct RenderSettings {
    RenderMode mode = RenderMode::Textured;
    glm::vec3 backgroundTop{0.23f, 0.24f, 0.26f};
    glm::vec3 backgroundBottom{0.12f, 0.12f, 0.13f};
    // -1: every surface; otherwise only that surface is drawn (and pickable).
    int isolatedSurface = -1;
    std::vector<bool> hiddenSurfaces;  // indexed by surface; missing entries are visible
    bool showDecorations = true;
    // Markers over the mesh: never hidden by it.
    bool xray = false;
    // A world-space plane (a, b, c, d): surfaces, edges and points where a*x + b*y + c*z + d < 0 are not drawn.
    // Lip mode opens the mouth with it. The default keeps everything.
    glm::vec4 clipPlane{0.0f, 0.0f, 0.0f, 1.0f};
    // The camera is being moved (a drag or wheel in progress): heavy scenes are drawn single-sampled, several
    // times faster in software rendering. The caller draws once more without it when the camera rests.
    bool interactive = false;
    // The caller draws again while Renderer::refining(): the full-quality frame at rest of a heavy scene may
    // then be drawn over several frames, the coarse layer shown meanwhile. Off, every frame is complete (images,
    // the command line).
    bool progressive = false;
    // 0..1, advanced by the caller: drives the current marker's pulse.
    float pulsePhase = 0.0f;
    MarkerStyle markers;
    glm::vec3 wireColor{0.05f, 0.05f, 0.06f};

    bool surfaceVisible(std::size_t surface) const
    {
        if (isolatedSurface >= 0)
            return int(surface) == isolatedSurface;
        return surface >= hiddenSurfaces.size() || !hiddenSurfaces[surface];
    }
};

}  // namespace fdp::render
