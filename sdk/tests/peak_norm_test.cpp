#include "foresight/detail/peak_norm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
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

// One component's peak, by the roots of its own derivative, is the peak norm of that component
// alone (by the squared norm's cascade), and the within-test agrees with it on both sides.
TEST(PeakComponent, MatchesThePeakNormOfTheComponentAlone) {
  const std::uint64_t seed = 20261221;
  std::mt19937_64 rng(seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  for (int trial = 0; trial < 300; ++trial) {
    VectorPolynomial p(3, 1 + trial % 7);
    for (Eigen::Index k = 0; k < p.size(); ++k) p.data()[k] = 10.0 * uniform();
    for (int row = 0; row < 3; ++row) {
      VectorPolynomial alone = VectorPolynomial::Zero(3, p.cols());
      alone.row(row) = p.row(row);
      const double expected = peak_norm_on_unit_interval(alone);
      const double peak = peak_component_on_unit_interval(p, row);
      EXPECT_NEAR(peak, expected, 1e-12 * (1.0 + expected)) << "trial " << trial << " row " << row;
      EXPECT_TRUE(component_within_on_unit_interval(p, row, peak * (1.0 + 1e-12)));
      EXPECT_FALSE(component_within_on_unit_interval(p, row, peak * (1.0 - 1e-9)))
          << "trial " << trial << " row " << row;
    }
  }
}

// The minimum-jerk speed profile again, as one axis: 1.875 at s = 1/2; and -2 + s peaks at 2.
TEST(PeakComponent, ClosedForms) {
  const VectorPolynomial v =
      from_columns({{0, -2.0, 0}, {0, 1.0, 0}, {30.0, 0, 0}, {-60.0, 0, 0}, {30.0, 0, 0}});
  EXPECT_NEAR(peak_component_on_unit_interval(v, 0), 1.875, 1e-14);
  EXPECT_DOUBLE_EQ(peak_component_on_unit_interval(v, 1), 2.0);
  EXPECT_EQ(peak_component_on_unit_interval(v, 2), 0.0);
  VectorPolynomial bad = v;
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(peak_component_on_unit_interval(bad, 1)));
  EXPECT_FALSE(component_within_on_unit_interval(bad, 1, 1e9));
  EXPECT_NEAR(peak_component_on_unit_interval(bad, 0), 1.875, 1e-14) << "another row's NaN";
}

TEST(PeakNorm, AnInfiniteBoundHoldsForFiniteCoefficientsOnly) {
  const double infinity = std::numeric_limits<double>::infinity();
  VectorPolynomial v = from_columns({{1e300, 0, 0}, {0, 1e300, 0}});
  EXPECT_TRUE(norm_within_on_unit_interval(v, infinity));
  v(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(norm_within_on_unit_interval(v, infinity));
}

}  // namespace
}  // namespace foresight::detail
