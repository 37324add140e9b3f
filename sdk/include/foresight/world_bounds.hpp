// WorldBounds: where an agent's sphere must stay, as the pipeline's world.bounds says: above a
// floor, and inside a box when there is one.
//
// The run's referee counts every exit as a failed run (RunMetrics::bounds_exits), so a planner
// that can keep its plans inside should: the host gives them in PlanningProblem::bounds. An axis
// side with no bound is infinite. centre_region() turns them into the box the agent's centre may
// occupy, which is what a planner's position constraints need: shrunk by the agent's radius, and
// finite (an unbounded side is placed at the largest coordinate a run may have, kMaxCoordinate),
// since optimisers take finite bounds.
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>

#include "foresight/types.hpp"

namespace foresight {

/// m: the largest |coordinate| of any position a run may hold. The host refuses a pipeline whose
/// starts, goals, boxes or obstacle positions go past it (docs/config-reference.md).
inline constexpr double kMaxCoordinate = 1e6;

struct WorldBounds {
  /// The lowest corner the sphere must stay above, per axis (the floor is min.z()); -infinity:
  /// none on that side.
  Vec3 min = Vec3::Constant(-std::numeric_limits<double>::infinity());
  /// The highest corner the sphere must stay below; +infinity: none on that side.
  Vec3 max = Vec3::Constant(std::numeric_limits<double>::infinity());

  /// True when at least one side is bounded.
  bool bounded() const { return min.array().isFinite().any() || max.array().isFinite().any(); }
};

/// Whether a sphere of `radius` at `centre` is inside `bounds` (touching a side counts as out).
inline bool sphere_inside(const WorldBounds& bounds, const Vec3& centre, double radius) {
  return ((centre.array() - radius) > bounds.min.array()).all() &&
         ((centre.array() + radius) < bounds.max.array()).all();
}

/// The box the centre of a sphere of `radius` may occupy inside `bounds`, with every unbounded
/// side at +-kMaxCoordinate; nullopt when no side is bounded. The box is empty where the bounds
/// are narrower than the sphere's diameter.
inline std::optional<Eigen::AlignedBox3d> centre_region(const WorldBounds& bounds, double radius) {
  if (!bounds.bounded()) return std::nullopt;
  const Vec3 far = Vec3::Constant(kMaxCoordinate);
  const Vec3 low = bounds.min.array().isFinite().select(bounds.min.array() + radius, -far);
  const Vec3 high = bounds.max.array().isFinite().select(bounds.max.array() - radius, far);
  return Eigen::AlignedBox3d(low, high);
}

}  // namespace foresight
