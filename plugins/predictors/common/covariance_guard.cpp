#include "covariance_guard.hpp"

#include "cholesky3.hpp"

namespace foresight::predictors {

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
