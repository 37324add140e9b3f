#include "spline_cost.hpp"

#include <algorithm>
#include <cmath>

namespace foresight::ego {
namespace {

using planners::Basis;

/// (|x| - limit)^2 summed over the entries above the limit; adds d/dx to *gradient.
template <typename Matrix>
double excess_cost(const Matrix& x, double limit, Matrix* gradient) {
  double cost = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double excess = std::abs(x(i)) - limit;
    if (excess <= 0.0) continue;
    cost += excess * excess;
    if (gradient != nullptr) (*gradient)(i) += 2.0 * excess * (x(i) < 0.0 ? -1.0 : 1.0);
  }
  return cost;
}

/// Velocity control points are shared by neighbouring segments (segment j holds v_j, v_{j+1},
/// v_{j+2}) and knot accelerations too (the end of j is the start of j + 1): each is counted once,
/// from the first segment that holds it.
int first_new_velocity_point(int segment) { return segment == 0 ? 0 : 2; }
int first_new_acceleration_end(int segment) { return segment == 0 ? 0 : 1; }

/// True when p has the wanted clearance to the target's body by one axis alone (the Euclidean
/// clearance is at least the largest per-axis gap): the penalty is zero without the distance.
/// Most samples are far from most bodies; this keeps them to a few subtractions.
bool beyond_reach(const Vec3& p, const ClearanceTarget& target) {
  if (!target.push.isZero()) return false;
  const double axis_gap =
      ((p - target.center).cwiseAbs() - target.half_widths).maxCoeff() - target.radius;
  return axis_gap >= target.clearance;
}

}  // namespace

double SplineCost::smoothness(const ControlPoints& q, ControlPoints* gradient, double scale) const {
  double cost = 0.0;
  for (int j = 0; j < basis->num_pol(); ++j) {
    const Eigen::Vector4d& jerk = basis->jerk(j);
    const Vec3 scaled_jerk = q.middleCols<4>(j) * jerk;
    cost += scaled_jerk.squaredNorm();
    if (gradient != nullptr)
      gradient->middleCols<4>(j) += (2.0 * scale) * scaled_jerk * jerk.transpose();
  }
  return cost;
}

double SplineCost::feasibility(const ControlPoints& q, ControlPoints* gradient,
                               double scale) const {
  // In control-point units, like the smoothness term: the velocity points times delta_t against
  // max_vel delta_t, the knot accelerations times delta_t^2 against max_acc delta_t^2.
  double cost = 0.0;
  const double dt2 = delta_t * delta_t;
  for (int j = 0; j < basis->num_pol(); ++j) {
    const auto window = q.middleCols<4>(j);
    const Eigen::Matrix<double, 4, 3>& to_velocity = basis->velocity_vertices(j, Basis::b_spline);
    const Eigen::Matrix<double, 4, 2>& to_acceleration = basis->acceleration_ends(j);
    const Eigen::Matrix3d velocity_steps = window * to_velocity;
    const Eigen::Matrix<double, 3, 2> acceleration_steps = window * to_acceleration;
    Eigen::Matrix3d d_velocity = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> d_acceleration = Eigen::Matrix<double, 3, 2>::Zero();
    for (int c = first_new_velocity_point(j); c < 3; ++c) {
      Vec3 d = Vec3::Zero();
      cost += excess_cost<Vec3>(velocity_steps.col(c), max_vel * delta_t, &d);
      d_velocity.col(c) = d;
    }
    for (int c = first_new_acceleration_end(j); c < 2; ++c) {
      Vec3 d = Vec3::Zero();
      cost += excess_cost<Vec3>(acceleration_steps.col(c), max_acc * dt2, &d);
      d_acceleration.col(c) = d;
    }
    if (gradient != nullptr)
      gradient->middleCols<4>(j) += scale * (d_velocity * to_velocity.transpose() +
                                             d_acceleration * to_acceleration.transpose());
  }
  return cost;
}

double SplineCost::terminal(const ControlPoints& q, ControlPoints* gradient, double scale) const {
  const Vec3 miss = q.col(q.cols() - 1) - local_target;
  if (gradient != nullptr) gradient->col(q.cols() - 1) += (2.0 * scale) * miss;
  return miss.squaredNorm();
}

double SplineCost::clearance(const ControlPoints& q, ControlPoints* gradient, double scale) const {
  double cost = 0.0;
  for (const ClearanceSample& sample : samples) {
    if (sample.first_target == sample.end_target) continue;
    const auto window = q.middleCols<4>(sample.segment);
    const Vec3 position = window * sample.weights;
    Vec3 d_position = Vec3::Zero();
    for (std::size_t i = sample.first_target; i < sample.end_target; ++i) {
      const ClearanceTarget& target = targets[i];
      if (beyond_reach(position, target)) continue;
      Vec3 direction;
      const double violation = target.clearance - clearance_of(position, target, &direction);
      double d_violation = 0.0;
      cost += clearance_penalty(violation, target.clearance, &d_violation);
      d_position -= d_violation * direction;
    }
    if (gradient != nullptr)
      gradient->middleCols<4>(sample.segment) += (scale * d_position) * sample.weights.transpose();
  }
  return cost;
}

double SplineCost::weighted(const CostWeights& weights, const ControlPoints& q,
                            ControlPoints* gradient) const {
  return weights.smoothness * smoothness(q, gradient, weights.smoothness) +
         weights.feasibility * feasibility(q, gradient, weights.feasibility) +
         weights.terminal * terminal(q, gradient, weights.terminal) +
         weights.collision * clearance(q, gradient, weights.collision);
}

double LimitRatios::stretch() const { return std::max(velocity, std::sqrt(acceleration)); }

LimitRatios limit_ratios(const SplineCost& cost, const ControlPoints& q) {
  double speed = 0.0;
  double acceleration = 0.0;
  for (int j = 0; j < cost.basis->num_pol(); ++j) {
    const auto window = q.middleCols<4>(j);
    speed = std::max(
        speed, (window * cost.basis->velocity_vertices(j, Basis::b_spline)).cwiseAbs().maxCoeff());
    acceleration =
        std::max(acceleration, (window * cost.basis->acceleration_ends(j)).cwiseAbs().maxCoeff());
  }
  speed /= cost.delta_t;
  acceleration /= cost.delta_t * cost.delta_t;
  return {speed / cost.max_vel, acceleration / cost.max_acc};
}

std::vector<ClearanceSample> clearance_samples(const planners::SplineBasis& basis, int per_segment,
                                               double t_start, double delta_t) {
  std::vector<ClearanceSample> samples;
  samples.reserve(static_cast<std::size_t>(basis.num_pol() * per_segment));
  for (int j = 0; j < basis.num_pol(); ++j) {
    for (int k = 0; k < per_segment; ++k) {
      const double u = static_cast<double>(k + 1) / static_cast<double>(per_segment);
      ClearanceSample sample;
      sample.segment = j;
      sample.weights = basis.position_polynomial(j) * Eigen::Vector4d(1.0, u, u * u, u * u * u);
      sample.time = t_start + (static_cast<double>(j) + u) * delta_t;
      samples.push_back(sample);
    }
  }
  return samples;
}

}  // namespace foresight::ego
