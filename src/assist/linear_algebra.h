#pragma once

// The small dense linear algebra the suggestion engine needs (a 3x3 or 4x4 symmetric eigenproblem, a linear
// system of at most a few hundred unknowns), in double precision. Plain C++20.

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace fdp::assist {

// Eigen decomposition of the symmetric n x n matrix `a` (row-major, n*n values) by cyclic Jacobi rotations.
// Returns the eigenvalues in descending order; `vectors`, when given, receives the matching unit eigenvectors
// as its rows (row-major, n*n). Non-finite input gives non-finite output.
std::vector<double> symmetricEigen(const std::vector<double>& a, int n, std::vector<double>* vectors = nullptr);

// True when the points span space: 4 or more whose covariance has a clear third direction (not all in one plane
// or on one line).
bool spansSpace(std::span<const glm::dvec3> points);

// Solves a x = b for the n x n matrix `a` (row-major) by Gaussian elimination with partial pivoting. Returns
// false, leaving `x` unspecified, when `a` is singular to working precision.
bool solveLinear(std::vector<double> a, std::vector<double> b, int n, std::vector<double>& x);

}  // namespace fdp::assist
