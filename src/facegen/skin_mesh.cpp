#include "parts.h"
#include "skin_shape.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <thread>

namespace fdp::facegen::detail {

namespace {

using glm::vec3;
constexpr float kPi = std::numbers::pi_v<float>;

float gauss(float x, float sigma) { return std::exp(-(x * x) / (sigma * sigma)); }

// n + 1 samples from a to b, spaced so that each interval holds the same integral of `density`.
std::vector<float> distribute(int n, float a, float b, const std::function<float(float)>& density)
{
    constexpr int kSteps = 1024;
    std::vector<double> cumulative(kSteps + 1, 0.0);
    double previous = std::max(density(a), 1e-6f);
    for (int i = 1; i <= kSteps; ++i) {
        const double d = std::max(density(a + (b - a) * float(i) / kSteps), 1e-6f);
        cumulative[i] = cumulative[i - 1] + 0.5 * (previous + d);
        previous = d;
    }
    std::vector<float> out(std::size_t(n) + 1);
    std::size_t step = 0;
    for (int k = 0; k <= n; ++k) {
        const double target = cumulative[kSteps] * double(k) / double(n);
        while (step + 1 < kSteps && cumulative[step + 1] < target)
            ++step;
        const double span = cumulative[step + 1] - cumulative[step];
        const double f = span > 0.0 ? std::clamp((target - cumulative[step]) / span, 0.0, 1.0) : 0.0;
        out[std::size_t(k)] = a + (b - a) * float((double(step) + f) / kSteps);
    }
    out.front() = a;
    out.back() = b;
    return out;
}

// Moves the sample nearest to `value` onto it (keeps the order: value lies between that sample's neighbours).
std::size_t snap(std::vector<float>& samples, float value)
{
    std::size_t best = 1;
    for (std::size_t i = 1; i + 1 < samples.size(); ++i)
        if (std::abs(samples[i] - value) < std::abs(samples[best] - value))
            best = i;
    samples[best] = value;
    return best;
}

// Runs body(row) for rows [0, n) on a few threads. Each row writes only its own slots, so the result does not
// depend on the thread count.
void parallelRows(int n, const std::function<void(int)>& body)
{
    const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
    if (threads == 1 || n < 64) {
        for (int r = 0; r < n; ++r)
            body(r);
        return;
    }
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int r = int(t); r < n; r += int(threads))
                body(r);
        });
    for (std::thread& th : pool)
        th.join();
}

struct Grid {
    std::vector<float> theta;  // columns, ascending in (-pi, pi]
    std::vector<float> phi;    // rows; phi[0] = 0 is the crown pole
    std::size_t mouthRow = 0;
};

Grid makeGrid(const SkinShape& shape, std::size_t budget)
{
    const float phiMax = shape.anatomy().neckPhi;
    // Quads about square at the head's widest: the loop around is about 1.3 times the crown-to-cut profile.
    const double n = double(std::max<std::size_t>(budget, 200));
    const int rows = std::max(8, int(std::lround(std::sqrt(n / 1.3))));
    const int halfColumns = std::max(6, int(std::lround(n / rows / 2.0)));

    auto arc = [&](float theta0, float phi0, float dTheta, float dPhi) {
        return glm::length(shape.point(theta0 + dTheta, phi0 + dPhi) - shape.point(theta0 - dTheta, phi0 - dPhi));
    };
    const glm::vec3 toEye = glm::normalize(shape.eyeCenter(0) - shape.anatomy().rayOrigin);
    const float eyePhi = std::acos(std::clamp(toEye.y, -1.0f, 1.0f));

    // Columns: arc length around at a few heights, with the face (front half) sampled about twice as densely.
    const float h = 0.004f;
    std::vector<float> half = distribute(halfColumns, 0.0f, kPi, [&](float t) {
        float len = 0.0f;
        for (float p : {0.9f, eyePhi, 0.5f * (eyePhi + shape.mouthPhi()), shape.mouthPhi(), 2.25f})
            len += arc(t, p, h, 0.0f);
        return len * (1.0f + 1.3f * gauss(t, 0.9f) + 1.2f * gauss(t - 0.32f, 0.18f));
    });
    snap(half, shape.innerTheta());

    Grid g;
    for (int k = halfColumns - 1; k >= 1; --k)
        g.theta.push_back(-half[std::size_t(k)]);
    g.theta.insert(g.theta.end(), half.begin(), half.end());

    // Rows: arc length down the profile at the front, the cheeks, the sides and the back, the face denser.
    g.phi = distribute(rows, 0.0f, phiMax, [&](float p) {
        const float q = std::clamp(p, h, phiMax - h);
        float len = 1.5f * arc(0.0f, q, 0.0f, h);
        for (float t : {-0.45f, 0.45f})
            len += 0.8f * arc(t, q, 0.0f, h);
        for (float t : {-1.57f, 1.57f, kPi})
            len += 0.4f * arc(t, q, 0.0f, h);
        const float face = gauss(p - 0.5f * (eyePhi + shape.mouthPhi()), 0.55f);
        return len * (1.0f + 1.0f * face + 0.6f * gauss(p - shape.mouthPhi(), 0.08f) + 1.0f * gauss(p - eyePhi, 0.09f));
    });
    g.mouthRow = snap(g.phi, shape.mouthPhi());
    return g;
}

// The skin's vertex numbering over the grid: vertex 0 is the crown pole, then rows 1..rows() of columns()
// vertices each. The mouth row's vertices belong to the upper lip; the lower lip has copies of its own.
struct SkinLayout {
    std::size_t nu = 0;  // columns
    std::size_t nv = 0;  // rows below the pole
    std::size_t jm = 0;  // the mouth row

    explicit SkinLayout(const Grid& g) : nu(g.theta.size()), nv(g.phi.size() - 1), jm(g.mouthRow) {}
    std::uint32_t index(std::size_t i, std::size_t j) const
    {
        return std::uint32_t(j == 0 ? 0 : 1 + (j - 1) * nu + i % nu);
    }
};

// The grid's vertices, then the lower lip's copy of the mouth line between the inner corners; returns, by
// column, that copy's vertex (0 where the column has none).
std::vector<std::uint32_t> placeSkinVertices(const SkinShape& shape, const Grid& g, const SkinLayout& l, SkinMesh& mesh)
{
    FaceSurface& s = mesh.surface;
    s.positions.resize(1 + l.nu * l.nv);
    s.positions[0] = shape.point(0.0f, 0.0f);
    parallelRows(int(l.nv), [&](int r) {
        const std::size_t j = std::size_t(r) + 1;
        for (std::size_t i = 0; i < l.nu; ++i)
            s.positions[l.index(i, j)] = shape.point(g.theta[i], g.phi[j], j == l.jm ? 1 : 0);
    });
    std::vector<std::uint32_t> lowerCopy(l.nu, 0);
    for (std::size_t i = 0; i < l.nu; ++i) {
        if (std::abs(g.theta[i]) < shape.innerTheta() - 1e-6f) {
            lowerCopy[i] = std::uint32_t(s.positions.size());
            s.positions.push_back(shape.point(g.theta[i], g.phi[l.jm], -1));
            mesh.upperLipCut.push_back(l.index(i, l.jm));
            mesh.lowerLipCut.push_back(lowerCopy[i]);
        }
    }
    return lowerCopy;
}

// Triangles round the pole, then a band of quads between rows j and j + 1; the band below the mouth row uses
// the lower lip's copy.
void addSkinFaces(const SkinLayout& l, const std::vector<std::uint32_t>& lowerCopy, FaceSurface& s)
{
    auto below = [&](std::size_t i, std::size_t j) {
        const std::size_t ii = i % l.nu;
        return j == l.jm && lowerCopy[ii] != 0 ? lowerCopy[ii] : l.index(ii, j);
    };
    for (std::size_t i = 0; i < l.nu; ++i)
        s.faces.push_back({0, l.index(i, 1), l.index(i + 1, 1)});
    for (std::size_t j = 1; j < l.nv; ++j)
        for (std::size_t i = 0; i < l.nu; ++i)
            s.faces.push_back({below(i, j), l.index(i, j + 1), l.index(i + 1, j + 1), below(i + 1, j)});
}

// Cylindrical unwrap: u around (0 and 1 at the back), v down the profile. The back seam and the pole get
// texture coordinates of their own.
void addSkinTexCoords(const Anatomy& anatomy, const Grid& g, const SkinLayout& l,
                      const std::vector<std::uint32_t>& lowerCopy, FaceSurface& s)
{
    const std::size_t nu = l.nu, nv = l.nv;
    auto uv = [&](std::size_t i, std::size_t j) {
        return glm::vec2((g.theta[i] + kPi) / (2.0f * kPi), 1.0f - g.phi[j] / anatomy.neckPhi);
    };
    s.texCoords.resize(s.positions.size());
    s.texCoords[0] = {0.5f, 1.0f};
    for (std::size_t j = 1; j <= nv; ++j)
        for (std::size_t i = 0; i < nu; ++i)
            s.texCoords[l.index(i, j)] = uv(i, j);
    for (std::size_t i = 0; i < nu; ++i)
        if (lowerCopy[i] != 0)
            s.texCoords[lowerCopy[i]] = uv(i, l.jm);
    const std::uint32_t seamBase = std::uint32_t(s.texCoords.size());
    for (std::size_t j = 1; j <= nv; ++j)
        s.texCoords.push_back({0.0f, 1.0f - g.phi[j] / anatomy.neckPhi});
    const std::uint32_t poleBase = std::uint32_t(s.texCoords.size());
    for (std::size_t i = 0; i < nu; ++i) {
        const float u0 = i + 1 < nu ? uv(i, 1).x : 0.0f;
        const float u1 = uv((i + 1) % nu, 1).x;
        s.texCoords.push_back({0.5f * (u0 + u1), 1.0f});
    }
    // The last column sits at theta = pi with u = 1; in the wrap-around triangle and quads (column nu - 1 to
    // column 0) it takes the seam copies with u = 0.
    s.texCoordFaces = s.faces;
    for (std::size_t i = 0; i < nu; ++i)
        s.texCoordFaces[i][0] = poleBase + std::uint32_t(i);
    s.texCoordFaces[nu - 1][1] = seamBase;
    for (std::size_t j = 1; j < nv; ++j) {
        std::vector<std::uint32_t>& t = s.texCoordFaces[nu + (j - 1) * nu + (nu - 1)];
        t[0] = seamBase + std::uint32_t(j - 1);
        t[1] = seamBase + std::uint32_t(j);
    }
}

// Rows above the mouth row are the upper lip's side, rows below it the lower lip's; the mouth row itself is the
// upper lip's copy of the cut between the inner corners, the lower copies follow the grid (up to gridEnd).
void markSkinParts(const SkinLayout& l, std::size_t gridEnd, SkinMesh& mesh)
{
    std::vector<SkinPart>& parts = mesh.parts;
    parts.assign(mesh.surface.positions.size(), SkinPart::Upper);
    for (std::size_t j = 1; j <= l.nv; ++j)
        for (std::size_t i = 0; i < l.nu; ++i)
            parts[l.index(i, j)] = j < l.jm ? SkinPart::Upper : (j > l.jm ? SkinPart::Lower : SkinPart::MouthLine);
    for (std::uint32_t v : mesh.upperLipCut)
        parts[v] = SkinPart::Upper;
    for (std::uint32_t v : mesh.lowerLipCut)
        parts[v] = SkinPart::Lower;
    for (std::uint32_t v : mesh.earVertices)
        if (v >= gridEnd)
            parts[v] = mesh.surface.positions[v].x > 0.0f ? SkinPart::LeftEar : SkinPart::RightEar;
}

}  // namespace

SkinMesh buildSkin(const SkinShape& shape, std::size_t vertexBudget, bool texCoords,
                   std::vector<RawLandmark>& landmarks)
{
    const std::size_t earBudget = std::max<std::size_t>(vertexBudget / 30, 90);
    const Grid g = makeGrid(shape, vertexBudget > 4 * earBudget ? vertexBudget - 2 * earBudget : vertexBudget / 2);
    const SkinLayout layout(g);

    SkinMesh mesh;
    FaceSurface& s = mesh.surface;
    s.name = "Skin";
    s.diffuseColor = {0.87f, 0.68f, 0.57f};
    s.closed = false;  // open at the neck
    const std::vector<std::uint32_t> lowerCopy = placeSkinVertices(shape, g, layout, mesh);
    addSkinFaces(layout, lowerCopy, s);
    if (texCoords)
        addSkinTexCoords(shape.anatomy(), g, layout, lowerCopy, s);

    const std::size_t gridEnd = s.positions.size();
    addEars(shape, earBudget, texCoords, mesh, landmarks);
    addSkinLandmarks(shape, landmarks);
    markSkinParts(layout, gridEnd, mesh);
    return mesh;
}

}  // namespace fdp::facegen::detail
