#include "world/natural_cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace foresight::detail {
namespace {

void check_samples(const std::vector<double>& times, const std::vector<Vec3>& values) {
  if (times.size() != values.size()) {
    throw std::invalid_argument("NaturalCubicSpline: times and values differ in length");
  }
  if (times.size() < 2) {
    throw std::invalid_argument("NaturalCubicSpline: needs at least two samples");
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || !values[i].allFinite()) {
      throw std::invalid_argument("NaturalCubicSpline: sample " + std::to_string(i) +
                                  " is not finite");
    }
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw std::invalid_argument("NaturalCubicSpline: times must be strictly increasing (sample " +
                                  std::to_string(i) + ")");
    }
  }
}

/// Second derivatives M of the natural spline: M_0 = M_{n-1} = 0 and, for each interior knot,
///   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i - slope_{i-1}),
/// a diagonally dominant tridiagonal system solved by the Thomas algorithm.
std::vector<Vec3> natural_second_derivatives(const std::vector<double>& t,
                                             const std::vector<Vec3>& y) {
  const std::size_t n = t.size();
  std::vector<Vec3> m(n, Vec3::Zero());
  if (n < 3) return m;
  std::vector<double> upper(n, 0.0);
  std::vector<Vec3> rhs(n, Vec3::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h_before = t[i] - t[i - 1];
    const double h_after = t[i + 1] - t[i];
    const Vec3 jump = 6.0 * ((y[i + 1] - y[i]) / h_after - (y[i] - y[i - 1]) / h_before);
    const double pivot = 2.0 * (h_before + h_after) - h_before * upper[i - 1];
    upper[i] = h_after / pivot;
    rhs[i] = (jump - h_before * rhs[i - 1]) / pivot;
  }
  for (std::size_t i = n - 2; i >= 1; --i) m[i] = rhs[i] - upper[i] * m[i + 1];
  return m;
}

}  // namespace

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> times, std::vector<Vec3> values) {
  check_samples(times, values);
  times_ = std::move(times);
  values_ = std::move(values);
  second_derivatives_ = natural_second_derivatives(times_, values_);
}

std::size_t NaturalCubicSpline::interval(double t) const {
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  const auto index = static_cast<std::size_t>(std::distance(times_.begin(), after));
  return std::clamp<std::size_t>(index, 1, times_.size() - 1) - 1;
}

Vec3 NaturalCubicSpline::value(double t) const {
  const std::size_t i = interval(t);
  const double h = times_[i + 1] - times_[i];
  const double a = times_[i + 1] - t;
  const double b = t - times_[i];
  const Vec3& m0 = second_derivatives_[i];
  const Vec3& m1 = second_derivatives_[i + 1];
  return (m0 * (a * a * a) + m1 * (b * b * b)) / (6.0 * h) + (values_[i] / h - m0 * (h / 6.0)) * a +
         (values_[i + 1] / h - m1 * (h / 6.0)) * b;
}

Vec3 NaturalCubicSpline::derivative(double t) const {
  const std::size_t i = interval(t);
  const double h = times_[i + 1] - times_[i];
  const double a = times_[i + 1] - t;
  const double b = t - times_[i];
  const Vec3& m0 = second_derivatives_[i];
  const Vec3& m1 = second_derivatives_[i + 1];
  return (m1 * (b * b) - m0 * (a * a)) / (2.0 * h) + (values_[i + 1] - values_[i]) / h -
         (m1 - m0) * (h / 6.0);
}

}  // namespace foresight::detail
