// The Markov chain's validation and the mode-probability arithmetic, against hand-computed values.
#include "mode_probabilities.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foresight::imm {
namespace {

ModeMatrix matrix2(double a, double b, double c, double d) {
  ModeMatrix m(2, 2);
  m << a, b, c, d;
  return m;
}

TEST(ModeProbabilities, AcceptsARowStochasticMatrix) {
  EXPECT_EQ(transition_matrix_problem(matrix2(0.9, 0.1, 0.2, 0.8)), "");
  EXPECT_EQ(transition_matrix_problem(ModeMatrix::Identity(3, 3)), "");
}

TEST(ModeProbabilities, RefusesAColumnStochasticMatrixNamingTheRow) {
  // Columns sum to 1, rows do not: the transposed (filterpy-docstring) convention.
  const std::string problem = transition_matrix_problem(matrix2(0.9, 0.2, 0.1, 0.8));
  EXPECT_NE(problem.find("row 0 sums to 1.1"), std::string::npos) << problem;
}

TEST(ModeProbabilities, RefusesEntriesOutsideTheUnitInterval) {
  const std::string problem = transition_matrix_problem(matrix2(1.2, -0.2, 0.5, 0.5));
  EXPECT_NE(problem.find("entry (0, 0)"), std::string::npos) << problem;
}

TEST(ModeProbabilities, RefusesANonSquareMatrix) {
  EXPECT_NE(transition_matrix_problem(ModeMatrix::Constant(2, 3, 1.0 / 3.0)).find("square"),
            std::string::npos);
}

TEST(ModeProbabilities, MixingFollowsBayesRule) {
  // mu = (0.75, 0.25), T = [0.9 0.1; 0.2 0.8]: c = (0.725, 0.275),
  // weights(i, j) = T(i, j) mu_i / c_j.
  ModeVector mu(2);
  mu << 0.75, 0.25;
  const Mixing m = mix(matrix2(0.9, 0.1, 0.2, 0.8), mu);
  EXPECT_NEAR(m.predicted(0), 0.725, 1e-15);
  EXPECT_NEAR(m.predicted(1), 0.275, 1e-15);
  EXPECT_NEAR(m.weights(0, 0), 0.675 / 0.725, 1e-15);
  EXPECT_NEAR(m.weights(1, 0), 0.05 / 0.725, 1e-15);
  EXPECT_NEAR(m.weights(0, 1), 0.075 / 0.275, 1e-15);
  EXPECT_NEAR(m.weights(1, 1), 0.2 / 0.275, 1e-15);
}

TEST(ModeProbabilities, AnUnreachableModeMixesOnlyWithItself) {
  ModeVector mu(2);
  mu << 1.0, 0.0;
  const Mixing m = mix(ModeMatrix::Identity(2, 2), mu);
  EXPECT_EQ(m.predicted(1), 0.0);
  EXPECT_EQ(m.weights(1, 1), 1.0);
  EXPECT_EQ(m.weights(0, 1), 0.0);
}

TEST(ModeProbabilities, GaussianLogLikelihoodIsTheLogDensity) {
  // N(0; 0, I_3) = (2 pi)^-3/2.
  EXPECT_NEAR(gaussian_log_likelihood(0.0, 0.0), -1.5 * std::log(2.0 * M_PI), 1e-14);
  EXPECT_NEAR(gaussian_log_likelihood(4.0, std::log(8.0)),
              -2.0 - 0.5 * std::log(8.0) - 1.5 * std::log(2.0 * M_PI), 1e-14);
}

TEST(ModeProbabilities, PosteriorSurvivesLikelihoodsThatUnderflow) {
  // exp(-1e5) is 0 in double precision; the ratio of the two posteriors is still
  // (0.4 / 0.6) e^-10, up to the rounding of log weights near -1e5 (ulp 1.5e-11).
  ModeVector predicted(2);
  predicted << 0.6, 0.4;
  ModeVector log_likelihoods(2);
  log_likelihoods << -1e5, -1e5 - 10.0;
  const ModeVector posterior = posterior_probabilities(predicted, log_likelihoods);
  ASSERT_TRUE(posterior.allFinite());
  EXPECT_NEAR(posterior.sum(), 1.0, 1e-15);
  const double expected = (0.4 / 0.6) * std::exp(-10.0);
  EXPECT_NEAR(posterior(1) / posterior(0), expected, 1e-9 * expected);
}

TEST(ModeProbabilities, NoUsableLikelihoodLeavesThePredictedProbabilities) {
  ModeVector predicted(2);
  predicted << 0.3, 0.7;
  ModeVector log_likelihoods(2);
  log_likelihoods << -INFINITY, NAN;
  EXPECT_EQ(posterior_probabilities(predicted, log_likelihoods), predicted);
}

}  // namespace
}  // namespace foresight::imm
