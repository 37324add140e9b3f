// The IMM filter's behaviour on its own: its mode probabilities stay a distribution through
// far-off measurements. tests/predictors/imm_kf_cv_test.cpp compares it with kf_cv (with one cv
// model it is kf_cv step for step; on a turn its ct mode takes over and it errs less).
#include "imm_filter.hpp"

#include <gtest/gtest.h>

#include <string>

#include "imm_test_support.hpp"

namespace foresight::imm {
namespace {

void expect_a_distribution(const ModeVector& mu, const std::string& when) {
  ASSERT_TRUE(mu.allFinite()) << when << ": " << mu.transpose();
  EXPECT_TRUE((mu.array() >= 0.0).all()) << when << ": " << mu.transpose();
  EXPECT_NEAR(mu.sum(), 1.0, 1e-12) << when;
}

TEST(ImmFilter, ModeProbabilitiesStayADistributionThroughFarOffMeasurements) {
  // Gating off, so that measurements kilometres away reach the likelihoods (each mode's
  // Gaussian density underflows to 0 there).
  ImmFilter imm(test::options_with({{"gate_probability", 1.0}}),
                test::position_fix(0.0, Vec3::Zero(), test::crazyflie_noise()));
  for (int k = 1; k <= 300; ++k) {
    const double t = 0.01 * k;
    Vec3 z(3.0 * t, 0.0, 1.0);
    if (k % 50 == 0) z.y() += 5000.0;
    ASSERT_EQ(imm.update(test::position_fix(t, z, test::crazyflie_noise())).result,
              UpdateResult::accepted);
    expect_a_distribution(imm.mode_probabilities(), "step " + std::to_string(k));
    ASSERT_TRUE(imm.estimate().covariance.allFinite()) << "step " << k;
  }
  EXPECT_EQ(imm.covariance_repairs(), 0u);
}

}  // namespace
}  // namespace foresight::imm
