// NaturalCubicSpline against a spline derived by hand, and its defining properties.
#include "world/natural_cubic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace foresight::detail {
namespace {

// Knots t = 0, 1, 3 with x = 0, 1, 0. The natural spline's second derivative at t = 1 solves
// 1*0 + 2*(1+2)*M + 2*0 = 6*((0-1)/2 - (1-0)/1), so M = -3/2, which gives
//   x(t) = -t^3/4 + 5t/4            on [0, 1],
//   x(t) = -(3-t)^3/8 + (3-t)       on [1, 3].
// y = 2t + 1 is linear and z = 5 constant: the natural spline reproduces both exactly.
double hand_x(double t) {
  return t <= 1.0 ? -0.25 * t * t * t + 1.25 * t : -0.125 * std::pow(3.0 - t, 3) + (3.0 - t);
}
double hand_dx(double t) {
  return t <= 1.0 ? -0.75 * t * t + 1.25 : 0.375 * (3.0 - t) * (3.0 - t) - 1.0;
}

NaturalCubicSpline three_point_spline() {
  return NaturalCubicSpline({0.0, 1.0, 3.0},
                            {Vec3(0.0, 1.0, 5.0), Vec3(1.0, 3.0, 5.0), Vec3(0.0, 7.0, 5.0)});
}

TEST(NaturalCubicSpline, MatchesTheHandDerivedThreePointSpline) {
  const NaturalCubicSpline spline = three_point_spline();
  for (double t = 0.0; t <= 3.0; t += 0.125) {
    const Vec3 q = spline.value(t);
    const Vec3 v = spline.derivative(t);
    EXPECT_NEAR(q.x(), hand_x(t), 1e-14) << "t = " << t;
    EXPECT_NEAR(q.y(), 2.0 * t + 1.0, 1e-14) << "t = " << t;
    EXPECT_NEAR(q.z(), 5.0, 1e-14) << "t = " << t;
    EXPECT_NEAR(v.x(), hand_dx(t), 1e-14) << "t = " << t;
    EXPECT_NEAR(v.y(), 2.0, 1e-14) << "t = " << t;
    EXPECT_NEAR(v.z(), 0.0, 1e-14) << "t = " << t;
  }
}

TEST(NaturalCubicSpline, TwoSamplesAreTheStraightLine) {
  const NaturalCubicSpline spline({1.0, 3.0}, {Vec3(0.0, 0.0, 0.0), Vec3(4.0, -2.0, 1.0)});
  EXPECT_LT((spline.value(2.5) - Vec3(3.0, -1.5, 0.75)).norm(), 1e-15);
  EXPECT_LT((spline.derivative(1.2) - Vec3(2.0, -1.0, 0.5)).norm(), 1e-15);
}

/// Samples of a smooth curve at non-uniform times (spacing between 0.02 and 0.06 s).
NaturalCubicSpline smooth_curve_spline(std::vector<double>* times) {
  std::vector<Vec3> values;
  for (double t = 0.0; t < 4.0; t += 0.02 + 0.04 * (0.5 + 0.5 * std::sin(7.0 * t))) {
    times->push_back(t);
    values.emplace_back(std::sin(t), std::cos(2.0 * t), t * t);
  }
  return NaturalCubicSpline(*times, values);
}

TEST(NaturalCubicSpline, IsTwiceContinuouslyDifferentiableAndNaturalAtTheEnds) {
  std::vector<double> times;
  const NaturalCubicSpline spline = smooth_curve_spline(&times);
  // One-sided second differences of the derivative, at distance h from a knot, differ from the
  // knot's second derivative by O(h); a jump in S'' would show as an O(1) difference.
  constexpr double h = 1e-6;
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    const double t = times[i];
    const Vec3 left = (spline.derivative(t) - spline.derivative(t - h)) / h;
    const Vec3 right = (spline.derivative(t + h) - spline.derivative(t)) / h;
    EXPECT_LT((left - right).norm(), 1e-4) << "knot " << i << " at t = " << t;
    EXPECT_LT((spline.value(t + h) - spline.value(t - h) - 2.0 * h * spline.derivative(t)).norm(),
              1e-12)
        << "knot " << i;
  }
  const Vec3 first = (spline.derivative(times.front() + h) - spline.derivative(times.front())) / h;
  const Vec3 last = (spline.derivative(times.back()) - spline.derivative(times.back() - h)) / h;
  EXPECT_LT(first.norm(), 1e-4);
  EXPECT_LT(last.norm(), 1e-4);
}

TEST(NaturalCubicSpline, ConvergesToTheSampledCurveAwayFromTheEnds) {
  std::vector<double> times;
  const NaturalCubicSpline spline = smooth_curve_spline(&times);
  for (double t = 0.5; t < 3.5; t += 0.0137) {
    EXPECT_LT((spline.value(t) - Vec3(std::sin(t), std::cos(2.0 * t), t * t)).norm(), 1e-6)
        << "t = " << t;
  }
}

TEST(NaturalCubicSpline, RejectsTooFewOrUnorderedSamples) {
  EXPECT_THROW(NaturalCubicSpline({0.0}, {Vec3::Zero()}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline({0.0, 0.0}, {Vec3::Zero(), Vec3::Ones()}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline({0.0, 1.0}, {Vec3::Zero()}), std::invalid_argument);
}

}  // namespace
}  // namespace foresight::detail
