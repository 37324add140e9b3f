// Monte Carlo consistency of the IMM (Bar-Shalom, Li, Kirubarajan, ch. 5.4 and 11.6): on targets
// simulated with one of its own models (constant velocity; coordinated turn with a random-walk
// turn rate), with the paper-like non-uniform sampling, the NEES of the mixture's position and
// velocity (6 dof) and the NIS of the mixture's predicted measurement (3 dof) must lie in their
// 95% chi-square bands, both for the single-model filter of the target's model and for a
// multiple-model IMM (the ct target with cv, ca and ct; the cv target with cv and ct). A turning
// target tracked by cv alone must fail (the test has power).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>
#include <vector>

#include "foresight/testing/chi_squared_band.hpp"
#include "imm_filter.hpp"
#include "imm_test_support.hpp"

namespace foresight::imm {
namespace {

constexpr std::uint64_t kSeed = 24680;
constexpr int kRuns = 100;
constexpr int kSteps = 100;

using foresight::testing::Band;
using foresight::testing::mean_chi_squared_band;

/// A draw from N(0, q) for a positive semi-definite q (by its symmetric square root).
StateVector sample(const StateMatrix& q, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const Eigen::SelfAdjointEigenSolver<StateMatrix> solver(q);
  StateVector white;
  for (int i = 0; i < kStateSize; ++i) white(i) = normal(rng);
  return solver.eigenvectors() * solver.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
         white;
}

struct Verdict {
  double nees_fraction_inside = 0.0;
  double nees_mean = 0.0;
  double nis_mean = 0.0;
  Band nees_band{};
  Band nis_band{};
};

Verdict monte_carlo(MotionModel truth_model, const std::string& filter_models,
                    std::map<std::string, ParamValue> settings = {}) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> gap(0.05, 0.15);
  const Vec3 sigma(0.2, 0.3, 0.1);
  const Mat3 r = sigma.cwiseProduct(sigma).asDiagonal();
  settings.emplace("models", filter_models);
  settings.emplace("gate_probability", 1.0);
  // The truth's initial turn rate is drawn from N(0, 0.5^2); the filter starts from that prior.
  settings.emplace("initial_turn_rate_sigma", 0.5);
  const ImmOptions options = test::options_with(settings);
  const ProcessNoiseDensities& q = options.process_noise;

  std::vector<double> nees_by_step(kSteps, 0.0);
  double nis_sum = 0.0;
  int nis_samples = 0;
  for (int run = 0; run < kRuns; ++run) {
    StateVector truth = StateVector::Zero();
    for (int i = 0; i < 6; ++i) truth(i) = (i < 3 ? 1.0 : 2.0) * normal(rng);
    truth(kTurnRate) = 0.5 * normal(rng);
    truth = truth.cwiseProduct(owned_components(truth_model));
    double t = 0.0;
    auto measure = [&] {
      const Vec3 noise(sigma.x() * normal(rng), sigma.y() * normal(rng), sigma.z() * normal(rng));
      return test::position_fix(t, truth.head<3>() + noise, r);
    };
    ImmFilter filter(options, measure());
    for (int k = 1; k < kSteps; ++k) {
      const double dt = gap(rng);
      t += dt;
      const Transition step = propagate(truth_model, truth, dt, q);
      truth = step.mean + sample(step.noise, rng);
      const UpdateOutcome outcome = filter.update(measure());
      EXPECT_EQ(outcome.result, UpdateResult::accepted) << "run " << run << " step " << k;
      if (k >= 2) {
        nis_sum += outcome.nis;
        ++nis_samples;
      }
      const TrackEstimate e = filter.estimate();
      const Vec6 error = truth.head<6>() - e.state;
      nees_by_step[k] += error.dot(e.covariance.ldlt().solve(error)) / kRuns;
    }
  }
  nees_by_step.erase(nees_by_step.begin());  // step 0 has no velocity estimate
  Verdict v;
  v.nees_band = mean_chi_squared_band(6, kRuns);
  v.nis_band = mean_chi_squared_band(3, nis_samples);
  int inside = 0;
  for (const double nees : nees_by_step) {
    inside += v.nees_band.contains(nees) ? 1 : 0;
    v.nees_mean += nees / static_cast<double>(nees_by_step.size());
  }
  v.nees_fraction_inside = static_cast<double>(inside) / static_cast<double>(nees_by_step.size());
  v.nis_mean = nis_sum / nis_samples;
  std::printf(
      "truth %s, filter [%s]: NEES mean %.3f, %.0f%% of steps in [%.3f, %.3f]; NIS mean %.4f, "
      "band [%.4f, %.4f] (%d runs x %d steps, seed %llu)\n",
      to_string(truth_model), filter_models.c_str(), v.nees_mean, 100.0 * v.nees_fraction_inside,
      v.nees_band.low, v.nees_band.high, v.nis_mean, v.nis_band.low, v.nis_band.high, kRuns, kSteps,
      static_cast<unsigned long long>(kSeed));
  return v;
}

void expect_consistent(const Verdict& v) {
  // Per-step NEES means fall in the 95% band 95% of the time; they are correlated in time, so
  // allow some slack below 0.95 (as kf_cv's consistency test does).
  EXPECT_GE(v.nees_fraction_inside, 0.85) << "seed " << kSeed;
  EXPECT_TRUE(v.nees_band.contains(v.nees_mean)) << "time-averaged NEES " << v.nees_mean;
  EXPECT_TRUE(v.nis_band.contains(v.nis_mean)) << "NIS " << v.nis_mean;
}

TEST(ImmConsistency, CvTargetWithTheCvModel) {
  expect_consistent(monte_carlo(MotionModel::cv, "cv"));
}

TEST(ImmConsistency, CtTargetWithTheCtModel) {
  // A turn rate that wanders slowly enough for the EKF's linearisation. With the default q_omega
  // (0.5 rad^2/s^3, omega drifting by 2 rad/s in 10 s) this filter's NEES mean is 6.4 and its
  // NIS 3.06: the EKF's known overconfidence under strong nonlinearity, a few per cent.
  expect_consistent(monte_carlo(MotionModel::ct, "ct", {{"ct_turn_rate_density", 0.05}}));
}

TEST(ImmConsistency, CtTargetWithTheThreeModelImm) {
  expect_consistent(monte_carlo(MotionModel::ct, "cv, ca, ct"));
}

TEST(ImmConsistency, CvTargetWithTheCvCtImm) {
  // A target that never manoeuvres: modes that persist longer let the cv mode's probability
  // settle near 1, where the mixture is the cv filter. (With ca in the set as well the mixture is
  // mildly conservative, NEES mean 5.8 and NIS 2.95 at persistence 0.999: the ca mode's jerk
  // noise keeps a share of the probability on a target that fits cv and ca equally.)
  expect_consistent(monte_carlo(MotionModel::cv, "cv, ct", {{"mode_persistence", 0.995}}));
}

TEST(ImmConsistency, ATurningTargetTrackedByCvAloneIsCaught) {
  const Verdict v = monte_carlo(MotionModel::ct, "cv");
  EXPECT_GT(v.nis_mean, v.nis_band.high) << "seed " << kSeed;
}

}  // namespace
}  // namespace foresight::imm
