// The simulation layout of the paper's section V-C: the agent flies from start to goal (90 m apart
// in the paper), and `count` obstacles are placed, from the seed, so that each crosses the agent's
// route at the moment the agent gets there.
//
// Encounter points are stratified along the route between first_fraction and last_fraction; the
// moment the agent reaches one is estimated from a trapezoidal speed profile (nominal_speed,
// nominal_acceleration, from rest). Each obstacle is then phased so that it is at that point, plus
// a random offset of at most `jitter` metres, at that moment.
#pragma once

#include <cstdint>
#include <vector>

#include "world/obstacle_spec.hpp"

namespace foresight {

struct CrossingLayoutSpec {
  int count = 5;
  MotionKind motion = MotionKind::sinusoid;  ///< one of the paper's four
  double speed = 5.0;                        ///< obstacle mean speed along its path (m/s)
  MotionShape shape;
  Vec3 half_extent = Vec3::Constant(0.15);
  double first_fraction = 0.2;
  double last_fraction = 0.8;
  double jitter = 0.3;               ///< m, maximum offset of the crossing point from the route
  double nominal_speed = 10.0;       ///< m/s, the agent's expected cruise speed
  double nominal_acceleration = 20.0;  ///< m/s^2
  double max_heading_deviation = 0.35; ///< rad, straight line: heading is opposite the agent's +- this
  ObstacleId first_id = 1;
};

/// Seconds after departure at which an agent with the nominal profile has covered `distance`.
double nominal_arrival_time(double distance, double speed, double acceleration);

std::vector<ObstacleSpec> crossing_layout(const CrossingLayoutSpec& layout, const Vec3& start,
                                          const Vec3& goal, double start_time, std::uint64_t seed);

}  // namespace foresight
