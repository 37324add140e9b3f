#include "clearance.hpp"

#include <cmath>

namespace foresight::ego {

double signed_box_distance(const Vec3& p, const Vec3& center, const Vec3& half_widths,
                           Vec3* gradient) {
  const Vec3 offset = p - center;
  const Vec3 sign = offset.unaryExpr([](double v) { return v < 0.0 ? -1.0 : 1.0; });
  const Vec3 beyond = offset.cwiseAbs() - half_widths;  // per axis: > 0 outside that slab
  const Vec3 outside = beyond.cwiseMax(0.0);
  const double outside_distance = outside.norm();
  if (outside_distance > 0.0) {
    if (gradient != nullptr) *gradient = sign.cwiseProduct(outside) / outside_distance;
    return outside_distance;
  }
  Eigen::Index nearest_face = 0;
  const double depth = beyond.maxCoeff(&nearest_face);
  if (gradient != nullptr) *gradient = Vec3::Unit(nearest_face) * sign(nearest_face);
  return depth;
}

double euclidean_clearance(const Vec3& p, const ClearanceTarget& target, Vec3* gradient) {
  return signed_box_distance(p, target.center, target.half_widths, gradient) - target.radius;
}

double clearance_of(const Vec3& p, const ClearanceTarget& target, Vec3* gradient) {
  if (target.push.isZero()) return euclidean_clearance(p, target, gradient);
  if (gradient != nullptr) *gradient = target.push;
  const double support = target.push.cwiseAbs().dot(target.half_widths) + target.radius;
  return (p - target.center).dot(target.push) - support;
}

double clearance_penalty(double violation, double clearance, double* derivative) {
  const double e = violation;
  const double c = clearance;
  if (e <= 0.0) {
    if (derivative != nullptr) *derivative = 0.0;
    return 0.0;
  }
  if (e < c) {
    if (derivative != nullptr) *derivative = 3.0 * e * e;
    return e * e * e;
  }
  if (derivative != nullptr) *derivative = 6.0 * c * e - 3.0 * c * c;
  return 3.0 * c * e * e - 3.0 * c * c * e + c * c * c;
}

}  // namespace foresight::ego
