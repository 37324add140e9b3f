// The IMM filter against kf_cv (two plugins side by side, so here rather than beside either): with
// one cv model it is kf_cv (the same estimate, NIS, gate and forecast, step for step); on a
// straight, turn, straight target its ct mode takes over soon after the turn begins and its peak
// position error is below kf_cv's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "imm_filter.hpp"
#include "imm_test_support.hpp"
#include "kf_cv_filter.hpp"
#include "kf_cv_test_options.hpp"

namespace foresight::imm {
namespace {

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
}

TEST(ImmAgainstKfCv, WithOneCvModelItIsKfCv) {
  const std::map<std::string, ParamValue> shared = {{"accel_noise_density", 2.0},
                                                    {"gate_probability", 0.99},
                                                    {"max_consecutive_outliers", std::int64_t{2}}};
  std::map<std::string, ParamValue> imm_given = shared;
  imm_given.emplace("models", std::string("cv"));
  std::map<std::string, ParamValue> kf_given = shared;
  kf_given.emplace("initialisation", std::string("single_point"));
  const ImmOptions imm_options = test::options_with(imm_given);
  const kf_cv::KfCvOptions kf_options = kf_cv::test::options_with(kf_given);

  std::mt19937_64 rng(99);
  std::normal_distribution<double> normal(0.0, 0.1);
  std::uniform_real_distribution<double> gap(0.005, 0.1);
  const Mat3 r = test::crazyflie_noise();
  double t = 0.0;
  auto measure = [&] {
    Vec3 truth(2.0 * t, std::sin(t), 1.0 + 0.2 * t * t);
    // Every 40th fix is 3 m off: the gate rejects it, and three in a row restart both filters.
    if (std::uniform_int_distribution<int>(0, 39)(rng) == 0) truth.x() += 3.0;
    return test::position_fix(t, truth + Vec3(normal(rng), normal(rng), normal(rng)), r);
  };
  const Measurement first = measure();
  ImmFilter imm(imm_options, first);
  kf_cv::KfCvFilter kf(kf_options, first);
  Forecast imm_forecast, kf_forecast;
  for (int k = 1; k < 400; ++k) {
    t += gap(rng);
    const Measurement m = measure();
    const UpdateOutcome a = imm.update(m);
    const UpdateOutcome b = kf.update(m);
    ASSERT_EQ(a.result, b.result) << "step " << k;
    ASSERT_NEAR(a.nis, b.nis, 1e-9 * (1.0 + b.nis)) << "step " << k;
    const TrackEstimate ea = imm.estimate();
    const TrackEstimate eb = kf.estimate();
    ASSERT_EQ(ea.time, eb.time);
    ASSERT_LT(relative_difference(ea.state, eb.state), 1e-10) << "step " << k;
    ASSERT_LT(relative_difference(ea.covariance, eb.covariance), 1e-10) << "step " << k;
    imm.forecast(t + 0.03, imm_forecast);
    kf.forecast(t + 0.03, kf_forecast);
    ASSERT_EQ(imm_forecast.size(), kf_forecast.size()) << "step " << k;
    for (std::size_t i = 0; i < kf_forecast.size(); ++i) {
      ASSERT_LT(relative_difference(imm_forecast.means[i], kf_forecast.means[i]), 1e-10);
      ASSERT_LT(relative_difference(imm_forecast.covariances[i], kf_forecast.covariances[i]),
                1e-10);
    }
  }
  EXPECT_GT(imm.counts().of(UpdateResult::rejected_outlier), 0u) << "the gate was not exercised";
  EXPECT_EQ(imm.mode_probabilities()(0), 1.0);
}

/// Straight along +x at 5 m/s for 4 s, a quarter turn to the left at 1 rad/s, straight along +y.
struct TurningTarget {
  static constexpr double kSpeed = 5.0;
  static constexpr double kRate = 1.0;
  static constexpr double kTurnStart = 4.0;
  static constexpr double kTurnEnd = kTurnStart + 0.5 * kPi / kRate;
  static constexpr double kRadius = kSpeed / kRate;

  static Vec3 position(double t) {
    if (t <= kTurnStart) return Vec3(kSpeed * t, 0.0, 1.0);
    const double x0 = kSpeed * kTurnStart;
    if (t <= kTurnEnd) {
      const double angle = kRate * (t - kTurnStart);
      return Vec3(x0 + kRadius * std::sin(angle), kRadius * (1.0 - std::cos(angle)), 1.0);
    }
    return Vec3(x0 + kRadius, kRadius + kSpeed * (t - kTurnEnd), 1.0);
  }
};

struct TurnRun {
  double imm_peak_error = 0.0;
  double kf_peak_error = 0.0;
  double ct_passes_half_at = INFINITY;  ///< first time after the turn begins with mu_ct > 0.5
};

TurnRun run_turn(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const Mat3 r = test::crazyflie_noise();
  const Vec3 sigma = r.diagonal().cwiseSqrt();
  auto measure = [&](double t) {
    const Vec3 noise(sigma.x() * normal(rng), sigma.y() * normal(rng), sigma.z() * normal(rng));
    return test::position_fix(t, TurningTarget::position(t) + noise, r);
  };
  const ImmOptions options = test::options_with({});
  const std::size_t ct = 2;
  EXPECT_EQ(options.models[ct], MotionModel::ct);
  const Measurement first = measure(0.0);
  ImmFilter imm(options, first);
  // kf_cv as the paper's scenarios run it (configs/scenarios/paper_crossing.yaml: pof).
  kf_cv::KfCvFilter kf(kf_cv::test::options_with({{"initialisation", std::string("single_point")}}),
                       first);
  TurnRun run;
  for (int k = 1; k <= 900; ++k) {
    const double t = 0.01 * k;
    const Measurement m = measure(t);
    imm.update(m);
    kf.update(m);
    if (t < 1.0) continue;  // both filters converging from velocity 0
    const Vec3 truth = TurningTarget::position(t);
    run.imm_peak_error =
        std::max(run.imm_peak_error, (imm.estimate().state.head<3>() - truth).norm());
    run.kf_peak_error = std::max(run.kf_peak_error, (kf.estimate().state.head<3>() - truth).norm());
    if (t > TurningTarget::kTurnStart && std::isinf(run.ct_passes_half_at) &&
        imm.mode_probabilities()(ct) > 0.5)
      run.ct_passes_half_at = t;
  }
  return run;
}

TEST(ImmAgainstKfCv, OnAStraightTurnStraightTargetTheTurnModeTakesOverAndErrsLessThanKfCv) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const TurnRun run = run_turn(seed);
    std::printf(
        "seed %llu: mu_ct > 0.5 %.2f s after the turn began; peak position error imm %.3f m, kf_cv "
        "%.3f m\n",
        static_cast<unsigned long long>(seed), run.ct_passes_half_at - TurningTarget::kTurnStart,
        run.imm_peak_error, run.kf_peak_error);
    EXPECT_LT(run.ct_passes_half_at - TurningTarget::kTurnStart, 0.5) << "seed " << seed;
    EXPECT_LT(run.imm_peak_error, run.kf_peak_error) << "seed " << seed;
  }
}

}  // namespace
}  // namespace foresight::imm
