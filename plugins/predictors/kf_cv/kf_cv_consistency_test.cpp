// Monte Carlo consistency of the POF (Bar-Shalom, Li, Kirubarajan, ch. 5.4): on targets simulated
// with the filter's own model (constant velocity, white-noise acceleration q, measurement noise R,
// non-uniform sampling), the NEES (6 dof) and NIS (3 dof) must lie in their 95% chi-square bands;
// with Q mistuned by a factor of 100 either way they must not (the test has power).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>
#include <random>
#include <vector>

#include "foresight/testing/chi_squared_band.hpp"
#include "kf_cv_filter.hpp"
#include "kf_cv_test_options.hpp"

namespace foresight::kf_cv {
namespace {

constexpr std::uint64_t kConsistencySeed = 1234567;
constexpr int kRuns = 100;
constexpr int kSteps = 100;
constexpr double kTrueProcessNoise = 1.0;

using foresight::testing::Band;
using foresight::testing::mean_chi_squared_band;

struct Consistency {
  std::vector<double> nees_by_step;  ///< mean over runs, steps 1..kSteps-1
  double mean_nis = 0.0;             ///< over runs and steps 2..kSteps-1
  int nis_samples = 0;
};

/// One axis' process noise over dt, sampled exactly: [dp; dv] ~ N(0, q [dt^3/3, dt^2/2; dt^2/2,
/// dt]).
Eigen::Vector2d process_noise_sample(double dt, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix2d q;
  q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  const Eigen::Matrix2d l = Eigen::LLT<Eigen::Matrix2d>(kTrueProcessNoise * q).matrixL();
  return l * Eigen::Vector2d(normal(rng), normal(rng));
}

Consistency monte_carlo(double filter_process_noise) {
  std::mt19937_64 rng(kConsistencySeed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> gap(0.05, 0.15);
  const Vec3 sigma(0.2, 0.3, 0.1);
  const Mat3 r = sigma.cwiseProduct(sigma).asDiagonal();
  const KfCvOptions options = test::options_with(
      {{"accel_noise_density", filter_process_noise}, {"gate_probability", 1.0}});

  Consistency result;
  result.nees_by_step.assign(kSteps, 0.0);
  double nis_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    Vec3 position(normal(rng), normal(rng), normal(rng));
    Vec3 velocity(normal(rng), normal(rng), normal(rng));
    double t = 0.0;
    auto measure = [&] {
      const Vec3 noise(sigma.x() * normal(rng), sigma.y() * normal(rng), sigma.z() * normal(rng));
      return test::position_fix(t, position + noise, r);
    };
    KfCvFilter filter(options, measure());
    for (int k = 1; k < kSteps; ++k) {
      const double dt = gap(rng);
      t += dt;
      position += dt * velocity;
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector2d w = process_noise_sample(dt, rng);
        position(axis) += w(0);
        velocity(axis) += w(1);
      }
      const UpdateOutcome outcome = filter.update(measure());
      EXPECT_EQ(outcome.result, UpdateResult::accepted)
          << "run " << run << " step " << k << ", seed " << kConsistencySeed;
      if (k >= 2) {
        nis_sum += outcome.nis;
        ++result.nis_samples;
      }
      const TrackEstimate e = filter.estimate();
      Vec6 truth;
      truth << position, velocity;
      const Vec6 error = truth - e.state;
      result.nees_by_step[k] += error.dot(e.covariance.ldlt().solve(error)) / kRuns;
    }
  }
  result.nees_by_step.erase(result.nees_by_step.begin());  // step 0 has no velocity estimate
  result.mean_nis = nis_sum / result.nis_samples;
  return result;
}

double fraction_inside(const std::vector<double>& values, const Band& band) {
  int inside = 0;
  for (const double v : values) inside += band.contains(v) ? 1 : 0;
  return static_cast<double>(inside) / static_cast<double>(values.size());
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

struct Verdict {
  double nees_fraction_inside;
  double nees_mean;
  double nis_mean;
  Band nees_band;
  Band nis_band;
};

Verdict judge(double q_ratio) {
  const Consistency c = monte_carlo(q_ratio * kTrueProcessNoise);
  const Band nees_band = mean_chi_squared_band(6, kRuns);
  const Band nis_band = mean_chi_squared_band(3, c.nis_samples);
  const Verdict v{fraction_inside(c.nees_by_step, nees_band), mean(c.nees_by_step), c.mean_nis,
                  nees_band, nis_band};
  std::printf(
      "q_filter/q_true = %-6g  NEES: mean %.3f, %.0f%% of steps in [%.3f, %.3f]   "
      "NIS: mean %.4f, band [%.4f, %.4f]   (%d runs x %d steps, seed %llu)\n",
      q_ratio, v.nees_mean, 100.0 * v.nees_fraction_inside, nees_band.low, nees_band.high,
      v.nis_mean, nis_band.low, nis_band.high, kRuns, kSteps,
      static_cast<unsigned long long>(kConsistencySeed));
  return v;
}

TEST(KfCvConsistency, NeesAndNisLieInTheirBandsWhenTheModelMatches) {
  const Verdict v = judge(1.0);
  // Per-step NEES means fall in the 95% band 95% of the time; they are correlated in time, so
  // allow some slack below 0.95.
  EXPECT_GE(v.nees_fraction_inside, 0.85) << "seed " << kConsistencySeed;
  EXPECT_TRUE(v.nees_band.contains(v.nees_mean))
      << "time-averaged NEES " << v.nees_mean << ", seed " << kConsistencySeed;
  // Innovations of a consistent filter are independent, so the pooled NIS has an exact band.
  EXPECT_TRUE(v.nis_band.contains(v.nis_mean))
      << "NIS " << v.nis_mean << ", seed " << kConsistencySeed;
}

TEST(KfCvConsistency, AProcessNoise100TimesTooSmallIsCaught) {
  const Verdict v = judge(0.01);
  EXPECT_LE(v.nees_fraction_inside, 0.2) << "seed " << kConsistencySeed;
  EXPECT_GT(v.nis_mean, v.nis_band.high) << "seed " << kConsistencySeed;
}

TEST(KfCvConsistency, AProcessNoise100TimesTooLargeIsCaught) {
  const Verdict v = judge(100.0);
  EXPECT_LE(v.nees_fraction_inside, 0.2) << "seed " << kConsistencySeed;
  EXPECT_LT(v.nis_mean, v.nis_band.low) << "seed " << kConsistencySeed;
}

}  // namespace
}  // namespace foresight::kf_cv
