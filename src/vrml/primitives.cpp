#include "primitives.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <utility>

namespace fdp::vrml {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Keeps a hostile quality setting from asking for billions of vertices.
constexpr int kMaxDivisions = 1024;

std::uint32_t nextIndex(const PrimitiveMesh& m) { return static_cast<std::uint32_t>(m.positions.size()); }

void addVertex(PrimitiveMesh& m, const glm::vec3& p, const glm::vec3& n, const glm::vec2& st)
{
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.texCoords.push_back(st);
}

void addTriangle(PrimitiveMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
    m.indices.insert(m.indices.end(), {a, b, c});
}

// Horizontal unit direction for texture coordinate s on the curved primitives. VRML97 starts s at the back
// (-Z) and runs counter-clockwise seen from above: -Z, -X, +Z, +X. `j % slices` makes the seam column
// bit-identical to column 0, so welding by position closes the surface.
glm::vec3 around(int j, int slices)
{
    const double theta = 2.0 * kPi * static_cast<double>(j % slices) / slices;
    return glm::vec3(static_cast<float>(-std::sin(theta)), 0.0f, static_cast<float>(-std::cos(theta)));
}

// A flat disc at height y facing up or down. VRML97 cuts the cap texture out of the unit square: the top reads
// upright with -Z as "up" (the top tilted towards the viewer at +Z), the bottom with +Z as "up".
void addCap(PrimitiveMesh& m, float radius, float y, bool up, int slices)
{
    const glm::vec3 normal(0.0f, up ? 1.0f : -1.0f, 0.0f);
    const float tSign = up ? -1.0f : 1.0f;
    const std::uint32_t center = nextIndex(m);
    addVertex(m, glm::vec3(0.0f, y, 0.0f), normal, glm::vec2(0.5f));
    for (int j = 0; j < slices; ++j) {
        const glm::vec3 d = around(j, slices);
        addVertex(m, glm::vec3(d.x * radius, y, d.z * radius), normal,
                  glm::vec2(0.5f + 0.5f * d.x, 0.5f + 0.5f * tSign * d.z));
    }
    for (int j = 0; j < slices; ++j) {
        const std::uint32_t a = center + 1 + static_cast<std::uint32_t>(j);
        const std::uint32_t b = center + 1 + static_cast<std::uint32_t>((j + 1) % slices);
        // The s direction turns counter-clockwise seen from above, so the top keeps it and the bottom reverses.
        if (up) {
            addTriangle(m, center, a, b);
        } else {
            addTriangle(m, center, b, a);
        }
    }
}

int clampDivisions(int n, int lowest) { return std::clamp(n, lowest, kMaxDivisions); }

bool usableSize(float value) { return std::isfinite(value) && std::abs(value) <= kMaxPrimitiveSize; }

// An empty mesh naming the first field, in order, whose value is unusable; nullopt when all are usable.
std::optional<PrimitiveMesh> refused(std::initializer_list<std::pair<const char*, float>> fields)
{
    for (const auto& [name, value] : fields)
        if (!usableSize(value)) {
            PrimitiveMesh m;
            m.unusableField = name;
            return m;
        }
    return std::nullopt;
}

}  // namespace

PrimitiveMesh makeBox(const glm::vec3& size)
{
    struct Face {
        glm::vec3 normal;
        glm::vec3 sAxis;  // texture s grows along this axis
        glm::vec3 tAxis;  // texture t grows along this axis
    };
    // Orientations from VRML97 6.4: the four sides upright with +Y up, seen from outside; the top seen from above
    // with -Z up; the bottom seen from below with +Z up. sAxis x tAxis == normal, so (s, t) order is CCW outside.
    static const Face faces[6] = {
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // front
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // back
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // right
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // left
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // top
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // bottom
    };
    static const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

    if (auto bad = refused({{"size", size.x}, {"size", size.y}, {"size", size.z}}))
        return *bad;
    const glm::vec3 half = size * 0.5f;
    PrimitiveMesh m;
    m.positions.reserve(24);
    m.normals.reserve(24);
    m.texCoords.reserve(24);
    m.indices.reserve(36);
    for (const Face& f : faces) {
        const std::uint32_t base = nextIndex(m);
        for (const glm::vec2& st : corners) {
            // Signs of the corner along each axis; componentwise products keep exact +-half values.
            const glm::vec3 unit = f.normal + f.sAxis * (2.0f * st.x - 1.0f) + f.tAxis * (2.0f * st.y - 1.0f);
            addVertex(m, unit * half, f.normal, st);
        }
        addTriangle(m, base, base + 1, base + 2);
        addTriangle(m, base, base + 2, base + 3);
    }
    return m;
}

PrimitiveMesh makeSphere(float radius, int slices, int stacks)
{
    if (auto bad = refused({{"radius", radius}}))
        return *bad;
    slices = clampDivisions(slices, 3);
    stacks = clampDivisions(stacks, 2);
    PrimitiveMesh m;
    const std::size_t count = 2 * static_cast<std::size_t>(slices) +
                              static_cast<std::size_t>(stacks - 1) * static_cast<std::size_t>(slices + 1);
    m.positions.reserve(count);
    m.normals.reserve(count);
    m.texCoords.reserve(count);
    m.indices.reserve(6 * static_cast<std::size_t>(slices) * static_cast<std::size_t>(stacks - 1));

    // One pole vertex per slice so that each pole triangle gets the s of its slice's middle, which is as close
    // to continuous as a pole allows. t is 0 at the bottom pole and 1 at the top.
    const std::uint32_t bottom = nextIndex(m);
    for (int j = 0; j < slices; ++j) {
        addVertex(m, glm::vec3(0.0f, -radius, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f),
                  glm::vec2((static_cast<float>(j) + 0.5f) / static_cast<float>(slices), 0.0f));
    }
    const std::uint32_t rings = nextIndex(m);
    const std::uint32_t rowLength = static_cast<std::uint32_t>(slices + 1);
    for (int i = 1; i < stacks; ++i) {
        const double phi = kPi * i / stacks;  // from the bottom pole
        const float ringRadius = static_cast<float>(std::sin(phi));
        const float y = static_cast<float>(-std::cos(phi));
        const float t = static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j <= slices; ++j) {
            const glm::vec3 d = around(j, slices);
            const glm::vec3 n(d.x * ringRadius, y, d.z * ringRadius);
            addVertex(m, n * radius, n, glm::vec2(static_cast<float>(j) / static_cast<float>(slices), t));
        }
    }
    const std::uint32_t top = nextIndex(m);
    for (int j = 0; j < slices; ++j) {
        addVertex(m, glm::vec3(0.0f, radius, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
                  glm::vec2((static_cast<float>(j) + 0.5f) / static_cast<float>(slices), 1.0f));
    }

    // (s, t) grow east and north, and east x north points outward, so (s0,t0) (s1,t0) (s1,t1) is CCW outside.
    auto ring = [&](int i, int j) {
        return rings + static_cast<std::uint32_t>(i - 1) * rowLength + static_cast<std::uint32_t>(j);
    };
    for (int j = 0; j < slices; ++j) {
        const std::uint32_t uj = static_cast<std::uint32_t>(j);
        addTriangle(m, bottom + uj, ring(1, j + 1), ring(1, j));
        for (int i = 1; i + 1 < stacks; ++i) {
            addTriangle(m, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
            addTriangle(m, ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
        }
        addTriangle(m, ring(stacks - 1, j), ring(stacks - 1, j + 1), top + uj);
    }
    return m;
}

PrimitiveMesh makeCylinder(float radius, float height, bool side, bool top, bool bottom, int slices)
{
    if (auto bad = refused({{"radius", radius}, {"height", height}}))
        return *bad;
    slices = clampDivisions(slices, 3);
    const float y0 = -0.5f * height;
    const float y1 = 0.5f * height;
    PrimitiveMesh m;
    if (side) {
        const std::uint32_t base = nextIndex(m);
        for (int row = 0; row < 2; ++row) {
            for (int j = 0; j <= slices; ++j) {
                const glm::vec3 d = around(j, slices);
                addVertex(m, glm::vec3(d.x * radius, row == 0 ? y0 : y1, d.z * radius), d,
                          glm::vec2(static_cast<float>(j) / static_cast<float>(slices), static_cast<float>(row)));
            }
        }
        const std::uint32_t row1 = base + static_cast<std::uint32_t>(slices + 1);
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
            addTriangle(m, base + j, base + j + 1, row1 + j + 1);
            addTriangle(m, base + j, row1 + j + 1, row1 + j);
        }
    }
    if (top)
        addCap(m, radius, y1, true, slices);
    if (bottom)
        addCap(m, radius, y0, false, slices);
    return m;
}

PrimitiveMesh makeCone(float bottomRadius, float height, bool side, bool bottom, int slices)
{
    if (auto bad = refused({{"bottomRadius", bottomRadius}, {"height", height}}))
        return *bad;
    slices = clampDivisions(slices, 3);
    const float y0 = -0.5f * height;
    const float y1 = 0.5f * height;
    PrimitiveMesh m;
    if (side) {
        // Perpendicular to the slant line (-r, h) in each meridian plane: h * radial + r * up.
        auto sideNormal = [&](const glm::vec3& d) {
            const glm::vec3 n = d * height + glm::vec3(0.0f, bottomRadius, 0.0f);
            const float len = glm::length(n);
            return len > 0.0f && std::isfinite(len) ? n / len : d;
        };
        const std::uint32_t base = nextIndex(m);
        for (int j = 0; j <= slices; ++j) {
            const glm::vec3 d = around(j, slices);
            addVertex(m, glm::vec3(d.x * bottomRadius, y0, d.z * bottomRadius), sideNormal(d),
                      glm::vec2(static_cast<float>(j) / static_cast<float>(slices), 0.0f));
        }
        // One apex per slice, with the normal of the slice's middle meridian: a single shared apex normal
        // (straight up) would shade the whole tip wrongly.
        const std::uint32_t apex = nextIndex(m);
        for (int j = 0; j < slices; ++j) {
            const double theta = 2.0 * kPi * (j + 0.5) / slices;
            const glm::vec3 d(static_cast<float>(-std::sin(theta)), 0.0f, static_cast<float>(-std::cos(theta)));
            addVertex(m, glm::vec3(0.0f, y1, 0.0f), sideNormal(d),
                      glm::vec2((static_cast<float>(j) + 0.5f) / static_cast<float>(slices), 1.0f));
        }
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
            addTriangle(m, base + j, base + j + 1, apex + j);
        }
    }
    if (bottom)
        addCap(m, bottomRadius, y0, false, slices);
    return m;
}

}  // namespace fdp::vrml
