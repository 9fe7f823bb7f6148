#include "similarity.h"

#include "linear_algebra.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <vector>

namespace fdp::assist {
namespace {

std::optional<Similarity> fit(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                              std::span<const double> weights, bool withScale)
{
    if (from.size() != to.size() || (!weights.empty() && weights.size() != from.size()))
        return std::nullopt;
    const auto w = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
    double total = 0.0;
    int positive = 0;
    glm::dvec3 cf(0.0), ct(0.0);
    for (std::size_t i = 0; i < from.size(); ++i) {
        if (!(w(i) > 0.0))
            continue;
        total += w(i);
        ++positive;
        cf += w(i) * from[i];
        ct += w(i) * to[i];
    }
    if (positive < 3)
        return std::nullopt;
    cf /= total;
    ct /= total;
    // Cross-covariance S[a][b] = sum w (from - cf)[a] (to - ct)[b], and the spread of `from`.
    double s[3][3] = {};
    double spread = 0.0;
    std::vector<double> cov(9, 0.0);
    for (std::size_t i = 0; i < from.size(); ++i) {
        if (!(w(i) > 0.0))
            continue;
        const glm::dvec3 a = from[i] - cf, b = to[i] - ct;
        spread += w(i) * glm::dot(a, a);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                s[r][c] += w(i) * a[r] * b[c];
                cov[std::size_t(r * 3 + c)] += w(i) * a[r] * a[c];
            }
    }
    const std::vector<double> shape = symmetricEigen(cov, 3);
    if (!(shape[1] > 1e-12 * shape[0]) || !(spread > 0.0))
        return std::nullopt;  // collinear: a rotation about the line is free
    // Horn: the rotation's quaternion is the eigenvector of the largest eigenvalue of N.
    const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2],
                 szx = s[2][0], szy = s[2][1], szz = s[2][2];
    const std::vector<double> n = {sxx + syy + szz, syz - szy,       szx - sxz,        sxy - syx,
                                   syz - szy,       sxx - syy - szz, sxy + syx,        szx + sxz,
                                   szx - sxz,       sxy + syx,       -sxx + syy - szz, syz + szy,
                                   sxy - syx,       szx + sxz,       syz + szy,        -sxx - syy + szz};
    std::vector<double> vectors;
    symmetricEigen(n, 4, &vectors);
    const glm::dquat q = glm::normalize(glm::dquat(vectors[0], vectors[1], vectors[2], vectors[3]));
    Similarity result;
    result.rotation = glm::mat3_cast(q);
    if (withScale) {
        double projected = 0.0;
        for (std::size_t i = 0; i < from.size(); ++i)
            if (w(i) > 0.0)
                projected += w(i) * glm::dot(to[i] - ct, result.rotation * (from[i] - cf));
        result.scale = projected / spread;
        if (!(result.scale > 0.0))
            return std::nullopt;
    }
    result.translation = ct - result.scale * (result.rotation * cf);
    return result;
}

}  // namespace

Similarity Similarity::inverse() const
{
    Similarity inv;
    inv.scale = 1.0 / scale;
    inv.rotation = glm::transpose(rotation);
    inv.translation = -(inv.scale * (inv.rotation * translation));
    return inv;
}

Similarity Similarity::after(const Similarity& first) const
{
    Similarity c;
    c.scale = scale * first.scale;
    c.rotation = rotation * first.rotation;
    c.translation = apply(first.translation);
    return c;
}

std::optional<Similarity> fitSimilarity(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                                        std::span<const double> weights)
{
    return fit(from, to, weights, true);
}

std::optional<Similarity> fitRigid(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to,
                                   std::span<const double> weights)
{
    return fit(from, to, weights, false);
}

}  // namespace fdp::assist
