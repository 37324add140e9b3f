#include "initial_guess.hpp"

#include "spline/clamped_bspline.hpp"
#include "spline/spline_basis.hpp"

namespace foresight::ego {

Eigen::Matrix<double, 3, 6> quintic_to_rest(const TrajectoryPoint& start, const Vec3& target,
                                            double duration) {
  const double T = duration;
  // What a quadratic from the start state leaves to the terms of degree 3 to 5 at T.
  const Vec3 position_left =
      target - start.position - start.velocity * T - 0.5 * start.acceleration * T * T;
  const Vec3 velocity_left = -start.velocity - start.acceleration * T;
  const Vec3 acceleration_left = -start.acceleration;
  Eigen::Matrix<double, 3, 6> c;
  c.col(0) = start.position;
  c.col(1) = start.velocity;
  c.col(2) = 0.5 * start.acceleration;
  c.col(3) = (10.0 * position_left - 4.0 * velocity_left * T + 0.5 * acceleration_left * T * T) /
             (T * T * T);
  c.col(4) = (-15.0 * position_left + 7.0 * velocity_left * T - acceleration_left * T * T) /
             (T * T * T * T);
  c.col(5) = (6.0 * position_left - 3.0 * velocity_left * T + 0.5 * acceleration_left * T * T) /
             (T * T * T * T * T);
  return c;
}

ControlPoints initial_guess(const TrajectoryPoint& start, const Vec3& target, int segments,
                            double delta_t) {
  const Eigen::Matrix<double, 3, 6> quintic = quintic_to_rest(start, target, segments * delta_t);
  const std::vector<double> knots = planners::detail::clamped_uniform_knots(3, segments);
  ControlPoints q(3, segments + 3);
  const auto fixed =
      planners::initial_control_points(start.position, start.velocity, start.acceleration, delta_t);
  for (int i = 0; i < 3; ++i) q.col(i) = fixed[static_cast<std::size_t>(i)];
  for (Eigen::Index i = 3; i < q.cols() - 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double tau = (knots[k + 1] + knots[k + 2] + knots[k + 3]) / 3.0 * delta_t;
    Vec3 p = Vec3::Zero();
    for (int power = 5; power >= 0; --power) p = p * tau + quintic.col(power);
    q.col(i) = p;
  }
  for (Eigen::Index i = q.cols() - 3; i < q.cols(); ++i) q.col(i) = target;
  return q;
}

}  // namespace foresight::ego
