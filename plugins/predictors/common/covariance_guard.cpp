#include "covariance_guard.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include "cholesky3.hpp"

namespace foresight::predictors {

template <int N>
bool ensure_positive_definite(Eigen::Matrix<double, N, N>& covariance) {
  using Matrix = Eigen::Matrix<double, N, N>;
  if (Eigen::LLT<Matrix>(covariance).info() == Eigen::Success) return false;
  const Eigen::SelfAdjointEigenSolver<Matrix> solver(0.5 * (covariance + covariance.transpose()));
  const double largest =
      std::max(solver.eigenvalues().maxCoeff(), std::numeric_limits<double>::min());
  const Eigen::Matrix<double, N, 1> clipped =
      solver.eigenvalues().cwiseMax(kEigenvalueFloor * largest);
  const Matrix repaired =
      solver.eigenvectors() * clipped.asDiagonal() * solver.eigenvectors().transpose();
  covariance = 0.5 * (repaired + repaired.transpose());
  return true;
}

template bool ensure_positive_definite<6>(Eigen::Matrix<double, 6, 6>&);
template bool ensure_positive_definite<7>(Eigen::Matrix<double, 7, 7>&);
template bool ensure_positive_definite<9>(Eigen::Matrix<double, 9, 9>&);

bool ensure_positive_definite(Mat6& covariance) { return ensure_positive_definite<6>(covariance); }

bool is_positive_definite(const CvGaussian& belief) {
  const Cholesky3 position(belief.pp);
  if (!position.ok()) return false;
  const Mat3 w = position.solve_lower(belief.pv);  // L^-1 Ppv, so Ppv' Ppp^-1 Ppv = w' w
  return Cholesky3(belief.vv - w.transpose() * w).ok();
}

bool ensure_positive_definite(CvGaussian& belief) {
  if (is_positive_definite(belief)) return false;
  Mat6 covariance = belief.covariance();
  if (!ensure_positive_definite(covariance)) return false;
  belief = CvGaussian::from(belief.state(), covariance);
  return true;
}

}  // namespace foresight::predictors
