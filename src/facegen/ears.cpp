#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace fdp::facegen::detail {

namespace {

using glm::vec2;
using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

float smoothstep(float e0, float e1, float x)
{
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float gauss(float x, float sigma) { return std::exp(-(x * x) / (sigma * sigma)); }

// Degrees in [0, 360).
float wrapDegrees(float d) { return d - 360.0f * std::floor(d / 360.0f); }
// The smallest angle (degrees, >= 0) between two directions.
float angleBetween(float a, float b)
{
    const float d = wrapDegrees(a - b);
    return std::min(d, 360.0f - d);
}

// The ear's outline around the middle of its bounding egg, in the ear plane (cm; +a toward the back of the
// head, +b up), by direction: about 6.2 cm tall and 3 cm wide, widest in its upper third, the attached front edge
// flatter than the free back, narrowing to the lobe.
vec2 outline(float degrees)
{
    const float t = degrees * kPi / 180.0f;
    const float c = std::cos(t), s = std::sin(t);
    const float low = smoothstep(-0.1f, -0.9f, s);
    const float width = c > 0.0f ? 2.0f - 0.6f * low : 1.2f - 0.3f * low;
    const float height = s > 0.0f ? 3.1f : 3.0f;
    return {width * c, height * s};
}

// Where the ear is joined to the face (the front edge, from the helix root down past the tragus to the lobe's
// front): 1 there, 0 along the free rim.
float attached(float degrees)
{
    const float d = wrapDegrees(degrees);
    return smoothstep(112.0f, 140.0f, d) * (1.0f - smoothstep(232.0f, 255.0f, d));
}
float lobeWeight(float degrees)
{
    const float d = wrapDegrees(degrees);
    return smoothstep(222.0f, 250.0f, d) * (1.0f - smoothstep(298.0f, 322.0f, d));
}

// Height of the ear's outer (lateral) face over the ear plane at `ab` (cm from the egg's middle), normalized
// radius s (0 the middle, 1 the outline) in direction `degrees`: the helix rim round the free edge, the scapha
// groove inside it, the antihelix ridge round the concha bowl, the tragus in front of the bowl, the antitragus
// under it, and the fleshy lobe. The attached edge sinks under the skin of the face.
float lateralHeight(vec2 ab, float s, float degrees)
{
    const vec2 concha{-0.35f, -0.45f};
    const float q = glm::length((ab - concha) / vec2(0.95f, 1.2f));
    const float free = 1.0f - attached(degrees);
    const float lobe = lobeWeight(degrees);
    const float antihelixWeight =
        (1.0f - smoothstep(85.0f, 120.0f, angleBetween(degrees, 30.0f))) * smoothstep(0.85f, 1.15f, q);
    float h = 0.24f;                                                                   // scapha, the plate's level
    h += 0.5f * free * (1.0f - lobe) * gauss(s - 0.88f, 0.075f);                       // helix
    h += 0.34f * antihelixWeight * gauss(s - 0.62f, 0.1f);                             // antihelix
    h -= 0.55f * (1.0f - smoothstep(0.55f, 1.05f, q));                                 // concha
    h += 0.5f * gauss(glm::length(ab - concha - vec2(-0.85f, -0.05f)) / 0.38f, 1.0f);  // tragus
    h += 0.26f * gauss(glm::length(ab - concha - vec2(0.5f, -0.95f)) / 0.32f, 1.0f);   // antitragus
    const float lobeHeight = 0.4f * std::sqrt(std::max(1.0f - s * s * s * s, 0.0f)) + 0.06f;
    h += (lobeHeight - h) * lobe * smoothstep(0.45f, 0.75f, s);
    h -= 0.9f * (1.0f - free) * smoothstep(0.7f, 1.0f, s);
    return h;
}

struct EarFrame {
    vec3 origin;  // on the head's skin, near the ear canal
    vec3 normal;  // out of the head
    vec3 up;      // the ear's long axis, leaning back
    vec3 back;    // toward the back of the head, in the ear plane
};

vec3 fieldGradient(const SkinShape& shape, const vec3& p)
{
    const float h = 0.01f;
    return {shape.field(p + vec3(h, 0, 0)) - shape.field(p - vec3(h, 0, 0)),
            shape.field(p + vec3(0, h, 0)) - shape.field(p - vec3(0, h, 0)),
            shape.field(p + vec3(0, 0, h)) - shape.field(p - vec3(0, 0, h))};
}

EarFrame leftEarFrame(const SkinShape& shape)
{
    const Anatomy& a = shape.anatomy();
    // The ear canal sits a little below the eye line, level with the cheek bones, just behind the jaw joint.
    const vec3 inside{0.0f, -0.95f * a.faceHeight, -0.4f};
    EarFrame f;
    f.origin = inside + shape.castRayFromInside(inside, {1.0f, 0.0f, 0.0f}) * vec3(1.0f, 0.0f, 0.0f);
    f.normal = glm::normalize(fieldGradient(shape, f.origin));
    const float lean = 0.25f;  // radians: the top of the ear lies further back than the lobe
    const vec3 up0{0.0f, std::cos(lean), -std::sin(lean)};
    f.up = glm::normalize(up0 - glm::dot(up0, f.normal) * f.normal);
    f.back = glm::cross(f.up, f.normal);
    return f;
}

// The ear's grid: a multiple of 4 columns around; rings from the middle's pole (ring 0) out over the lateral face
// to the rim (rings 1..lateralRings, s = 1), then back in over the medial face to a root ring buried in the head.
struct EarGrid {
    int columns = 0;
    int lateralRings = 0;
    int medialRings = 0;

    explicit EarGrid(std::size_t vertexBudget)
        : columns(4 * std::max(4, int(std::lround(std::sqrt(double(vertexBudget) * 2.2) / 4.0)))),
          lateralRings(std::max(4, int(std::lround(double(vertexBudget) / columns * 0.62)))),
          medialRings(std::max(2, int(std::lround(double(vertexBudget) / columns)) - lateralRings))
    {}
    int rings() const { return lateralRings + medialRings; }
    std::uint32_t ringVertex(int k, int i) const
    {
        return std::uint32_t(k == 0 ? 0 : 1 + (k - 1) * columns + ((i % columns) + columns) % columns);
    }
};

// The left ear's vertices, with each one's height over the head's skin (for choosing landmark vertices).
struct EarVertices {
    std::vector<vec3> positions;
    std::vector<float> heightOver;
};

EarVertices shapeLeftEar(const SkinShape& shape, const EarFrame& f, const EarGrid& grid, float size, vec2 centre)
{
    // The standoff: the free back of the ear stands away from the head (about 20 degrees, 1 cm at the helix).
    const auto standoff = [](float a) {
        const float x = a + 0.3f;
        return 0.15f + 0.4f * (x > 0.0f ? x * x / (x + 0.35f) : 0.0f);
    };
    // Height of the head's skin over the ear plane under (a, b): the head curves away from the plane.
    const auto skinHeight = [&](float a, float b) {
        const vec3 inside = f.origin + a * f.back + b * f.up - 8.0f * f.normal;
        return shape.castRay(inside, f.normal) - 8.0f;
    };
    const auto place = [&](float a, float b, float height) {
        return f.origin + a * f.back + b * f.up + (skinHeight(a, b) + height) * f.normal;
    };

    EarVertices ear;
    const float middle = standoff(centre.x) + lateralHeight({0.0f, 0.0f}, 0.0f, 0.0f);
    ear.positions.push_back(place(centre.x, centre.y, middle));
    ear.heightOver.push_back(middle);
    for (int k = 1; k <= grid.rings(); ++k) {
        for (int i = 0; i < grid.columns; ++i) {
            const float degrees = 360.0f * float(i) / float(grid.columns);
            const vec2 edge = size * outline(degrees);
            float s, height;
            if (k <= grid.lateralRings) {
                s = float(k) / float(grid.lateralRings);
                height = standoff(centre.x + s * edge.x) + lateralHeight(s * edge / size, s, degrees);
            } else {
                // Round over the rim, then in toward the root under the ear.
                const float u = float(k - grid.lateralRings) / float(grid.medialRings);
                const float top = standoff(centre.x + edge.x) + lateralHeight(edge / size, 1.0f, degrees) + 0.06f;
                const float root = -0.55f;
                s = 1.0f - 0.42f * std::pow(std::sin(0.5f * kPi * u), 2.0f);
                height = (top - root) * std::pow(std::max(std::cos(0.5f * kPi * u), 0.0f), 1.3f) + root;
            }
            const vec2 ab = centre + s * edge;
            ear.positions.push_back(place(ab.x, ab.y, height));
            ear.heightOver.push_back(height);
        }
    }
    return ear;
}

// Faces of the left ear over local indices, wound so the lateral face looks along +normal: the (a, b) frame is
// (back, up) seen from outside, which is clockwise when seen from the +normal side.
std::vector<std::vector<std::uint32_t>> leftEarFaces(const EarGrid& grid, const std::vector<vec3>& left,
                                                     const vec3& normal)
{
    std::vector<std::vector<std::uint32_t>> faces;
    for (int i = 0; i < grid.columns; ++i)
        faces.push_back({0, grid.ringVertex(1, i + 1), grid.ringVertex(1, i)});
    for (int k = 1; k < grid.rings(); ++k)
        for (int i = 0; i < grid.columns; ++i)
            faces.push_back({grid.ringVertex(k, i), grid.ringVertex(k, i + 1), grid.ringVertex(k + 1, i + 1),
                             grid.ringVertex(k + 1, i)});
    // Check the winding on the lateral face near the concha rather than trusting the frame's handedness.
    const std::size_t probe = std::size_t(grid.columns);
    const vec3 p0 = left[faces[probe][0]], p1 = left[faces[probe][1]], p2 = left[faces[probe][2]];
    if (glm::dot(glm::cross(p1 - p0, p2 - p0), normal) < 0.0f)
        for (std::vector<std::uint32_t>& face : faces)
            std::reverse(face.begin(), face.end());
    return faces;
}

// Appends one ear (the left one, or its mirror image) to the skin; returns the index of its first vertex.
std::uint32_t appendEar(const Anatomy& anatomy, const std::vector<vec3>& left,
                        const std::vector<std::vector<std::uint32_t>>& localFaces, bool isLeft, bool texCoords,
                        SkinMesh& mesh)
{
    const auto cylinderUv = [&](const vec3& p) {
        const vec3 d = glm::normalize(p - anatomy.rayOrigin);
        return vec2((std::atan2(d.x, d.z) + kPi) / (2.0f * kPi),
                    1.0f - std::acos(std::clamp(d.y, -1.0f, 1.0f)) / anatomy.neckPhi);
    };
    FaceSurface& skin = mesh.surface;
    const std::uint32_t base = std::uint32_t(skin.positions.size());
    const std::uint32_t uvBase = std::uint32_t(skin.texCoords.size());
    for (const vec3& p : left)
        skin.positions.push_back(isLeft ? p : vec3(-p.x, p.y, p.z));
    for (std::vector<std::uint32_t> face : localFaces) {
        if (!isLeft)
            std::reverse(face.begin(), face.end());
        std::vector<std::uint32_t> uvFace = face;
        for (std::uint32_t& v : face)
            v += base;
        for (std::uint32_t& v : uvFace)
            v += uvBase;
        skin.faces.push_back(std::move(face));
        if (texCoords)
            skin.texCoordFaces.push_back(std::move(uvFace));
    }
    if (texCoords)
        for (std::uint32_t v = 0; v < left.size(); ++v)
            skin.texCoords.push_back(cylinderUv(skin.positions[base + v]));
    for (std::uint32_t v = 0; v < left.size(); ++v)
        mesh.earVertices.push_back(base + v);
    return base;
}

// The ear's landmarks as local vertex indices, each on a vertex that stands out of the head.
struct EarLandmarkVertices {
    std::size_t top = 0, back = 0, lobe = 0;
    std::size_t lowerContact = 0, upperContact = 0;
};

EarLandmarkVertices findEarLandmarks(const EarVertices& ear, const EarGrid& grid)
{
    const std::vector<vec3>& left = ear.positions;
    const auto exposed = [&](std::size_t v) { return ear.heightOver[v] > 0.02f; };
    EarLandmarkVertices found;
    std::size_t& top = found.top;
    std::size_t& lobe = found.lobe;
    for (std::size_t v = 0; v < left.size(); ++v) {
        if (!exposed(v))
            continue;
        if (left[v].y > left[top].y)
            top = v;
        if (left[v].y < left[lobe].y)
            lobe = v;
    }
    // Back of the ear: the hindmost point halfway between its top and the bottom of the lobe.
    const float midY = 0.5f * (left[top].y + left[lobe].y);
    found.back = top;
    float backScore = INFINITY;
    for (std::size_t v = 0; v < left.size(); ++v) {
        const float score = left[v].z + 3.0f * std::abs(left[v].y - midY);
        if (exposed(v) && score < backScore) {
            backScore = score;
            found.back = v;
        }
    }
    // Contacts with the face: along each column of the attached front edge, the outermost lateral vertex still
    // out of the skin; the lowest of them (the lobe's front) and the highest (the helix root).
    std::size_t& lower = found.lowerContact;
    std::size_t& upper = found.upperContact;
    bool any = false;
    for (int i = 0; i < grid.columns; ++i) {
        const float degrees = 360.0f * float(i) / float(grid.columns);
        if (attached(degrees) < 0.5f)
            continue;
        std::size_t contact = 0;
        for (int k = grid.lateralRings / 3; k <= grid.lateralRings; ++k)
            if (exposed(grid.ringVertex(k, i)))
                contact = grid.ringVertex(k, i);
        if (contact == 0)
            continue;
        if (!any || left[contact].y < left[lower].y)
            lower = contact;
        if (!any || left[contact].y > left[upper].y)
            upper = contact;
        any = true;
    }
    return found;
}

}  // namespace

void addEars(const SkinShape& shape, std::size_t vertexBudgetPerEar, bool texCoords, SkinMesh& mesh,
             std::vector<RawLandmark>& landmarks)
{
    const EarFrame f = leftEarFrame(shape);
    const float size = 0.5f + 0.5f * shape.anatomy().faceHeight;
    const vec2 centre{0.8f * size, 0.0f};  // the egg's middle, from the frame's origin (the ear canal)
    const EarGrid grid(vertexBudgetPerEar);
    const EarVertices ear = shapeLeftEar(shape, f, grid, size, centre);
    const std::vector<std::vector<std::uint32_t>> localFaces = leftEarFaces(grid, ear.positions, f.normal);
    const EarLandmarkVertices marks = findEarLandmarks(ear, grid);

    for (int side = 0; side < 2; ++side) {
        const bool isLeft = side == 0;
        const std::uint32_t base = appendEar(shape.anatomy(), ear.positions, localFaces, isLeft, texCoords, mesh);
        const auto add = [&](const char* id, std::size_t v) {
            RawLandmark l{id, mesh.surface.positions[base + v], kSkin};
            l.vertex = int(base + v);
            landmarks.push_back(l);
        };
        add(isLeft ? "10.1" : "10.2", marks.top);
        add(isLeft ? "10.3" : "10.4", marks.back);
        add(isLeft ? "10.5" : "10.6", marks.lobe);
        add(isLeft ? "10.7" : "10.8", marks.lowerContact);
        add(isLeft ? "10.9" : "10.10", marks.upperContact);
    }
}

}  // namespace fdp::facegen::detail
