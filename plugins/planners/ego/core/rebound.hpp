// Rebound: EGO's {p, v} pairs: A* for static boxes, the side already taken for bodies that move.
//
// EGO-Planner finds where its control points collide, runs A* around each colliding run and
// pairs each point with an anchor p on the obstacle's surface and a direction v towards the A*
// path; the collision cost then pushes the point along v only, so the path goes around instead
// of being pushed back along itself, and new pairs are added ("rebound") whenever the optimised
// path meets another obstacle.
//
// Static boxes get exactly that, at the clearance samples rather than the control points: each
// run of consecutive samples inside a grown box (and without a pair yet) is bridged by an A*
// path (grid_astar.hpp) around every static box, from the last sample before the run that the
// search can start from (farther than its inflation from every box; or the plan's start) to the
// first such sample after it; each sample P of the run gets R, where the A* path crosses the
// plane through P across the plan's local direction, v = (R - P) / |R - P|, and p, where the ray
// from P along v leaves the grown box; its clearance to that box is then (x - p).v. A run that
// reaches the plan's end, or that A* cannot bridge, gets no pair (the Euclidean term still acts
// and the final check decides).
//
// Bodies that move have no map to search: the way round such a body is the side the path already
// passes it on. For each moving body the plan comes too close to, at the sample where it comes
// closest, v is the part of (point - body centre) across the relative motion of the two
// (sideways in the horizontal plane when the path meets the centre head-on). Every sample at which
// the plan is within the wanted clearance of that body is then measured along v
// (ClearanceTarget::push), and stays so on later restarts. Static boxes get the same sideways
// directions when no A* is asked for (EgoOptions::static_rebound). Where the world's bounds leave
// no room on that side (a dodge under an obstacle flying low, into the floor), the direction loses
// its component towards the bound, or becomes the horizontal way round: pushed into the floor by
// the body and out of it by the wall, the plan would otherwise be stuck between the two.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "grid_astar.hpp"
#include "spline_cost.hpp"

namespace foresight::ego {

/// The static boxes that get A* pairs: their indices among the bodies, the boxes as given, and
/// the search (whose inflation should be the agent's radius plus sqrt(3)/2 cell, grid_astar.hpp).
struct AstarRebound {
  std::vector<std::size_t> bodies;
  std::vector<AxisAlignedBox> boxes;  ///< boxes[k] is body bodies[k]
  GridSearchSettings search;
};

class Rebound {
 public:
  /// body_count: the number of bodies at every sample of the cost (Surroundings::size()); the
  /// bodies in `astar` get A* pairs, every other body a sideways direction.
  /// `room`: where the agent's centre may go (centre_region() of the world's bounds), if bounded.
  explicit Rebound(std::size_t body_count, AstarRebound astar = {},
                   std::optional<Eigen::AlignedBox3d> room = std::nullopt);

  /// Chooses a direction for each moving body q comes within the wanted clearance of and that has
  /// none yet, sets it on every sample within the wanted clearance of a body with a direction, and
  /// adds A* pairs for the runs of samples inside a static box. Returns how many directions and
  /// pairs it added.
  int update(const ControlPoints& q, SplineCost& cost);

 private:
  int add_sideways_directions(const ControlPoints& q, SplineCost& cost);
  int add_astar_pairs(const ControlPoints& q, SplineCost& cost) const;
  /// Pairs for the samples [first, last] of one run inside static boxes (inside[s]: which box),
  /// from an A* detour from `from` to `to`.
  int pair_run(const std::vector<Vec3>& positions, const Vec3& from, const Vec3& to,
               std::size_t first, std::size_t last, const std::vector<int>& inside,
               SplineCost& cost) const;

  std::vector<Vec3> directions_;
  std::vector<bool> by_astar_;  // per body: gets A* pairs instead of a direction
  AstarRebound astar_;
  std::optional<Eigen::AlignedBox3d> room_;
};

/// `direction` (unit), kept where the point `reach` metres along it from `point` is inside
/// `room`; else without its components that leave the room, renormalised; else `fallback`.
Vec3 with_room(const Vec3& direction, const Vec3& point, double reach,
               const Eigen::AlignedBox3d& room, const Vec3& fallback);

/// A unit vector across `relative_motion` in the direction of `offset` (the offset's part
/// perpendicular to the motion); when the offset has no such part, the horizontal perpendicular
/// to the motion (z x motion), or x x motion for a vertical motion.
Vec3 sideways(const Vec3& offset, const Vec3& relative_motion);

/// Where the polyline crosses the plane through `point` with normal `normal`, the crossing nearest
/// the point; nullopt when it does not cross.
std::optional<Vec3> plane_crossing(const std::vector<Vec3>& polyline, const Vec3& point,
                                   const Vec3& normal);

/// Where the ray from `inside` (a point in the box) along the unit `direction` leaves the box.
Vec3 ray_exit(const AxisAlignedBox& box, const Vec3& inside, const Vec3& direction);

}  // namespace foresight::ego
