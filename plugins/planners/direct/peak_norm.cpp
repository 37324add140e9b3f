#include "peak_norm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace foresight::detail {
namespace {

constexpr int kMaxDegree = 8;  // |V|^2 for V of degree 4
constexpr int kSamples = 16;   // intervals of the sampling pre-check
constexpr int kMaxRootIterations = 100;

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
double bracketed_root(const Polynomial& p, const Polynomial& slope, double a, double b,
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

Roots sign_changes_on_unit_interval(const Polynomial& p) {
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
Polynomial squared_norm(const VectorPolynomial& v) {
  Polynomial q;
  q.degree = std::max(0, 2 * (static_cast<int>(v.cols()) - 1));
  for (Eigen::Index i = 0; i < v.cols(); ++i)
    for (Eigen::Index j = 0; j < v.cols(); ++j)
      q.c[static_cast<std::size_t>(i + j)] += v.col(i).dot(v.col(j));
  return q;
}

double squared_norm_at(const VectorPolynomial& v, double s) {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (Eigen::Index k = v.cols() - 1; k >= 0; --k) value = value * s + v.col(k);
  return value.squaredNorm();
}

}  // namespace

double peak_norm_on_unit_interval(const VectorPolynomial& coefficients) {
  if (coefficients.cols() == 0) return 0.0;
  const Polynomial q = squared_norm(coefficients);
  double peak = std::max(q(0.0), q(1.0));
  const Roots extrema = sign_changes_on_unit_interval(q.derivative());
  for (int i = 0; i < extrema.count; ++i)
    peak = std::max(peak, q(extrema.at[static_cast<std::size_t>(i)]));
  return std::sqrt(std::max(0.0, peak));
}

bool norm_within_on_unit_interval(const VectorPolynomial& coefficients, double bound) {
  const double squared_bound = bound * bound;
  for (int i = 0; i <= kSamples; ++i)
    if (squared_norm_at(coefficients, static_cast<double>(i) / kSamples) > squared_bound)
      return false;
  return peak_norm_on_unit_interval(coefficients) <= bound;
}

}  // namespace foresight::detail
