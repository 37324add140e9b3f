// The POF measurement update (eqs. 12-16) of a CvGaussian with a position fix z = H x + v,
// H = [I 0], v ~ N(0, R).
//
// The innovation covariance S = Ppp + R is factorised once (Cholesky); the gain and the NIS come
// from solves with that factor, never from an explicit inverse. The covariance update uses the
// Joseph form (I - K H) P (I - K H)' + K R K', a sum of positive semi-definite terms that stays
// symmetric and positive semi-definite under rounding, where eq. 16's (I - K H) P does not.
#pragma once

#include "cholesky3.hpp"
#include "cv_gaussian.hpp"

namespace foresight::kf_cv {

struct Innovation {
  Vec3 residual = Vec3::Zero();  ///< y = z - H x (eq. 12)
  predictors::Cholesky3 factor;  ///< Cholesky factor of S (eq. 13)
  double nis = 0.0;              ///< y' S^-1 y

  /// False when S is not numerically positive definite (then nothing else is meaningful).
  bool valid() const { return factor.ok(); }
};

/// Eqs. 12-13 and the NIS, for the prior `belief`.
Innovation compute_innovation(const predictors::CvGaussian& belief, const Vec3& z,
                              const Mat3& measurement_noise);

/// Eqs. 14-15 and the Joseph form of eq. 16, in place. `innovation` must be valid and computed
/// from this `belief` and `measurement_noise`.
void joseph_update(predictors::CvGaussian& belief, const Innovation& innovation,
                   const Mat3& measurement_noise);

}  // namespace foresight::kf_cv
