// Polynomial bases on u in [0, 1] whose control points (vertices) bound the curve: MINVO (the
// smallest simplex enclosing a polynomial segment; 2.36x smaller than Bezier for cubics),
// Bezier (Bernstein), and the B-spline itself.
//
// Convention: a basis of degree n is an (n+1) x (n+1) matrix A whose row i holds the coefficients
// of the i-th basis polynomial in ascending powers [1, u, ..., u^n]. A curve with vertices V
// (3 x (n+1), one per column) is V * A * [1, u, ..., u^n]'. Each row set is a partition of unity
// (the columns of A sum to e_0) and non-negative on [0, 1], so the curve is in the hull of V.
#pragma once

#include <Eigen/Core>
#include <string>

namespace foresight::planners {

enum class Basis { minvo = 0, bezier = 1, b_spline = 2 };
inline constexpr int kBasisCount = 3;

const char* to_string(Basis basis);
/// Parses "MINVO", "BEZIER", "B_SPLINE" (MADER's names, any case); throws std::invalid_argument.
Basis basis_from_string(const std::string& name);

/// The MINVO basis of degree 3 (position) and 2 (velocity), and the Bernstein bases.
const Eigen::Matrix4d& minvo_cubic();
const Eigen::Matrix3d& minvo_quadratic();
const Eigen::Matrix4d& bernstein_cubic();
const Eigen::Matrix3d& bernstein_quadratic();

/// Bernstein basis of any degree (for hulls of other agents' pieces, degree up to 7).
Eigen::MatrixXd bernstein(int degree);

}  // namespace foresight::planners
