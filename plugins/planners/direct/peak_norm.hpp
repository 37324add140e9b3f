// The largest Euclidean norm a 3-vector polynomial reaches on the unit interval.
//
// The direct planner checks speed and acceleration limits on norms (|v| <= v_max, |a| <= a_max),
// not per axis, so it needs max_{s in [0,1]} |V(s)| for a vector polynomial V. The square
// q(s) = |V(s)|^2 is a scalar polynomial; its maximum is at an end of the interval or at a real
// root of q'(s) where q' changes sign. Those roots are isolated exactly by the derivative cascade:
// between two consecutive sign changes of q'' (found the same way, down to a linear
// polynomial), q' is monotone and has at most one root, which a safeguarded Newton iteration
// (bisection whenever a Newton step would leave the bracket or converge slowly) pins to the last
// bit.
// Roots of even multiplicity, where a derivative touches zero without changing sign, are not
// extrema and are not needed as dividers, so missing them is harmless. No eigensolver, no
// allocation: a degree-8 peak costs a few microseconds.
#pragma once

#include <Eigen/Core>

namespace foresight::detail {

/// Column k holds the coefficients of s^k for the three components; at most degree 4.
using VectorPolynomial = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 5>;

/// max over s in [0, 1] of |V(s)|.
double peak_norm_on_unit_interval(const VectorPolynomial& coefficients);

/// Whether |V(s)| <= bound for every s in [0, 1]. Cheaper than peak_norm_on_unit_interval() when
/// the answer is no: evenly spaced samples are checked before the exact peak is computed.
bool norm_within_on_unit_interval(const VectorPolynomial& coefficients, double bound);

}  // namespace foresight::detail
