#include "kf_cv/covariance_guard.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include "kf_cv/cholesky3.hpp"

namespace foresight::kf_cv {

bool ensure_positive_definite(Mat6& covariance) {
  if (Eigen::LLT<Mat6>(covariance).info() == Eigen::Success) return false;
  const Eigen::SelfAdjointEigenSolver<Mat6> solver(0.5 * (covariance + covariance.transpose()));
  const double largest =
      std::max(solver.eigenvalues().maxCoeff(), std::numeric_limits<double>::min());
  const Vec6 clipped = solver.eigenvalues().cwiseMax(kEigenvalueFloor * largest);
  const Mat6 repaired =
      solver.eigenvectors() * clipped.asDiagonal() * solver.eigenvectors().transpose();
  covariance = 0.5 * (repaired + repaired.transpose());
  return true;
}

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

}  // namespace foresight::kf_cv
