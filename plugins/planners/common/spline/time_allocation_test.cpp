#include "spline/time_allocation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace foresight::planners {
namespace {

// Hand-derived cases (v_max, a_max in the comments' units): each names its profile.
TEST(MinTimeDoubleIntegrator, AtTheGoalAtRestTakesNoTime) {
  EXPECT_EQ(min_time_double_integrator(1.5, 0.0, 1.5, 2.0, 1.0), 0.0);
}

TEST(MinTimeDoubleIntegrator, ShortDistanceFromRestIsTriangular) {
  // Accelerate half way, brake half way: d = a (T/2)^2, T = 2 sqrt(d / a); peak sqrt(0.5 a d) <
  // v_max.
  EXPECT_NEAR(min_time_double_integrator(0.0, 0.0, 1.0, 10.0, 2.0), 2.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(min_time_double_integrator(0.0, 0.0, -1.0, 10.0, 2.0), 2.0 * std::sqrt(0.5), 1e-12);
}

TEST(MinTimeDoubleIntegrator, LongDistanceFromRestIsTrapezoidal) {
  // v_max 2, a_max 1, d 10: 2 s up (2 m), 2 s down (2 m), 6 m coasting at 2 m/s (3 s).
  EXPECT_NEAR(min_time_double_integrator(0.0, 0.0, 10.0, 2.0, 1.0), 7.0, 1e-12);
}

TEST(MinTimeDoubleIntegrator, StartingTowardsTheGoalSavesTheRampUp) {
  // v0 1: 1 s up to 2 m/s (1.5 m), 2 s down (2 m), 6.5 m coasting (3.25 s).
  EXPECT_NEAR(min_time_double_integrator(0.0, 1.0, 10.0, 2.0, 1.0), 6.25, 1e-12);
}

TEST(MinTimeDoubleIntegrator, StartingAwayFromTheGoalFirstStops) {
  // v0 -1: 1 s to stop 0.5 m further away, then 10.5 m from rest: 2 + 2 + 3.25 s.
  EXPECT_NEAR(min_time_double_integrator(0.0, -1.0, 10.0, 2.0, 1.0), 8.25, 1e-12);
}

TEST(MinTimeDoubleIntegrator, TooFastToStopOvershootsAndComesBack) {
  // v0 2, a 1, d 1: braking takes 2 s and 2 m (1 m past the goal), then 1 m back from rest (2 s).
  EXPECT_NEAR(min_time_double_integrator(0.0, 2.0, 1.0, 10.0, 1.0), 4.0, 1e-12);
  // At the goal but moving at 1 m/s: 1 s to stop 0.5 m past, 2 sqrt(0.5) s back.
  EXPECT_NEAR(min_time_double_integrator(3.0, 1.0, 3.0, 10.0, 1.0), 1.0 + 2.0 * std::sqrt(0.5),
              1e-12);
}

TEST(MinTimeDoubleIntegrator, AStartAboveTheSpeedLimitBrakesToItFirst) {
  // v0 3 > v_max 2, a 1, d 100: 1 s to 2 m/s (2.5 m), 2 s braking at the end (2 m), 95.5 m at 2
  // m/s.
  EXPECT_NEAR(min_time_double_integrator(0.0, 3.0, 100.0, 2.0, 1.0), 1.0 + 47.75 + 2.0, 1e-12);
  // Close goal (d 1): braking all the way from 3 m/s takes 3 s and 4.5 m, 3.5 m past the goal;
  // back from rest the peak sqrt(3.5) stays under v_max: 2 sqrt(3.5) s.
  EXPECT_NEAR(min_time_double_integrator(0.0, 3.0, 1.0, 2.0, 1.0), 3.0 + 2.0 * std::sqrt(3.5),
              1e-12);
  // Fast away from the goal (v0 -3, d 10): 1 s to -2 m/s (2.5 m more), 2 s to stop (2 m more),
  // then 14.5 m from rest: 2 + 2 s ramps and 10.5 m at 2 m/s.
  EXPECT_NEAR(min_time_double_integrator(0.0, -3.0, 10.0, 2.0, 1.0), 1.0 + 2.0 + 4.0 + 5.25, 1e-12);
}

TEST(MinTimeDoubleIntegrator, IsSymmetricUnderMirroringTheAxis) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-5.0, 5.0);
  for (int i = 0; i < 100; ++i) {
    const double p0 = value(rng), v0 = value(rng), pf = value(rng);
    EXPECT_NEAR(min_time_double_integrator(p0, v0, pf, 2.0, 1.5),
                min_time_double_integrator(-p0, -v0, -pf, 2.0, 1.5), 1e-12)
        << "seed 7 case " << i;
  }
}

TEST(MinTimeDoubleIntegrator, IsContinuousAcrossTheProfileBoundaries) {
  // Triangular/trapezoidal switch (from rest, d = v_max^2 / a) and the speed-limit switch: the
  // time is Lipschitz there. At the overshoot switch (d = v0^2 / 2a) the way back from just past
  // the goal takes 2 sqrt(gap / a): continuous, with an infinite slope.
  const double eps = 1e-12;
  EXPECT_NEAR(min_time_double_integrator(0.0, 0.0, 4.0 - eps, 2.0, 1.0),
              min_time_double_integrator(0.0, 0.0, 4.0 + eps, 2.0, 1.0), 1e-10);
  EXPECT_NEAR(min_time_double_integrator(0.0, 2.0 + eps, 5.0, 2.0, 1.0),
              min_time_double_integrator(0.0, 2.0 - eps, 5.0, 2.0, 1.0), 1e-10);
  EXPECT_NEAR(min_time_double_integrator(0.0, 1.5, 1.125 - eps, 2.0, 1.0),
              min_time_double_integrator(0.0, 1.5, 1.125 + eps, 2.0, 1.0), 3.0 * std::sqrt(eps));
}

/// The best profile in the family "full acceleration of sign s for t1, coast at the reached
/// velocity, full braking to rest", each member checked to stay within the limits and to end
/// exactly at pf. t1 runs over a grid of step h plus the instants the speed reaches v_max (where a
/// saturated arc begins). Every member is feasible and the family contains the optimal profile,
/// so its minimum can only approach the closed form from above.
double profile_time(double p0, double v0, double pf, double v_max, double a_max, double s,
                    double t1) {
  const double v1 = v0 + s * a_max * t1;
  if (std::abs(v1) > v_max + 1e-12) return INFINITY;  // speed is monotone per phase: ends suffice
  const double x1 = p0 + v0 * t1 + 0.5 * s * a_max * t1 * t1;
  const double gap = pf - x1 - v1 * std::abs(v1) / (2.0 * a_max);
  if (std::abs(v1) < 1e-12) return std::abs(gap) < 1e-12 ? t1 : INFINITY;
  const double coast = gap / v1;
  return coast < 0.0 ? INFINITY : t1 + coast + std::abs(v1) / a_max;
}

double brute_force(double p0, double v0, double pf, double v_max, double a_max, double h) {
  double best = INFINITY;
  const double t1_max = (std::abs(v0) + v_max) / a_max;
  for (double s : {1.0, -1.0}) {
    for (int k = 0; k * h <= t1_max; ++k)
      best = std::min(best, profile_time(p0, v0, pf, v_max, a_max, s, k * h));
    for (double v_limit : {v_max, -v_max}) {
      const double t_saturated = (v_limit - v0) / (s * a_max);
      if (t_saturated >= 0.0)
        best = std::min(best, profile_time(p0, v0, pf, v_max, a_max, s, t_saturated));
    }
  }
  return best;
}

TEST(MinTimeDoubleIntegrator, NoBangBangProfileOnAFineGridBeatsTheClosedForm) {
  const unsigned seed = 1234;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-10.0, 10.0);
  std::uniform_real_distribution<double> limit(0.5, 4.0);
  for (int i = 0; i < 150; ++i) {
    const double v_max = limit(rng);
    const double a_max = limit(rng);
    std::uniform_real_distribution<double> speed(-1.5 * v_max, 1.5 * v_max);  // some above v_max
    const double p0 = position(rng), v0 = speed(rng), pf = position(rng);
    const double closed_form = min_time_double_integrator(p0, v0, pf, v_max, a_max);
    const double h = (std::abs(v0) + v_max) / a_max / 20000.0;
    const double searched = brute_force(p0, v0, pf, v_max, a_max, h);
    EXPECT_GE(searched, closed_form - 1e-9)
        << "seed " << seed << " case " << i << ": p0 " << p0 << " v0 " << v0 << " pf " << pf
        << " v_max " << v_max << " a_max " << a_max;
    EXPECT_LE(searched, closed_form + h)
        << "seed " << seed << " case " << i << ": p0 " << p0 << " v0 " << v0 << " pf " << pf
        << " v_max " << v_max << " a_max " << a_max;
  }
}

TEST(MinTimeDoubleIntegrator, ThreeDimensionalTimeIsTheSlowestAxis) {
  const Vec3 p0(0.0, 0.0, 1.0), v0(0.0, 1.0, 0.0), pf(10.0, 1.0, 1.0);
  const Vec3 v_max(2.0, 2.0, 1.0), a_max(1.0, 1.0, 0.5);
  const double x = min_time_double_integrator(0.0, 0.0, 10.0, 2.0, 1.0);
  const double y = min_time_double_integrator(0.0, 1.0, 1.0, 2.0, 1.0);
  EXPECT_EQ(min_time_double_integrator(p0, v0, pf, v_max, a_max), std::max(x, y));
  EXPECT_NEAR(min_time_double_integrator(p0, v0, pf, v_max, a_max), 7.0, 1e-12);
}

TEST(MinTimeDoubleIntegrator, RejectsNonPositiveLimitsAndNonFiniteStates) {
  EXPECT_THROW(min_time_double_integrator(0.0, 0.0, 1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(min_time_double_integrator(0.0, 0.0, 1.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(min_time_double_integrator(NAN, 0.0, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(min_time_double_integrator(0.0, INFINITY, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(min_time_double_integrator(Vec3::Zero(), Vec3::Zero(), Vec3::Ones(), Vec3(1, 0, 1),
                                          Vec3::Ones()),
               std::invalid_argument);
}

}  // namespace
}  // namespace foresight::planners
