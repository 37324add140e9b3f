#include "kf_cv_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>

#include "dense_reference_kf.hpp"
#include "kf_cv_test_options.hpp"

namespace foresight::kf_cv {
namespace {

using test::options_with;
using test::position_fix;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool same_estimate(const TrackEstimate& a, const TrackEstimate& b) {
  return a.time == b.time && a.state == b.state && a.covariance == b.covariance;
}

// The blocks of an estimate's covariance (named, so that no template comma meets a gtest macro).
Mat3 position_block(const Mat6& p) { return p.topLeftCorner<3, 3>(); }
Mat3 position_block(const TrackEstimate& e) { return position_block(e.covariance); }
Mat3 cross_block(const TrackEstimate& e) { return e.covariance.topRightCorner<3, 3>(); }
Mat3 velocity_block(const TrackEstimate& e) { return e.covariance.bottomRightCorner<3, 3>(); }

bool positive_definite(const Mat6& p) { return Eigen::LLT<Mat6>(p).info() == Eigen::Success; }

/// A filter that has followed z = (t, 0.5 t, 1) for `steps` measurements 0.05 s apart.
KfCvFilter straight_line_filter(const KfCvOptions& options, int steps, const Mat3& r) {
  KfCvFilter filter(options, position_fix(0.0, Vec3(0.0, 0.0, 1.0), r));
  for (int k = 1; k < steps; ++k) {
    const double t = 0.05 * k;
    EXPECT_EQ(filter.update(position_fix(t, Vec3(t, 0.5 * t, 1.0), r)).result,
              UpdateResult::accepted)
        << k;
  }
  return filter;
}

// Single-point initialisation and one update, derived by hand. Per axis: z1 = 0 with R = 1/4 and
// sigma_v0 = 2 give x0 = [0; 0], P0 = [[1/4, 0], [0, 4]]. Predicting dt = 0.5 with q = 2:
//   Ppp = 1/4 + dt^2 4 + q dt^3/3 = 4/3, Ppv = dt 4 + q dt^2/2 = 9/4, Pvv = 4 + q dt = 5.
// S = 4/3 + 1/4 = 19/12, K = [16/19; 27/19]; with z2 = (1, 0.5, -1):
//   x = [16/19 z2; 27/19 z2], Ppp = Ppp R/S = 4/19, Ppv = Ppv R/S = 27/76,
//   Pvv = 5 - (9/4)^2 / S = 137/76, NIS = |z2|^2 / S = 27/19.
TEST(KfCvFilter, SinglePointInitialisationAndOneUpdateMatchTheHandDerivation) {
  const KfCvOptions options = options_with({{"initialisation", std::string("single_point")},
                                            {"initial_velocity_sigma", 2.0},
                                            {"accel_noise_density", 2.0},
                                            {"gate_probability", 1.0}});
  const Mat3 r = 0.25 * Mat3::Identity();
  KfCvFilter filter(options, position_fix(0.0, Vec3::Zero(), r));
  EXPECT_TRUE(filter.velocity_initialised());
  const Vec3 z2(1.0, 0.5, -1.0);
  const UpdateOutcome outcome = filter.update(position_fix(0.5, z2, r));
  ASSERT_EQ(outcome.result, UpdateResult::accepted);
  EXPECT_NEAR(outcome.nis, 27.0 / 19.0, 1e-14);

  const TrackEstimate e = filter.estimate();
  EXPECT_DOUBLE_EQ(e.time, 0.5);
  EXPECT_TRUE(e.state.head<3>().isApprox(16.0 / 19.0 * z2, 1e-15));
  EXPECT_TRUE(e.state.tail<3>().isApprox(27.0 / 19.0 * z2, 1e-15));
  Mat6 expected;
  expected << 4.0 / 19.0 * Mat3::Identity(), 27.0 / 76.0 * Mat3::Identity(),
      27.0 / 76.0 * Mat3::Identity(), 137.0 / 76.0 * Mat3::Identity();
  EXPECT_TRUE(e.covariance.isApprox(expected, 1e-14)) << e.covariance;
}

TEST(KfCvFilter, TwoPointInitialisationHasTheExactCovariance) {
  const double q = 0.6;
  const KfCvOptions options = options_with({{"accel_noise_density", q}});
  const Mat3 r1 = Vec3(0.01, 0.02, 0.03).asDiagonal();
  const Mat3 r2 = Vec3(0.04, 0.05, 0.06).asDiagonal();
  const Vec3 z1(1.0, 2.0, 3.0);
  const Vec3 z2(1.5, 1.8, 3.1);
  KfCvFilter filter(options, position_fix(1.0, z1, r1));
  EXPECT_FALSE(filter.velocity_initialised());
  EXPECT_EQ(filter.estimate().state.tail<3>(), Vec3::Zero());
  EXPECT_EQ(velocity_block(filter.estimate()), 100.0 * Mat3::Identity());

  ASSERT_EQ(filter.update(position_fix(1.2, z2, r2)).result, UpdateResult::accepted);
  EXPECT_TRUE(filter.velocity_initialised());
  const TrackEstimate e = filter.estimate();
  const double dt = 0.2;
  EXPECT_EQ(e.state.head<3>(), z2);
  EXPECT_TRUE(e.state.tail<3>().isApprox((z2 - z1) / dt, 1e-12));
  EXPECT_TRUE(position_block(e).isApprox(r2, 1e-15));
  EXPECT_TRUE(cross_block(e).isApprox(r2 / dt, 1e-12));
  const Mat3 vv = (r1 + r2) / (dt * dt) + q * dt / 3.0 * Mat3::Identity();
  EXPECT_TRUE(velocity_block(e).isApprox(vv, 1e-12)) << e.covariance;
}

TEST(KfCvFilter, TwoPointIsTheLimitOfSinglePointWithAnUninformativeVelocity) {
  const Mat3 r1 = Vec3(0.01, 0.02, 0.03).asDiagonal();
  const Mat3 r2 = Vec3(0.04, 0.05, 0.06).asDiagonal();
  KfCvFilter two_point(options_with({}), position_fix(0.0, Vec3(1, 2, 3), r1));
  KfCvFilter single_point(options_with({{"initialisation", std::string("single_point")},
                                        {"initial_velocity_sigma", 1e4}}),
                          position_fix(0.0, Vec3(1, 2, 3), r1));
  two_point.update(position_fix(0.2, Vec3(1.5, 1.8, 3.1), r2));
  single_point.update(position_fix(0.2, Vec3(1.5, 1.8, 3.1), r2));
  EXPECT_TRUE(two_point.estimate().state.isApprox(single_point.estimate().state, 1e-7));
  EXPECT_TRUE(two_point.estimate().covariance.isApprox(single_point.estimate().covariance, 1e-6));
}

TEST(KfCvFilter, ASecondFixAtTheFirstOnesTimeIsFusedBeforeTheVelocityIsComputed) {
  const double q = 1.0;
  const Mat3 r = 0.04 * Mat3::Identity();
  KfCvFilter filter(options_with({{"accel_noise_density", q}}),
                    position_fix(0.0, Vec3(0, 0, 0), r));
  ASSERT_EQ(filter.update(position_fix(0.0, Vec3(0.2, 0, 0), r)).result, UpdateResult::accepted);
  EXPECT_FALSE(filter.velocity_initialised());
  EXPECT_TRUE(filter.estimate().state.head<3>().isApprox(Vec3(0.1, 0, 0), 1e-15));
  EXPECT_TRUE(position_block(filter.estimate()).isApprox(r / 2.0, 1e-15));

  ASSERT_EQ(filter.update(position_fix(0.1, Vec3(0.3, 0, 0), r)).result, UpdateResult::accepted);
  EXPECT_TRUE(filter.velocity_initialised());
  const TrackEstimate e = filter.estimate();
  EXPECT_TRUE(e.state.tail<3>().isApprox(Vec3(2.0, 0, 0), 1e-12));
  const Mat3 vv = (r / 2.0 + r) / 0.01 + q * 0.1 / 3.0 * Mat3::Identity();
  EXPECT_TRUE(velocity_block(e).isApprox(vv, 1e-12));
}

TEST(KfCvFilter, RIsTheMeasurementsOwnWhenItHasOneAndTheConfiguredOneOtherwise) {
  const Mat3 own = Vec3(0.04, 0.05, 0.06).asDiagonal();
  const Mat3 configured = Vec3(0.0197, 0.0215, 0.0034).asDiagonal();  // the default variances
  auto initial_r = [](const KfCvOptions& options, const Mat3& carried) {
    return position_block(KfCvFilter(options, position_fix(0, Vec3::Zero(), carried)).estimate());
  };
  EXPECT_TRUE(initial_r(options_with({}), own).isApprox(own));
  EXPECT_TRUE(initial_r(options_with({}), Mat3::Zero()).isApprox(configured));
  EXPECT_TRUE(initial_r(options_with({{"measurement_noise", std::string("configured")}}), own)
                  .isApprox(configured));
}

TEST(KfCvFilter, WithoutAnyRAMeasurementIsInvalidAndAFilterCannotStart) {
  const KfCvOptions options = options_with({{"measurement_variance", std::vector<double>{}}});
  EXPECT_THROW(KfCvFilter(options, position_fix(0, Vec3::Zero(), Mat3::Zero())),
               std::invalid_argument);
  KfCvFilter filter(options, position_fix(0, Vec3::Zero(), 0.01 * Mat3::Identity()));
  EXPECT_EQ(filter.update(position_fix(0.1, Vec3::Zero(), Mat3::Zero())).result,
            UpdateResult::rejected_invalid);
}

TEST(KfCvFilter, RejectsUnusableOutlyingAndLateMeasurementsWithoutChangingTheState) {
  const Mat3 r = 0.01 * Mat3::Identity();
  KfCvFilter filter = straight_line_filter(options_with({}), 40, r);
  const TrackEstimate before = filter.estimate();
  Forecast forecast_before;
  filter.forecast(2.0, forecast_before);

  const double t = 2.0;
  const Vec3 on_track(t, 0.5 * t, 1.0);
  Mat3 indefinite = r;  // symmetric with a positive diagonal, but not positive definite
  indefinite(0, 1) = indefinite(1, 0) = 0.02;
  // A 50-sigma jump along x: NIS = 2500 S_xx (S^-1)_xx >= 2500.
  predictors::reference::DenseKf dense{before.state, before.covariance};
  dense.predict(t - before.time, options_with({}).accel_noise_density);
  const double sigma_x = std::sqrt(dense.p(0, 0) + r(0, 0));

  struct Case {
    const char* what;
    Measurement m;
    UpdateResult expected;
  };
  const Case cases[] = {
      {"NaN position", position_fix(t, Vec3(kNan, 1, 1), r), UpdateResult::rejected_invalid},
      {"infinite position", position_fix(t, Vec3(1, kInf, 1), r), UpdateResult::rejected_invalid},
      {"absurd position (1e9 m)", position_fix(t, Vec3(1e9, 1, 1), r),
       UpdateResult::rejected_invalid},
      {"NaN time", position_fix(kNan, on_track, r), UpdateResult::rejected_invalid},
      {"indefinite covariance", position_fix(t, on_track, indefinite),
       UpdateResult::rejected_invalid},
      {"another obstacle's id", position_fix(t, on_track, r, 99), UpdateResult::rejected_invalid},
      {"50-sigma jump", position_fix(t, on_track + Vec3(50.0 * sigma_x, 0, 0), r),
       UpdateResult::rejected_outlier},
      {"older than the state", position_fix(before.time - 0.01, on_track, r),
       UpdateResult::rejected_out_of_order},
  };
  for (const Case& c : cases) {
    const UpdateOutcome outcome = filter.update(c.m);
    EXPECT_EQ(outcome.result, c.expected) << c.what << ": " << to_string(outcome.result);
    EXPECT_TRUE(same_estimate(filter.estimate(), before)) << c.what << " changed the state";
    Forecast after;
    filter.forecast(2.0, after);
    EXPECT_EQ(after.means, forecast_before.means) << c.what << " changed the forecast";
    EXPECT_EQ(after.covariances, forecast_before.covariances) << c.what << " changed the forecast";
  }
  const auto& counts = filter.counts();
  EXPECT_EQ(counts.of(UpdateResult::accepted), 39u);
  EXPECT_EQ(counts.of(UpdateResult::rejected_invalid), 6u);
  EXPECT_EQ(counts.of(UpdateResult::rejected_outlier), 1u);
  EXPECT_EQ(counts.of(UpdateResult::rejected_out_of_order), 1u);
  EXPECT_EQ(filter.update(position_fix(t, on_track, r)).result, UpdateResult::accepted);
}

TEST(KfCvFilter, ReinitialisesFromTheMeasurementAfterTooManyConsecutiveOutliers) {
  const Mat3 r = 0.01 * Mat3::Identity();
  KfCvFilter filter = straight_line_filter(options_with({}), 40, r);
  // The obstacle jumps 10 m in y (a manoeuvre the CV model cannot explain) and goes on.
  auto jumped = [&](int k) {
    const double t = 0.05 * k;
    return position_fix(t, Vec3(t, 0.5 * t + 10.0, 1.0), r);
  };
  for (int k = 40; k < 45; ++k)
    EXPECT_EQ(filter.update(jumped(k)).result, UpdateResult::rejected_outlier);
  EXPECT_EQ(filter.update(jumped(45)).result, UpdateResult::reinitialised);
  EXPECT_EQ(filter.estimate().state.head<3>(), jumped(45).position);
  EXPECT_DOUBLE_EQ(filter.estimate().time, jumped(45).time);
  EXPECT_FALSE(filter.velocity_initialised());
  for (int k = 46; k < 60; ++k)
    EXPECT_EQ(filter.update(jumped(k)).result, UpdateResult::accepted) << k;
  EXPECT_TRUE(filter.estimate().state.tail<3>().isApprox(Vec3(1.0, 0.5, 0.0), 1e-6));
  EXPECT_EQ(filter.counts().of(UpdateResult::reinitialised), 1u);
}

TEST(KfCvFilter, IsolatedOutliersDoNotAddUpToAReinitialisation) {
  const Mat3 r = 0.01 * Mat3::Identity();
  KfCvFilter filter =
      straight_line_filter(options_with({{"max_consecutive_outliers", std::int64_t{1}}}), 40, r);
  for (int k = 40; k < 60; ++k) {
    const double t = 0.05 * k;
    const bool outlier = k % 2 == 0;
    const UpdateOutcome outcome =
        filter.update(position_fix(t, Vec3(t, 0.5 * t + (outlier ? 5.0 : 0.0), 1.0), r));
    EXPECT_EQ(outcome.result, outlier ? UpdateResult::rejected_outlier : UpdateResult::accepted)
        << k;
  }
}

TEST(KfCvFilter, ForecastLengthFollowsTheAdaptiveHorizonOfEquation19) {
  // The velocity of an exact two-point start sets the forecast length (filter_settings_test has
  // eq. 19 itself; sigma_v0 raised so that the second fix of a 75 m/s obstacle passes the gate).
  const KfCvOptions options = options_with({});
  const KfCvOptions fast = options_with({{"initial_velocity_sigma", 100.0}});
  for (const double speed : {0.5, 2.6, 3.3, 10.0, 75.0}) {
    const Vec3 direction = Vec3(2.0, -1.0, 2.0) / 3.0;
    KfCvFilter filter(fast, position_fix(0.0, Vec3::Zero(), 1e-4 * Mat3::Identity()));
    ASSERT_EQ(
        filter.update(position_fix(0.01, 0.01 * speed * direction, 1e-4 * Mat3::Identity())).result,
        UpdateResult::accepted);
    Forecast f;
    filter.forecast(0.01, f);
    EXPECT_EQ(f.size(), predictors::adaptive_horizon_steps(speed, options) + 1)
        << "speed " << speed;
  }
}

TEST(KfCvFilter, ForecastIsTheOpenLoopRecursionOfEquations17And18) {
  const KfCvOptions options = options_with({{"accel_noise_density", 0.8}, {"margin", 0.3}});
  const Mat3 r = 0.02 * Mat3::Identity();
  KfCvFilter filter = straight_line_filter(options, 20, r);
  const TrackEstimate e = filter.estimate();
  const double now = e.time + 0.037;
  Forecast f;
  filter.forecast(now, f);
  EXPECT_DOUBLE_EQ(f.start_time, now);
  EXPECT_DOUBLE_EQ(f.step, options.forecast_step);
  EXPECT_EQ(f.obstacle, 5);
  EXPECT_DOUBLE_EQ(f.margin, 0.3);
  EXPECT_EQ(f.half_extent, Vec3::Constant(0.15));
  predictors::reference::DenseKf dense{e.state, e.covariance};
  dense.predict(now - e.time, options.accel_noise_density);
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_TRUE(f.means[k].isApprox(dense.x.head<3>(), 1e-12)) << k;
    EXPECT_TRUE(f.covariances[k].isApprox(position_block(dense.p), 1e-12)) << k;
    dense.predict(options.forecast_step, options.accel_noise_density);
  }
  // The filter does not retrodict: an earlier `now` forecasts from the last update.
  filter.forecast(e.time - 1.0, f);
  EXPECT_DOUBLE_EQ(f.start_time, e.time);
  EXPECT_TRUE(f.covariances[0].isApprox(position_block(e)));
}

TEST(KfCvFilter, MeanRevertingForecastPropagatesTheEstimateThroughTheOrnsteinUhlenbeckModel) {
  const double q = 0.8;
  const double time_constant = 0.4;
  const KfCvOptions options = options_with({{"accel_noise_density", q},
                                            {"forecast_velocity", std::string("mean_reverting")},
                                            {"velocity_time_constant", time_constant}});
  EXPECT_EQ(options.velocity_reversion.time_constant(), time_constant);
  KfCvFilter filter = straight_line_filter(options, 20, 0.02 * Mat3::Identity());
  const TrackEstimate e = filter.estimate();
  const double now = e.time + 0.037;
  Forecast f;
  filter.forecast(now, f);
  for (std::size_t k = 0; k < f.size(); ++k) {
    // x(tau) = A x with A = [I, g I; 0, e^(-tau / tau_c) I], P(tau) = A P A' + Q, Q_pp = s q I.
    const double tau = now - e.time + static_cast<double>(k) * options.forecast_step;
    const double g = time_constant * (1.0 - std::exp(-tau / time_constant));
    Mat6 a = Mat6::Identity();
    a.topRightCorner<3, 3>() = g * Mat3::Identity();
    a.bottomRightCorner<3, 3>() = std::exp(-tau / time_constant) * Mat3::Identity();
    const double s = VelocityReversion(time_constant).noise_position_variance(tau);
    const Mat3 expected =
        (a * e.covariance * a.transpose()).topLeftCorner<3, 3>() + s * q * Mat3::Identity();
    EXPECT_TRUE(f.means[k].isApprox((a * e.state).head<3>(), 1e-12)) << k;
    EXPECT_TRUE(f.covariances[k].isApprox(expected, 1e-12)) << k;
  }
  EXPECT_TRUE(std::isinf(options_with({}).velocity_reversion.time_constant()))
      << "the default forecast is the paper's constant velocity";
}

TEST(KfCvFilter, ForecastReusesTheCallersStorage) {
  KfCvFilter filter = straight_line_filter(options_with({}), 20, 0.01 * Mat3::Identity());
  Forecast f;
  filter.forecast(1.0, f);
  const Vec3* means = f.means.data();
  const Mat3* covariances = f.covariances.data();
  for (int i = 0; i < 5; ++i) filter.forecast(1.0 + 0.01 * i, f);
  EXPECT_EQ(f.means.data(), means);
  EXPECT_EQ(f.covariances.data(), covariances);
}

TEST(KfCvFilter, IrregularlyTimedRunEqualsTheDenseReferenceFilter) {
  constexpr std::uint64_t kSeed = 99173;
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> gap(1e-3, 0.5);
  std::normal_distribution<double> normal;
  const double sigma_v0 = 3.0;
  const KfCvOptions options = options_with({{"initialisation", std::string("single_point")},
                                            {"initial_velocity_sigma", sigma_v0},
                                            {"accel_noise_density", 1.7},
                                            {"gate_probability", 1.0}});
  auto random_r = [&] {
    Mat3 a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = 0.2 * normal(rng);
    return (a * a.transpose() + 1e-3 * Mat3::Identity()).eval();
  };
  const Mat3 r0 = random_r();
  KfCvFilter filter(options, position_fix(0.0, Vec3(1, 2, 3), r0));
  predictors::reference::DenseKf dense;
  dense.x << 1, 2, 3, 0, 0, 0;
  dense.p.setZero();
  dense.p.topLeftCorner<3, 3>() = r0;
  dense.p.bottomRightCorner<3, 3>() = sigma_v0 * sigma_v0 * Mat3::Identity();
  double t = 0.0;
  for (int k = 1; k < 300; ++k) {
    const double dt = gap(rng);
    t += dt;
    const Vec3 z =
        Vec3(1 + 2 * t, 2 - t, 3 + std::sin(t)) + 0.1 * Vec3(normal(rng), normal(rng), normal(rng));
    const Mat3 r = random_r();
    const UpdateOutcome outcome = filter.update(position_fix(t, z, r));
    dense.predict(dt, options.accel_noise_density);
    const double nis = dense.update(z, r);
    ASSERT_EQ(outcome.result, UpdateResult::accepted);
    ASSERT_NEAR(outcome.nis, nis, 1e-8 * (1 + nis)) << "step " << k << ", seed " << kSeed;
    ASSERT_TRUE(filter.estimate().state.isApprox(dense.x, 1e-9))
        << "step " << k << ", seed " << kSeed;
    ASSERT_TRUE(filter.estimate().covariance.isApprox(dense.p, 1e-9))
        << "step " << k << ", seed " << kSeed;
  }
}

TEST(KfCvFilter, CovarianceStaysSymmetricPositiveDefiniteOverALongRandomRun) {
  // Wild but legal inputs: gaps from 1e-6 s to 10 s, R with condition numbers up to 1e8 and
  // random orientation, a target whose velocity random-walks, and occasional teleports.
  constexpr std::uint64_t kSeed = 424242;
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> exponent(-6.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto random_r = [&] {
    Mat3 a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = normal(rng);
    const Mat3 rotation = Eigen::HouseholderQR<Mat3>(a).householderQ();
    const Vec3 variances(std::pow(10.0, -6.0 + 8.0 * unit(rng)),
                         std::pow(10.0, -6.0 + 8.0 * unit(rng)),
                         std::pow(10.0, -6.0 + 8.0 * unit(rng)));
    const Mat3 r = rotation * variances.asDiagonal() * rotation.transpose();
    return (0.5 * (r + r.transpose())).eval();
  };
  KfCvFilter filter(options_with({{"accel_noise_density", 3.0}}),
                    position_fix(0.0, Vec3::Zero(), random_r()));
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3(1, 0, 0);
  double t = 0.0;
  for (int k = 1; k < 20000; ++k) {
    const double dt = std::pow(10.0, exponent(rng));
    t += dt;
    velocity += std::sqrt(dt) * Vec3(normal(rng), normal(rng), normal(rng));
    position += dt * velocity;
    if (unit(rng) < 0.002) position += 100.0 * Vec3(normal(rng), normal(rng), normal(rng));
    if (position.cwiseAbs().maxCoeff() > 1e4) position.setZero();
    filter.update(position_fix(t, position, random_r()));
    const Mat6 p = filter.estimate().covariance;
    ASSERT_EQ(p, p.transpose()) << "step " << k << ", seed " << kSeed;
    ASSERT_TRUE(positive_definite(p)) << "step " << k << ", seed " << kSeed << "\n" << p;
  }
  EXPECT_GT(filter.counts().of(UpdateResult::accepted), 15000u);
  std::cout << "long random run (seed " << kSeed
            << "): " << filter.counts().of(UpdateResult::accepted) << " accepted, "
            << filter.counts().of(UpdateResult::rejected_outlier) << " outliers, "
            << filter.counts().of(UpdateResult::reinitialised) << " reinitialisations, "
            << filter.covariance_repairs() << " covariance repairs\n";
}

}  // namespace
}  // namespace foresight::kf_cv
