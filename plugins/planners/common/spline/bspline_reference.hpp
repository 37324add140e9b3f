// Test-only reference: a B-spline evaluated point by point by the Cox-de Boor recursion over its
// knot vector, and its derivatives through the derivative splines. It shares no code with the
// per-segment polynomial matrices under test, so agreeing with it is evidence, not tautology.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace foresight::planners::reference {

/// t_start four times, t_start + k delta_t for k = 1 .. num_pol - 1, t_end four times.
inline std::vector<double> clamped_cubic_knots(int num_pol, double t_start, double delta_t) {
  std::vector<double> knots(4, t_start);
  for (int k = 1; k < num_pol; ++k) knots.push_back(t_start + k * delta_t);
  knots.insert(knots.end(), 4, t_start + num_pol * delta_t);
  return knots;
}

/// N_{i,p}(t); the span [t_i, t_{i+1}) is half open except for the last non-empty one, which also
/// holds t = the last knot.
inline double cox_de_boor(const std::vector<double>& t, int i, int p, double x) {
  const auto k = [&t](int index) { return t[static_cast<std::size_t>(index)]; };
  if (p == 0) {
    if (k(i) < x && x < k(i + 1)) return 1.0;
    if (x == k(i)) return k(i) < k(i + 1) ? 1.0 : 0.0;
    return (x == t.back() && k(i + 1) == t.back() && k(i) < k(i + 1)) ? 1.0 : 0.0;
  }
  double value = 0.0;
  if (k(i + p) > k(i)) value += (x - k(i)) / (k(i + p) - k(i)) * cox_de_boor(t, i, p - 1, x);
  if (k(i + p + 1) > k(i + 1))
    value += (k(i + p + 1) - x) / (k(i + p + 1) - k(i + 1)) * cox_de_boor(t, i + 1, p - 1, x);
  return value;
}

/// The order-th derivative at x of the degree-p spline with control points `points` (columns).
inline Eigen::Vector3d evaluate_bspline(const std::vector<double>& knots,
                                        const Eigen::Matrix3Xd& points, int p, double x,
                                        int order) {
  if (order > 0) {
    if (p == 0) return Eigen::Vector3d::Zero();
    Eigen::Matrix3Xd differences(3, points.cols() - 1);
    for (Eigen::Index i = 0; i + 1 < points.cols(); ++i) {
      const double span =
          knots[static_cast<std::size_t>(i + p + 1)] - knots[static_cast<std::size_t>(i + 1)];
      differences.col(i) = span > 0.0
                               ? Eigen::Vector3d(p * (points.col(i + 1) - points.col(i)) / span)
                               : Eigen::Vector3d::Zero();
    }
    const std::vector<double> inner(knots.begin() + 1, knots.end() - 1);
    return evaluate_bspline(inner, differences, p - 1, x, order - 1);
  }
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    value += cox_de_boor(knots, static_cast<int>(i), p, x) * points.col(i);
  return value;
}

}  // namespace foresight::planners::reference
