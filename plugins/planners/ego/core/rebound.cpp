#include "rebound.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace foresight::ego {
namespace {

constexpr double kParallel = 1e-9;  // below this a vector has no direction

Vec3 position_at(const ControlPoints& q, const ClearanceSample& sample) {
  return q.middleCols<4>(sample.segment) * sample.weights;
}

}  // namespace

Vec3 sideways(const Vec3& offset, const Vec3& relative_motion) {
  const double speed = relative_motion.norm();
  const Vec3 along = speed > kParallel ? (relative_motion / speed).eval() : Vec3::UnitX();
  const Vec3 across = offset - offset.dot(along) * along;
  if (across.norm() > kParallel) return across.normalized();
  const Vec3 horizontal = Vec3::UnitZ().cross(along);
  if (horizontal.norm() > kParallel) return horizontal.normalized();
  return Vec3::UnitX().cross(along).normalized();
}

int Rebound::update(const ControlPoints& q, SplineCost& cost) {
  const std::size_t bodies = directions_.size();
  int new_directions = 0;
  for (std::size_t body = 0; body < bodies; ++body) {
    if (!directions_[body].isZero()) continue;
    double closest = std::numeric_limits<double>::infinity();
    std::size_t closest_sample = 0;
    for (std::size_t s = 0; s < cost.samples.size(); ++s) {
      const ClearanceTarget& target = cost.targets[cost.samples[s].first_target + body];
      const double clearance = euclidean_clearance(position_at(q, cost.samples[s]), target, nullptr);
      if (clearance < closest) {
        closest = clearance;
        closest_sample = s;
      }
    }
    const ClearanceTarget& at_closest = cost.targets[cost.samples[closest_sample].first_target + body];
    if (closest >= at_closest.clearance) continue;
    // The relative motion across the closest sample, from its neighbours.
    const std::size_t before = closest_sample == 0 ? 0 : closest_sample - 1;
    const std::size_t after = std::min(closest_sample + 1, cost.samples.size() - 1);
    const auto offset = [&](std::size_t s) {
      return (position_at(q, cost.samples[s]) - cost.targets[cost.samples[s].first_target + body].center).eval();
    };
    directions_[body] = sideways(offset(closest_sample), offset(after) - offset(before));
    ++new_directions;
  }
  for (const ClearanceSample& sample : cost.samples) {
    const Vec3 position = position_at(q, sample);
    for (std::size_t body = 0; body < bodies; ++body) {
      ClearanceTarget& target = cost.targets[sample.first_target + body];
      if (directions_[body].isZero() || !target.push.isZero()) continue;
      if (euclidean_clearance(position, target, nullptr) < target.clearance) target.push = directions_[body];
    }
  }
  return new_directions;
}

}  // namespace foresight::ego
