#include "cv_update.hpp"

namespace foresight::kf_cv {

Innovation compute_innovation(const predictors::CvGaussian& belief, const Vec3& z,
                              const Mat3& measurement_noise) {
  Innovation result;
  result.residual = z - belief.position;
  result.factor = predictors::Cholesky3(belief.pp + measurement_noise);
  if (result.valid()) result.nis = result.factor.solve_lower(result.residual).squaredNorm();
  return result;
}

void joseph_update(predictors::CvGaussian& belief, const Innovation& innovation,
                   const Mat3& measurement_noise) {
  // K' = S^-1 H P = S^-1 [Ppp, Ppv]: the gain's position rows Kp and velocity rows Kv.
  Eigen::Matrix<double, 3, 6> hp;
  hp << belief.pp, belief.pv;
  const Eigen::Matrix<double, 3, 6> gain_transposed = innovation.factor.solve(hp);
  const Mat3 kp = gain_transposed.leftCols<3>().transpose();
  const Mat3 kv = gain_transposed.rightCols<3>().transpose();

  belief.position += kp * innovation.residual;
  belief.velocity += kv * innovation.residual;

  // (I - K H) = [I - Kp, 0; -Kv, I]; the blocks of (I - K H) P (I - K H)' + K R K'.
  const Mat3 keep = Mat3::Identity() - kp;
  const Mat3 keep_pp = keep * belief.pp;
  const Mat3 r_kp = measurement_noise * kp.transpose();
  const Mat3 r_kv = measurement_noise * kv.transpose();
  const Mat3 vp_left = belief.pv.transpose() - kv * belief.pp;
  const Mat3 pp = keep_pp * keep.transpose() + kp * r_kp;
  const Mat3 pv = keep * belief.pv - keep_pp * kv.transpose() + kp * r_kv;
  const Mat3 vv = belief.vv - vp_left * kv.transpose() - kv * belief.pv + kv * r_kv;
  belief.pp = 0.5 * (pp + pp.transpose());
  belief.pv = pv;
  belief.vv = 0.5 * (vv + vv.transpose());
}

}  // namespace foresight::kf_cv
