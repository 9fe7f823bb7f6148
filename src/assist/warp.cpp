#include "warp.h"

#include "linear_algebra.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace fdp::assist {

Warp::Warp(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, const WarpOptions& options)
{
    const std::size_t n = from.size();
    if (n == 0 || to.size() != n)
        return;
    glm::dvec3 meanShift(0.0);
    for (std::size_t i = 0; i < n; ++i)
        meanShift += to[i] - from[i];
    meanShift /= double(n);
    if (n == 1) {
        m_translation = meanShift;
        return;
    }
    if (options.localWidth > 0.0) {
        solveLocal(from, to, options);
        return;
    }
    const bool affine = options.affine && spansSpace(from);
    const int polynomial = affine ? 4 : 1;
    const int size = int(n) + polynomial;
    double spacing = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            spacing += glm::length(from[i] - from[j]);
    spacing /= double(n * (n - 1) / 2);
    std::vector<double> a(std::size_t(size * size), 0.0);
    const auto at = [&](int r, int c) -> double& { return a[std::size_t(r * size + c)]; };
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j)
            at(int(i), int(j)) = glm::length(from[i] - from[j]);
        at(int(i), int(i)) += options.smoothing * spacing;
        at(int(i), int(n)) = at(int(n), int(i)) = 1.0;
        if (affine)
            for (int k = 0; k < 3; ++k)
                at(int(i), int(n) + 1 + k) = at(int(n) + 1 + k, int(i)) = from[i][k];
    }
    std::vector<double> solution[3];
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> b(std::size_t(size), 0.0);
        for (std::size_t i = 0; i < n; ++i)
            b[i] = (to[i] - from[i])[axis];
        if (!solveLinear(a, b, size, solution[axis])) {
            m_translation = meanShift;
            return;
        }
    }
    m_centres.assign(from.begin(), from.end());
    m_weights.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        m_weights[i] = {solution[0][i], solution[1][i], solution[2][i]};
    for (int axis = 0; axis < 3; ++axis) {
        m_translation[axis] = solution[axis][n];
        if (affine)
            for (int k = 0; k < 3; ++k)
                m_linear[k][axis] = solution[axis][n + 1 + std::size_t(k)];  // column k, row axis
    }
}

void Warp::solveLocal(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to, const WarpOptions& options)
{
    const std::size_t n = from.size();
    const int size = int(n);
    const double k = 1.0 / (2.0 * options.localWidth * options.localWidth);
    std::vector<double> a(n * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            const glm::dvec3 d = from[i] - from[j];
            a[i * n + j] = std::exp(-k * glm::dot(d, d));
        }
        a[i * n + i] += options.smoothing;
    }
    std::vector<double> solution[3];
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> b(n);
        for (std::size_t i = 0; i < n; ++i)
            b[i] = (to[i] - from[i])[axis];
        if (!solveLinear(a, b, size, solution[axis]))
            return;  // coincident pairs: the identity
    }
    m_localWidth = options.localWidth;
    m_centres.assign(from.begin(), from.end());
    m_weights.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        m_weights[i] = {solution[0][i], solution[1][i], solution[2][i]};
}

glm::dvec3 Warp::apply(const glm::dvec3& p) const
{
    glm::dvec3 shift = m_translation + m_linear * p;
    if (m_localWidth > 0.0) {
        const double k = 1.0 / (2.0 * m_localWidth * m_localWidth);
        for (std::size_t i = 0; i < m_centres.size(); ++i) {
            const glm::dvec3 d = p - m_centres[i];
            shift += m_weights[i] * std::exp(-k * glm::dot(d, d));
        }
        return p + shift;
    }
    for (std::size_t i = 0; i < m_centres.size(); ++i)
        shift += m_weights[i] * glm::length(p - m_centres[i]);
    return p + shift;
}

}  // namespace fdp::assist
