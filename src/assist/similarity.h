#pragma once

// A similarity transform x -> scale * rotation * x + translation (rotation proper: no reflection), and its
// least-squares fit to point pairs (Horn's closed form with Umeyama's scale). Plain C++20 + GLM.

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <span>

namespace fdp::assist {

struct Similarity {
    double scale = 1.0;
    glm::dmat3 rotation{1.0};
    glm::dvec3 translation{0.0};

    glm::dvec3 apply(const glm::dvec3& p) const { return scale * (rotation * p) + translation; }
    glm::vec3 apply(const glm::vec3& p) const { return glm::vec3(apply(glm::dvec3(p))); }
    // The transform that undoes this one; scale must not be 0.
    Similarity inverse() const;
    // (this after first)(x) = this(first(x)).
    Similarity after(const Similarity& first) const;
};

// The similarity that maps `from[i]` closest to `to[i]` in the (weighted) least-squares sense. `weights` is empty
// (all 1) or one non-negative weight per pair. Empty when there are fewer than 3 pairs of positive weight, when
// the sizes differ, or when the weighted `from` points are collinear (the rotation is then not determined).
std::optional<Similarity> fitSimilarity(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                                        std::span<const double> weights = {});

// As fitSimilarity, but keeps `scale` fixed at 1 (a rigid motion).
std::optional<Similarity> fitRigid(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                                   std::span<const double> weights = {});

}  // namespace fdp::assist
