#include "linear_algebra.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fdp::assist {

std::vector<double> symmetricEigen(const std::vector<double>& input, int n, std::vector<double>* vectors)
{
    std::vector<double> a = input;
    std::vector<double> v(std::size_t(n * n), 0.0);
    for (int i = 0; i < n; ++i)
        v[std::size_t(i * n + i)] = 1.0;
    const auto at = [n](std::vector<double>& m, int r, int c) -> double& { return m[std::size_t(r * n + c)]; };
    for (int sweep = 0; sweep < 64; ++sweep) {
        double off = 0.0;
        for (int p = 0; p < n; ++p)
            for (int q = p + 1; q < n; ++q)
                off += at(a, p, q) * at(a, p, q);
        if (!(off > 1e-300))
            break;
        for (int p = 0; p < n; ++p)
            for (int q = p + 1; q < n; ++q) {
                const double apq = at(a, p, q);
                if (std::abs(apq) < 1e-300)
                    continue;
                const double theta = (at(a, q, q) - at(a, p, p)) / (2.0 * apq);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < n; ++k) {
                    const double akp = at(a, k, p), akq = at(a, k, q);
                    at(a, k, p) = c * akp - s * akq;
                    at(a, k, q) = s * akp + c * akq;
                }
                for (int k = 0; k < n; ++k) {
                    const double apk = at(a, p, k), aqk = at(a, q, k);
                    at(a, p, k) = c * apk - s * aqk;
                    at(a, q, k) = s * apk + c * aqk;
                }
                for (int k = 0; k < n; ++k) {
                    const double vkp = at(v, k, p), vkq = at(v, k, q);
                    at(v, k, p) = c * vkp - s * vkq;
                    at(v, k, q) = s * vkp + c * vkq;
                }
            }
    }
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int i, int j) { return at(a, i, i) > at(a, j, j); });
    std::vector<double> values(static_cast<std::size_t>(n));
    if (vectors)
        vectors->assign(std::size_t(n * n), 0.0);
    for (int r = 0; r < n; ++r) {
        const int i = order[std::size_t(r)];
        values[std::size_t(r)] = at(a, i, i);
        if (vectors)
            for (int k = 0; k < n; ++k)
                (*vectors)[std::size_t(r * n + k)] = at(v, k, i);
    }
    return values;
}

bool solveLinear(std::vector<double> a, std::vector<double> b, int n, std::vector<double>& x)
{
    double largest = 0.0;
    for (double value : a)
        largest = std::max(largest, std::abs(value));
    if (!(largest > 0.0) || !std::isfinite(largest))
        return false;
    const auto at = [&a, n](int r, int c) -> double& { return a[std::size_t(r * n + c)]; };
    for (int col = 0; col < n; ++col) {
        int pivot = col;
        for (int r = col + 1; r < n; ++r)
            if (std::abs(at(r, col)) > std::abs(at(pivot, col)))
                pivot = r;
        if (std::abs(at(pivot, col)) <= 1e-13 * largest)
            return false;
        if (pivot != col) {
            for (int c = 0; c < n; ++c)
                std::swap(at(col, c), at(pivot, c));
            std::swap(b[std::size_t(col)], b[std::size_t(pivot)]);
        }
        for (int r = col + 1; r < n; ++r) {
            const double f = at(r, col) / at(col, col);
            if (f == 0.0)
                continue;
            for (int c = col; c < n; ++c)
                at(r, c) -= f * at(col, c);
            b[std::size_t(r)] -= f * b[std::size_t(col)];
        }
    }
    x.assign(std::size_t(n), 0.0);
    for (int r = n - 1; r >= 0; --r) {
        double sum = b[std::size_t(r)];
        for (int c = r + 1; c < n; ++c)
            sum -= at(r, c) * x[std::size_t(c)];
        x[std::size_t(r)] = sum / at(r, r);
    }
    return true;
}

bool spansSpace(std::span<const glm::dvec3> points)
{
    if (points.size() < 4)
        return false;
    glm::dvec3 c(0.0);
    for (const glm::dvec3& p : points)
        c += p;
    c /= double(points.size());
    std::vector<double> cov(9, 0.0);
    for (const glm::dvec3& p : points)
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                cov[std::size_t(r * 3 + k)] += (p - c)[r] * (p - c)[k];
    const std::vector<double> values = symmetricEigen(cov, 3);
    return values[0] > 0.0 && values[2] > 1e-4 * values[0];
}

}  // namespace fdp::assist
