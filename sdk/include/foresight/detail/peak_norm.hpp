// The largest Euclidean norm a 3-vector polynomial reaches on the unit interval: the exact limit
// check behind kinematic_limits.hpp and minimum_jerk.hpp.
//
// Limits on norms (|v| <= v_max, |a| <= a_max) need max_{s in [0,1]} |V(s)| for a vector
// polynomial V. The square q(s) = |V(s)|^2 is a scalar polynomial; its maximum is at an end of the
// interval or at a real root of q'(s) where q' changes sign. Those roots are isolated exactly by
// the derivative cascade: between two consecutive sign changes of q'' (found the same way, down to
// a linear polynomial), q' is monotone and has at most one root, which a safeguarded Newton
// iteration (bisection whenever a Newton step would leave the bracket or converge slowly) pins to
// the last bit. Roots of even multiplicity, where a derivative touches zero without changing sign,
// are not extrema and are not needed as dividers, so missing them is harmless. No eigensolver, no
// allocation: a degree-8 peak costs a few microseconds.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace foresight::detail {

/// Column k holds the coefficients of s^k for the three components; at most degree 6 (the
/// velocity of a degree-7 trajectory piece).
using VectorPolynomial = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 7>;

namespace peak_norm {

inline constexpr int kMaxDegree = 12;  // |V|^2 for V of degree 6
inline constexpr int kSamples = 16;    // intervals of the sampling pre-check
inline constexpr int kMaxRootIterations = 100;

/// A scalar polynomial of degree <= kMaxDegree in ascending powers.
struct Polynomial {
  std::array<double, kMaxDegree + 1> c{};
  int degree = 0;

  double operator()(double s) const {
    double value = 0.0;
    for (int k = degree; k >= 0; --k) value = value * s + c[static_cast<std::size_t>(k)];
    return value;
  }

  Polynomial derivative() const {
    Polynomial d;
    d.degree = std::max(0, degree - 1);
    for (int k = 1; k <= degree; ++k)
      d.c[static_cast<std::size_t>(k - 1)] =
          static_cast<double>(k) * c[static_cast<std::size_t>(k)];
    return d;
  }
};

/// The points of [0, 1] where p changes sign (or is exactly zero), in increasing order.
struct Roots {
  std::array<double, kMaxDegree + 2> at{};
  int count = 0;
  void add(double s) {
    const bool is_new = count == 0 || s > at[static_cast<std::size_t>(count - 1)];
    if (is_new && count < static_cast<int>(at.size())) at[static_cast<std::size_t>(count++)] = s;
  }
};

/// The root of p in [a, b], where p(a) and p(b) have opposite signs: Newton steps while they stay
/// inside the bracket and at least halve the step before last, bisection otherwise (the
/// safeguarded Newton iteration of Numerical Recipes' rtsafe). Bisection takes over near a
/// multiple root, where Newton alone converges only linearly.
inline double bracketed_root(const Polynomial& p, const Polynomial& slope, double a, double b,
                             double value_at_a) {
  if (value_at_a > 0.0) std::swap(a, b);  // now p(a) < 0 < p(b), whichever is left
  double x = 0.5 * (a + b);
  double step_before = std::abs(b - a);
  double step = step_before;
  double value = p(x);
  double derivative = slope(x);
  for (int i = 0; i < kMaxRootIterations && value != 0.0; ++i) {
    const bool newton_leaves_bracket =
        ((x - b) * derivative - value) * ((x - a) * derivative - value) > 0.0;
    const bool newton_is_slow = std::abs(2.0 * value) > std::abs(step_before * derivative);
    step_before = step;
    if (newton_leaves_bracket || newton_is_slow) {
      step = 0.5 * (b - a);
      x = a + step;
    } else {
      step = value / derivative;
      x -= step;
    }
    if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(x)))
      return x;
    value = p(x);
    derivative = slope(x);
    (value < 0.0 ? a : b) = x;
  }
  return x;
}

inline Roots sign_changes_on_unit_interval(const Polynomial& p) {
  Roots roots;
  if (p.degree == 0) return roots;
  // p is monotone between consecutive sign changes of p'.
  const Polynomial slope = p.derivative();
  const Roots turns = sign_changes_on_unit_interval(slope);
  double a = 0.0;
  double value_at_a = p(a);
  if (value_at_a == 0.0) roots.add(a);
  for (int i = 0; i <= turns.count; ++i) {
    const double b = i < turns.count ? turns.at[static_cast<std::size_t>(i)] : 1.0;
    const double value_at_b = p(b);
    if (value_at_b == 0.0) {
      roots.add(b);
    } else if (value_at_a != 0.0 && (value_at_a < 0.0) != (value_at_b < 0.0)) {
      roots.add(bracketed_root(p, slope, a, b, value_at_a));
    }
    a = b;
    value_at_a = value_at_b;
  }
  return roots;
}

/// |V(s)|^2 as one scalar polynomial.
inline Polynomial squared_norm(const VectorPolynomial& v) {
  Polynomial q;
  q.degree = std::max(0, 2 * (static_cast<int>(v.cols()) - 1));
  for (Eigen::Index i = 0; i < v.cols(); ++i)
    for (Eigen::Index j = 0; j < v.cols(); ++j)
      q.c[static_cast<std::size_t>(i + j)] += v.col(i).dot(v.col(j));
  return q;
}

inline double squared_norm_at(const VectorPolynomial& v, double s) {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (Eigen::Index k = v.cols() - 1; k >= 0; --k) value = value * s + v.col(k);
  return value.squaredNorm();
}

}  // namespace peak_norm

/// max over s in [0, 1] of |V(s)|; NaN when a coefficient is not finite.
inline double peak_norm_on_unit_interval(const VectorPolynomial& coefficients) {
  using peak_norm::Polynomial;
  if (coefficients.cols() == 0) return 0.0;
  if (!coefficients.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const Polynomial q = peak_norm::squared_norm(coefficients);
  double peak = std::max(q(0.0), q(1.0));
  const peak_norm::Roots extrema = peak_norm::sign_changes_on_unit_interval(q.derivative());
  for (int i = 0; i < extrema.count; ++i)
    peak = std::max(peak, q(extrema.at[static_cast<std::size_t>(i)]));
  return std::sqrt(std::max(0.0, peak));
}

namespace peak_norm {

/// Row `row` of `v` as a scalar polynomial.
inline Polynomial component(const VectorPolynomial& v, int row) {
  Polynomial p;
  p.degree = std::max(0, static_cast<int>(v.cols()) - 1);
  for (Eigen::Index k = 0; k < v.cols(); ++k) p.c[static_cast<std::size_t>(k)] = v(row, k);
  return p;
}

}  // namespace peak_norm

/// max over s in [0, 1] of |V_row(s)|, one component of V; NaN when a coefficient of it is not
/// finite. Its extrema are at the roots of its own derivative: a cascade of degree d - 1 instead of
/// the squared norm's 2d - 1.
inline double peak_component_on_unit_interval(const VectorPolynomial& coefficients, int row) {
  if (coefficients.cols() == 0) return 0.0;
  if (!coefficients.row(row).allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const peak_norm::Polynomial p = peak_norm::component(coefficients, row);
  double peak = std::max(std::abs(p(0.0)), std::abs(p(1.0)));
  const peak_norm::Roots extrema = peak_norm::sign_changes_on_unit_interval(p.derivative());
  for (int i = 0; i < extrema.count; ++i)
    peak = std::max(peak, std::abs(p(extrema.at[static_cast<std::size_t>(i)])));
  return peak;
}

/// Whether |V_row(s)| <= bound for every s in [0, 1] (false when a coefficient of it is not
/// finite): the samples of norm_within_on_unit_interval() first, then the exact peak.
inline bool component_within_on_unit_interval(const VectorPolynomial& coefficients, int row,
                                              double bound) {
  const peak_norm::Polynomial p = peak_norm::component(coefficients, row);
  const double squared_bound = bound * bound;
  for (int i = 0; i <= peak_norm::kSamples; ++i) {
    const double value = p(static_cast<double>(i) / peak_norm::kSamples);
    if (value * value > squared_bound) return false;
  }
  return peak_component_on_unit_interval(coefficients, row) <= bound;
}

/// Whether |V(s)| <= bound for every s in [0, 1] (false for coefficients that are not finite).
/// Cheaper than peak_norm_on_unit_interval() when the answer is no: evenly spaced samples are
/// checked before the exact peak is computed; an infinite bound needs no peak.
inline bool norm_within_on_unit_interval(const VectorPolynomial& coefficients, double bound) {
  if (bound == std::numeric_limits<double>::infinity()) return coefficients.allFinite();
  const double squared_bound = bound * bound;
  for (int i = 0; i <= peak_norm::kSamples; ++i)
    if (peak_norm::squared_norm_at(coefficients, static_cast<double>(i) / peak_norm::kSamples) >
        squared_bound)
      return false;
  return peak_norm_on_unit_interval(coefficients) <= bound;
}

}  // namespace foresight::detail
