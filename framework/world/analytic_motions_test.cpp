// The paper's four analytic motions: closed forms, derivatives, and the meaning of `speed`.
#include "world/analytic_motions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "world/motion.hpp"
#include "world/rejection_message.hpp"

namespace foresight {
namespace {

using ::testing::HasSubstr;
using testing::motion_rejection;

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// Arc length of one wavelength of A sin(2 pi x / lambda), independently of the quadrature under
/// test: (lambda / 2 pi) * 4 sqrt(1 + a^2) E(a / sqrt(1 + a^2)) with a = 2 pi A / lambda.
double elliptic_sine_arc_length(double amplitude, double wavelength) {
  const double a = 2.0 * kPi * amplitude / wavelength;
  const double root = std::sqrt(1.0 + a * a);
  return wavelength / (2.0 * kPi) * 4.0 * root * std::comp_ellint_2(a / root);
}

/// Composite Simpson rule of f over [a, b] with `intervals` (even) sub-intervals.
template <typename Function>
double simpson(const Function& f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

double independent_trefoil_mean_unit_speed() {
  const auto unit_speed = [](double u) { return detail::trefoil_tangent(u).norm(); };
  return simpson(unit_speed, 0.0, 2.0 * kPi, 20000) / (2.0 * kPi);
}

TEST(SineArcLength, FlatSineIsOneWavelength) { EXPECT_EQ(detail::sine_arc_length(0.0, 8.0), 8.0); }

TEST(SineArcLength, MatchesTheCompleteEllipticIntegral) {
  for (const auto& [amplitude, wavelength] :
       std::vector<std::pair<double, double>>{{1.0, 8.0}, {0.3, 2.0}, {5.0, 1.0}, {0.01, 50.0}}) {
    EXPECT_NEAR(detail::sine_arc_length(amplitude, wavelength),
                elliptic_sine_arc_length(amplitude, wavelength),
                1e-13 * elliptic_sine_arc_length(amplitude, wavelength))
        << "A = " << amplitude << ", lambda = " << wavelength;
  }
}

TEST(TrefoilCurve, TangentSpeedIsTheClosedForm) {
  for (double u = -3.0; u < 7.0; u += 0.37) {
    const double c = std::cos(3.0 * u);
    EXPECT_NEAR(detail::trefoil_tangent(u).norm(), std::sqrt(17.0 + 8.0 * c + 9.0 * c * c), 1e-13);
  }
}

TEST(TrefoilCurve, MeanUnitSpeedMatchesSimpson) {
  EXPECT_NEAR(detail::trefoil_mean_unit_speed(), independent_trefoil_mean_unit_speed(), 1e-11);
}

TEST(TrefoilMotion, ReproducesEquationSixForUnitScaleAndRate) {
  ObstacleSpec spec;
  spec.kind = MotionKind::trefoil;
  spec.shape.trefoil_scale = 1.0;
  spec.speed = detail::trefoil_mean_unit_speed();  // omega = 1
  const auto motion = make_motion(spec, "");
  for (double t = 0.0; t < 10.0; t += 0.25) {
    const Vec3 q = motion->position(t);
    EXPECT_DOUBLE_EQ(q.x(), std::sin(t) + 2.0 * std::sin(2.0 * t)) << "t = " << t;
    EXPECT_DOUBLE_EQ(q.y(), std::cos(t) - 2.0 * std::cos(2.0 * t)) << "t = " << t;
    EXPECT_DOUBLE_EQ(q.z(), -std::sin(3.0 * t)) << "t = " << t;
  }
}

/// One analytic motion with what the test derives about it independently of the code under test:
/// its period, a bound on |q'''| (for the finite-difference tolerance), where it is at anchor_time
/// and how far one period moves it.
struct MotionCase {
  std::string name;
  ObstacleSpec spec;
  double period;
  double third_derivative_bound;
  Vec3 position_at_anchor_time;
  Vec3 displacement_per_period;
};

std::ostream& operator<<(std::ostream& out, const MotionCase& c) { return out << c.name; }

ObstacleSpec base_spec(MotionKind kind, double speed) {
  ObstacleSpec spec;
  spec.kind = kind;
  spec.speed = speed;
  spec.anchor = Vec3(12.0, -3.0, 2.5);
  spec.anchor_time = 4.0;
  return spec;
}

MotionCase straight_case() {
  ObstacleSpec spec = base_spec(MotionKind::straight, 3.0);
  spec.heading = Vec3(1.0, -2.0, 2.0);  // length 3
  return {"straight", spec, 2.0, 0.0, spec.anchor, 2.0 * Vec3(1.0, -2.0, 2.0)};
}

MotionCase sinusoid_case() {
  ObstacleSpec spec = base_spec(MotionKind::sinusoid, 5.0);
  spec.heading = Vec3(3.0, 4.0, 0.0);
  spec.shape.sinusoid_amplitude = 1.2;
  spec.shape.sinusoid_wavelength = 6.0;
  const double arc = elliptic_sine_arc_length(1.2, 6.0);
  const double period = arc / 5.0;  // one wavelength of path at the mean speed
  const double omega = 2.0 * kPi / period;
  return {"sinusoid",  spec,
          period,      1.2 * omega * omega * omega,
          spec.anchor, 6.0 * Vec3(0.6, 0.8, 0.0)};
}

MotionCase vertical_wave_case() {
  ObstacleSpec spec = base_spec(MotionKind::vertical_wave, 10.0);
  spec.phase = kPi;
  spec.shape.vertical_amplitude = 1.5;
  const double period = 4.0 * 1.5 / 10.0;  // the path is 4 A long per period
  const double omega = 2.0 * kPi / period;
  return {"vertical_wave", spec, period, 1.5 * omega * omega * omega, spec.anchor, Vec3::Zero()};
}

MotionCase trefoil_case() {
  ObstacleSpec spec = base_spec(MotionKind::trefoil, 3.0);
  spec.phase = 0.7;
  spec.shape.trefoil_scale = 1.3;
  const double omega = 3.0 / (1.3 * independent_trefoil_mean_unit_speed());
  // |c'''| <= |(1 + 8, 1 + 8, 27)| < 30.
  return {"trefoil",
          spec,
          2.0 * kPi / omega,
          30.0 * 1.3 * omega * omega * omega,
          spec.anchor + 1.3 * detail::trefoil_curve(0.7),
          Vec3::Zero()};
}

class AnalyticMotionTest : public ::testing::TestWithParam<MotionCase> {};

TEST_P(AnalyticMotionTest, IsWhereTheLayoutExpectsAtAnchorTime) {
  const MotionCase& c = GetParam();
  const auto motion = make_motion(c.spec, "");
  EXPECT_LT((motion->position(c.spec.anchor_time) - c.position_at_anchor_time).norm(), 1e-12);
}

TEST_P(AnalyticMotionTest, VelocityIsTheDerivativeOfPosition) {
  const MotionCase& c = GetParam();
  const auto motion = make_motion(c.spec, "");
  // Central difference error: h^2 |q'''| / 6 (truncation) + 2 eps |q| / h (rounding), doubled.
  constexpr double h = 1e-5;
  for (double t = -3.0; t < 9.0; t += 0.173) {
    const Vec3 q = motion->position(t);
    const Vec3 difference = (motion->position(t + h) - motion->position(t - h)) / (2.0 * h);
    const double tolerance =
        2.0 * (h * h * c.third_derivative_bound / 6.0 + 2.0 * kEpsilon * (q.norm() + 1.0) / h);
    EXPECT_LT((motion->velocity(t) - difference).norm(), tolerance) << "t = " << t;
  }
}

TEST_P(AnalyticMotionTest, MeanSpeedOverOnePeriodIsSpeed) {
  const MotionCase& c = GetParam();
  const auto motion = make_motion(c.spec, "");
  // The trapezoidal rule on one period of a smooth periodic integrand is spectrally accurate.
  constexpr int kPoints = 4096;
  const double t0 = 1.1;
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) sum += motion->velocity(t0 + c.period * i / kPoints).norm();
  EXPECT_NEAR(sum / kPoints, c.spec.speed, 1e-6 * c.spec.speed);
}

TEST_P(AnalyticMotionTest, OnePeriodMovesByTheExpectedDisplacement) {
  const MotionCase& c = GetParam();
  const auto motion = make_motion(c.spec, "");
  for (double t = -2.0; t < 6.0; t += 0.9) {
    const Vec3 moved = motion->position(t + c.period) - motion->position(t);
    EXPECT_LT((moved - c.displacement_per_period).norm(), 1e-9) << "t = " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(PaperMotions, AnalyticMotionTest,
                         ::testing::Values(straight_case(), sinusoid_case(), vertical_wave_case(),
                                           trefoil_case()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(StraightMotion, SpeedIsConstant) {
  const MotionCase c = straight_case();
  const auto motion = make_motion(c.spec, "");
  for (double t = -5.0; t < 5.0; t += 0.5) {
    EXPECT_NEAR(motion->velocity(t).norm(), 3.0, 1e-14);
  }
}

TEST(SinusoidMotion, OscillatesAlongZWithTheShapeAmplitude) {
  const MotionCase c = sinusoid_case();
  const auto motion = make_motion(c.spec, "");
  const double quarter = c.period / 4.0;
  EXPECT_NEAR(motion->position(c.spec.anchor_time + quarter).z(), c.spec.anchor.z() + 1.2, 1e-12);
  EXPECT_NEAR(motion->position(c.spec.anchor_time + 3.0 * quarter).z(), c.spec.anchor.z() - 1.2,
              1e-12);
}

TEST(AnalyticMotionChecks, RejectNonPositiveSpeed) {
  ObstacleSpec spec = straight_case().spec;
  spec.speed = 0.0;
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("straight motion: speed must be finite and > 0 (got 0)"));
  spec.speed = std::nan("");
  EXPECT_THAT(motion_rejection(spec), HasSubstr("speed must be finite and > 0"));
}

TEST(AnalyticMotionChecks, RejectNonFiniteAnchorsAndPhase) {
  ObstacleSpec spec = trefoil_case().spec;
  spec.anchor.y() = std::numeric_limits<double>::infinity();
  EXPECT_THAT(motion_rejection(spec), HasSubstr("anchor must be finite (got [12, inf, 2.5])"));
  spec = trefoil_case().spec;
  spec.anchor_time = std::nan("");
  EXPECT_THAT(motion_rejection(spec), HasSubstr("anchor_time must be finite"));
  spec = trefoil_case().spec;
  spec.phase = std::nan("");
  EXPECT_THAT(motion_rejection(spec), HasSubstr("phase must be finite"));
}

TEST(AnalyticMotionChecks, RejectNonPositiveShapes) {
  ObstacleSpec spec = sinusoid_case().spec;
  spec.shape.sinusoid_amplitude = -1.0;
  EXPECT_THAT(motion_rejection(spec), HasSubstr("shape.sinusoid_amplitude must be finite and > 0"));
  spec = sinusoid_case().spec;
  spec.shape.sinusoid_wavelength = 0.0;
  EXPECT_THAT(motion_rejection(spec),
              HasSubstr("shape.sinusoid_wavelength must be finite and > 0"));
  spec = vertical_wave_case().spec;
  spec.shape.vertical_amplitude = 0.0;
  EXPECT_THAT(motion_rejection(spec), HasSubstr("shape.vertical_amplitude must be finite and > 0"));
  spec = trefoil_case().spec;
  spec.shape.trefoil_scale = -0.5;
  EXPECT_THAT(motion_rejection(spec), HasSubstr("shape.trefoil_scale must be finite and > 0"));
}

TEST(AnalyticMotionChecks, OnlyTheFieldsAKindUsesAreChecked) {
  ObstacleSpec spec = vertical_wave_case().spec;
  spec.shape.trefoil_scale = -1.0;
  spec.heading = Vec3::Zero();
  EXPECT_NO_THROW(make_motion(spec, ""));
}

TEST(AnalyticMotionChecks, RejectBadHeadings) {
  ObstacleSpec spec = straight_case().spec;
  spec.heading = Vec3::Zero();
  EXPECT_THAT(motion_rejection(spec), HasSubstr("heading must be a finite, non-zero vector"));
  spec = sinusoid_case().spec;
  spec.heading = Vec3(1.0, 0.0, 0.1);
  EXPECT_THAT(motion_rejection(spec), HasSubstr("heading must be horizontal (z = 0)"));
}

}  // namespace
}  // namespace foresight
