#include "foresight/detail/peak_norm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace foresight::detail {
namespace {

VectorPolynomial from_columns(std::initializer_list<Eigen::Vector3d> columns) {
  VectorPolynomial p(3, static_cast<Eigen::Index>(columns.size()));
  Eigen::Index k = 0;
  for (const Eigen::Vector3d& c : columns) p.col(k++) = c;
  return p;
}

Eigen::Vector3d evaluate(const VectorPolynomial& p, double s) {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (Eigen::Index k = p.cols() - 1; k >= 0; --k) value = value * s + p.col(k);
  return value;
}

double sampled_peak(const VectorPolynomial& p, int samples) {
  double peak = 0.0;
  for (int i = 0; i <= samples; ++i)
    peak = std::max(peak, evaluate(p, static_cast<double>(i) / samples).norm());
  return peak;
}

TEST(PeakNorm, ConstantIsItsNorm) {
  EXPECT_DOUBLE_EQ(peak_norm_on_unit_interval(from_columns({{3.0, 4.0, 0.0}})), 5.0);
}

TEST(PeakNorm, LinearPeaksAtAnEnd) {
  EXPECT_DOUBLE_EQ(peak_norm_on_unit_interval(from_columns({{-2.0, 0, 0}, {1.0, 0, 0}})), 2.0);
  EXPECT_DOUBLE_EQ(peak_norm_on_unit_interval(from_columns({{0, 0, 0}, {0, 0, 3.0}})), 3.0);
}

// The minimum-jerk speed profile 30 s^2 (1 - s)^2 = 30 s^2 - 60 s^3 + 30 s^4 peaks at s = 1/2
// with 30 / 16 = 1.875.
TEST(PeakNorm, MinimumJerkSpeedProfilePeaksMidway) {
  const VectorPolynomial v =
      from_columns({{0, 0, 0}, {0, 0, 0}, {30.0, 0, 0}, {-60.0, 0, 0}, {30.0, 0, 0}});
  EXPECT_NEAR(peak_norm_on_unit_interval(v), 1.875, 1e-14);
}

// 1 - 16 (s - 1/2)^4 has its maximum 1 at s = 1/2, where the derivative of its square has a triple
// root: the eigensolver returns a cluster of nearly real roots there.
TEST(PeakNorm, FindsAFlatInteriorMaximum) {
  // Expanded: 1 - 16 (s^4 - 2 s^3 + 1.5 s^2 - 0.5 s + 1/16).
  const VectorPolynomial v =
      from_columns({{0.0, 0, 0}, {8.0, 0, 0}, {-24.0, 0, 0}, {32.0, 0, 0}, {-16.0, 0, 0}});
  EXPECT_NEAR(peak_norm_on_unit_interval(v), 1.0, 1e-12);
}

// Random quartic vector polynomials against a dense sampling: the peak is never below any sample
// and exceeds the densest sampling by no more than its O(h^2) resolution.
TEST(PeakNorm, MatchesDenseSamplingOnRandomPolynomials) {
  const std::uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  for (int trial = 0; trial < 200; ++trial) {
    VectorPolynomial p(3, 5);
    for (Eigen::Index k = 0; k < p.size(); ++k) p.data()[k] = 10.0 * uniform();
    const double peak = peak_norm_on_unit_interval(p);
    const double dense = sampled_peak(p, 20000);
    EXPECT_GE(peak, dense - 1e-12) << "seed " << seed << " trial " << trial;
    EXPECT_LE(peak, dense + 1e-6 * (1.0 + dense)) << "seed " << seed << " trial " << trial;
  }
}

}  // namespace
}  // namespace foresight::detail
