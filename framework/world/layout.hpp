// The simulation layout of the paper's section V-C: the agent flies from start to goal (90 m apart
// in the paper), and `count` obstacles are placed, from the seed, so that each crosses the agent's
// route at the moment the agent gets there.
//
// Encounter points are stratified along the route between first_fraction and last_fraction; the
// moment the agent reaches one is estimated from a nominal speed profile (from rest, accelerating
// at nominal_acceleration up to nominal_speed, then cruising). Each obstacle is then phased so that
// it is at that point, plus a random offset of at most `jitter` metres and a lateral offset
// (drawn per obstacle, horizontal and square to the route), at that moment. Any motion can be
// placed: the paper's four by their phase and anchor, a path (expression or samples) by moving it
// so that its own time `path.path_time` falls on the encounter, turned so that its x axis points
// back along the route (towards the agent coming), and retimed to the layout's speed.
// docs/world.md gives the algorithm and the order of the random draws; the same seed gives the same
// layout on any standard library.
#pragma once

#include <cstdint>
#include <vector>

#include "world/obstacle_spec.hpp"

namespace foresight {

struct CrossingLayoutSpec {
  int count = 5;
  MotionKind motion = MotionKind::sinusoid;
  /// motion expression or samples: the path every obstacle flies (its file, or its formulas,
  /// parameters and definitions; path.path_time and path.speed_window), copied into each.
  ObstacleSpec path;
  double speed = 5.0;  ///< obstacle mean speed along its path (m/s)
  MotionShape shape;
  Draw lateral_offset = Draw::fixed(0.0);  ///< m, towards the route's left, drawn per obstacle
  Vec3 half_extent = Vec3::Constant(0.15);
  double first_fraction = 0.2;
  double last_fraction = 0.8;
  double jitter = 0.3;                  ///< m, maximum offset of the crossing point from the route
  double nominal_speed = 10.0;          ///< m/s, the agent's expected cruise speed
  double nominal_acceleration = 20.0;   ///< m/s^2
  double max_heading_deviation = 0.35;  ///< rad, straight line: reverse of the route +- this
  ObstacleId first_id = 1;
};

/// Seconds after departure at which an agent with the nominal profile has covered `distance`: from
/// rest it accelerates at `acceleration` up to `speed`, then cruises, so the time is
/// sqrt(2 d / a) while d <= v^2 / (2 a) and v / a + (d - v^2 / (2 a)) / v after. Throws
/// std::invalid_argument for a negative distance or a non-positive speed or acceleration.
double nominal_arrival_time(double distance, double speed, double acceleration);

/// Throws std::invalid_argument naming the field (count, first_fraction, motion, ...) when the
/// layout, start, goal or start_time cannot be used. `seed` seeds the placements (docs/world.md
/// gives the order of the draws), `offset_seed` the lateral offsets (one stream of its own, so
/// that a drawn offset changes no other draw; unused when the offset is fixed).
std::vector<ObstacleSpec> crossing_layout(const CrossingLayoutSpec& layout, const Vec3& start,
                                          const Vec3& goal, double start_time, std::uint64_t seed,
                                          std::uint64_t offset_seed = 0);

}  // namespace foresight
