// The IMM's Markov chain over its motion models, and the arithmetic of mode probabilities.
//
// Convention (Bar-Shalom, Li, Kirubarajan, ch. 11.6): transition(i, j) is the probability that a
// target in mode i at one measurement is in mode j at the next, so every ROW sums to 1
// (transition_matrix_problem() refuses anything else). The chain steps once per accepted
// measurement, as in the discrete-time IMM.
//
// Mode likelihoods are Gaussian densities of the innovation, which underflow to 0 for a
// measurement a few dozen sigmas from a mode's prediction (and do so for every mode at once after
// a long gap). The posterior is therefore formed from log-likelihoods with the log-sum-exp shift:
// the most likely mode's weight is exp(0) = 1 before normalisation, so the sum is never 0 and the
// probabilities stay finite and sum to 1.
#pragma once

#include <string>

#include "foresight/types.hpp"

namespace foresight::imm {

inline constexpr int kMaxModes = 3;
/// Fixed-capacity (no heap) vectors and matrices over the modes.
using ModeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModes, 1>;
using ModeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxModes, kMaxModes>;

/// Row sums of a transition matrix may differ from 1 by this much (decimal YAML input).
inline constexpr double kRowSumTolerance = 1e-9;

/// Why `transition` is not a row-stochastic square matrix, or an empty string when it is.
std::string transition_matrix_problem(const ModeMatrix& transition);

/// The IMM's interaction step for mode probabilities mu: the predicted probabilities
/// c_j = sum_i transition(i, j) mu_i, and the mixing weights weights(i, j) = transition(i, j) mu_i
/// / c_j, each column summing to 1. A mode with c_j = 0 gets weight 1 on itself (its probability
/// is 0, so what it holds does not matter, but it must stay a valid state).
struct Mixing {
  ModeVector predicted;
  ModeMatrix weights;
};
Mixing mix(const ModeMatrix& transition, const ModeVector& probabilities);

/// log N(y; 0, S) for a 3-vector innovation with NIS y' S^-1 y and log det S.
double gaussian_log_likelihood(double nis, double log_det_s);

/// mu_j proportional to predicted_j exp(log_likelihood_j), normalised in log space. If no mode
/// has a finite log weight (every predicted probability 0, or no finite likelihood) the predicted
/// probabilities are returned: the measurement says nothing about the mode.
ModeVector posterior_probabilities(const ModeVector& predicted, const ModeVector& log_likelihoods);

}  // namespace foresight::imm
