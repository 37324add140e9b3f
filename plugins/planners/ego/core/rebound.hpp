// Rebound: EGO's {p, v} pairs, for bodies that move.
//
// EGO-Planner finds where its control points collide, runs A* around each colliding run and
// pairs each point with an anchor p on the obstacle's surface and a direction v towards the A*
// path; the collision cost then pushes the point along v only, so the path goes around instead
// of being pushed back along itself, and new pairs are added ("rebound") whenever the optimised
// path meets another obstacle. Here the bodies move, so there is no map to search: the way round
// a body is the side the path already passes it on. For each body the plan comes too close to,
// at the sample where it comes closest, v is the part of (point - body centre) across the
// relative motion of the two (sideways in the horizontal plane when the path meets the centre
// head-on). Every sample at which the plan is within the wanted clearance of that body is then
// measured along v (ClearanceTarget::push), and stays so on later restarts.
#pragma once

#include <vector>

#include "spline_cost.hpp"

namespace foresight::ego {

class Rebound {
 public:
  /// body_count: the number of bodies at every sample of the cost (Surroundings::size()).
  explicit Rebound(std::size_t body_count) : directions_(body_count, Vec3::Zero()) {}

  /// Chooses a direction for each body q comes within the wanted clearance of and that has none
  /// yet, and sets it on every sample within the wanted clearance of a body with a direction.
  /// Returns how many bodies got a new direction.
  int update(const ControlPoints& q, SplineCost& cost);

 private:
  std::vector<Vec3> directions_;
};

/// A unit vector across `relative_motion` in the direction of `offset` (the offset's part
/// perpendicular to the motion); when the offset has no such part, the horizontal perpendicular
/// to the motion (z x motion), or x x motion for a vertical motion.
Vec3 sideways(const Vec3& offset, const Vec3& relative_motion);

}  // namespace foresight::ego
