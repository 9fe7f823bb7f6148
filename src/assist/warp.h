#pragma once

// A smooth warp of space through point pairs: a thin-plate spline in 3D (kernel |r|, the biharmonic one) on the
// displacements, with an affine part when the pairs span space (4 or more, not coplanar) and a translation only
// otherwise. Regularised: `smoothing` > 0 lets the warp pass near rather than through its pairs, which keeps a
// mis-clicked point from folding space. Plain C++20 + GLM.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::assist {

struct WarpOptions {
    // Added to the kernel matrix's diagonal, in units of the pairs' mean spacing. 0: exact interpolation.
    double smoothing = 0.0;
    // False: no affine part even with enough pairs (a translation, then the kernel). An affine part fitted to a
    // few points of the face's front can shear the back of the head; the similarity fitted before the warp
    // already carries the global part.
    bool affine = true;
    // > 0: a local correction instead: a Gaussian kernel of this width (model units), no polynomial part, so the
    // shift at the pairs fades to nothing a few widths away. For the leftovers of a surface registration, which
    // is right away from its anchors.
    double localWidth = 0.0;
};

class Warp {
public:
    // The identity.
    Warp() = default;
    // Through from[i] -> to[i]. Equal sizes; with no pairs, or when the system is singular (coincident `from`
    // points), the identity, or a pure translation by the mean displacement when that can be computed.
    Warp(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, const WarpOptions& options = {});

    glm::dvec3 apply(const glm::dvec3& p) const;
    bool identity() const { return m_centres.empty() && m_translation == glm::dvec3(0.0); }

private:
    void solveLocal(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, const WarpOptions& options);

    std::vector<glm::dvec3> m_centres;
    std::vector<glm::dvec3> m_weights;
    glm::dmat3 m_linear{0.0};  // displacement's linear part; 0 without an affine part
    glm::dvec3 m_translation{0.0};
    double m_localWidth = 0.0;  // > 0: Gaussian kernel
};

}  // namespace fdp::assist
