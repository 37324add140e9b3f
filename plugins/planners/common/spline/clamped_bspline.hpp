// The polynomial pieces of a clamped uniform B-spline, derived by Cox-de Boor on its knot vector.
//
// MADER tabulates these per-segment matrices for num_pol = 4 only and reuses them for other
// lengths (wrong for num_pol != 4), and broadcasts every segment with the uniform matrix (wrong on
// the clamped first segments). Deriving each segment from the knots avoids both.
//
// Time is in units of the knot spacing: the knots are 0 (degree + 1 times), 1, ...,
// num_segments - 1, num_segments (degree + 1 times), and segment j is [j, j + 1] with local
// parameter u = t - j in [0, 1].
#pragma once

#include <Eigen/Core>
#include <vector>

namespace foresight::planners::detail {

/// The clamped uniform knot vector (num_segments + 2 degree + 1 knots); num_segments >= 1.
std::vector<double> clamped_uniform_knots(int degree, int num_segments);

/// (degree + 1) x (degree + 1): row r holds the coefficients, in ascending powers of u, of the
/// basis function of control point j + r on segment j (the only degree + 1 that are non-zero
/// there). Throws std::invalid_argument for a degree < 0, num_segments < 1 or a segment out of
/// range.
Eigen::MatrixXd clamped_segment_basis(int degree, int num_segments, int segment);

}  // namespace foresight::planners::detail
