#include "mode_probabilities.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace foresight::imm {

std::string transition_matrix_problem(const ModeMatrix& transition) {
  std::ostringstream problem;
  if (transition.rows() != transition.cols() || transition.rows() == 0) {
    problem << "it is " << transition.rows() << " x " << transition.cols()
            << "; it must be square, one row and one column per model";
    return problem.str();
  }
  for (Eigen::Index i = 0; i < transition.rows(); ++i) {
    for (Eigen::Index j = 0; j < transition.cols(); ++j) {
      const double p = transition(i, j);
      if (!(p >= 0.0 && p <= 1.0)) {
        problem << "entry (" << i << ", " << j << ") is " << p << "; probabilities lie in [0, 1]";
        return problem.str();
      }
    }
    const double sum = transition.row(i).sum();
    if (std::abs(sum - 1.0) > kRowSumTolerance) {
      problem.precision(12);
      problem << "row " << i << " sums to " << sum
              << "; row i holds the probabilities of moving from model i to each model, so it "
                 "must sum to 1";
      return problem.str();
    }
  }
  return {};
}

Mixing mix(const ModeMatrix& transition, const ModeVector& probabilities) {
  Mixing m;
  m.predicted = transition.transpose() * probabilities;
  m.weights = transition.array().colwise() * probabilities.array();
  for (Eigen::Index j = 0; j < m.weights.cols(); ++j) {
    if (m.predicted(j) > 0.0) {
      m.weights.col(j) /= m.predicted(j);
    } else {
      m.weights.col(j).setZero();
      m.weights(j, j) = 1.0;
    }
  }
  return m;
}

double gaussian_log_likelihood(double nis, double log_det_s) {
  constexpr double kLogTwoPi = 1.8378770664093453;
  return -0.5 * (nis + log_det_s + 3.0 * kLogTwoPi);
}

ModeVector posterior_probabilities(const ModeVector& predicted, const ModeVector& log_likelihoods) {
  ModeVector log_weight(predicted.size());
  double largest = -std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < predicted.size(); ++j) {
    const bool usable = predicted(j) > 0.0 && std::isfinite(log_likelihoods(j));
    log_weight(j) = usable ? std::log(predicted(j)) + log_likelihoods(j)
                           : -std::numeric_limits<double>::infinity();
    if (log_weight(j) > largest) largest = log_weight(j);
  }
  if (!std::isfinite(largest)) return predicted;
  ModeVector posterior = (log_weight.array() - largest).exp();
  return posterior / posterior.sum();
}

}  // namespace foresight::imm
