// Planning problems in a few lines, for planner tests: an agent at rest or in flight, obstacles
// with constant-velocity forecasts, and other agents' committed trajectories, built as the host
// builds them (a committed trajectory that ends at rest, forecasts on a uniform grid).
//
//   PlanningProblem p = testing::problem_from_rest({0, 0, 1}, {10, 0, 1});
//   p.obstacles.push_back(testing::moving_obstacle(1, {5, -5, 1}, {0, 2, 0}, p.now));
//   p.others.push_back(testing::other_agent(1, {10, 0, 1}, {0, 0, 1}, p.now));
//   PlanResult result = planner.plan(p, Deadline::never());
#pragma once

#include <cmath>
#include <stdexcept>

#include "foresight/minimum_jerk.hpp"
#include "foresight/planner.hpp"

namespace foresight::testing {

/// The problem the host poses at `now` to an agent that has been flying `committed`: its state
/// there, the committed trajectory from `now` on, and earliest_start = now + latency.
inline PlanningProblem problem_on(const Trajectory& committed, const Vec3& goal, double now,
                                  double latency = 0.1, double radius = 0.2, AgentIndex agent = 0) {
  PlanningProblem problem;
  problem.agent = agent;
  problem.now = now;
  problem.earliest_start = now + latency;
  const TrajectoryPoint point = committed.at(now);
  problem.state.agent = agent;
  problem.state.time = now;
  problem.state.position = point.position;
  problem.state.velocity = point.velocity;
  problem.state.acceleration = point.acceleration;
  problem.state.yaw = point.yaw;
  problem.committed = committed.without_past(now);
  problem.goal = goal;
  problem.radius = radius;
  return problem;
}

/// An agent at rest at `start` (its committed trajectory a hold there since t = 0), asked at `now`
/// to fly to `goal`.
inline PlanningProblem problem_from_rest(const Vec3& start, const Vec3& goal, double now = 0.0,
                                         double latency = 0.1, double radius = 0.2) {
  return problem_on(Trajectory::hold(0.0, start), goal, now, latency, radius);
}

/// The forecast of a box obstacle (half-size `half_extent`) at `position` at `time` moving at
/// `velocity`, on a 0.1 s grid over `horizon`, with a position standard deviation that grows
/// linearly from 0 by `sigma_rate` per second of look-ahead (0: exactly known).
inline Forecast moving_obstacle(ObstacleId id, const Vec3& position, const Vec3& velocity,
                                double time, double horizon = 10.0,
                                const Vec3& half_extent = Vec3::Constant(0.3),
                                double sigma_rate = 0.0) {
  Forecast forecast;
  forecast.obstacle = id;
  forecast.start_time = time;
  forecast.step = 0.1;
  forecast.half_extent = half_extent;
  const auto points = static_cast<std::size_t>(std::ceil(horizon / forecast.step - 1e-9)) + 1;
  for (std::size_t k = 0; k < points; ++k) {
    const double ahead = static_cast<double>(k) * forecast.step;
    const double sigma = sigma_rate * ahead;
    forecast.means.push_back(position + ahead * velocity);
    forecast.covariances.push_back(sigma * sigma * Mat3::Identity());
  }
  return forecast;
}

/// Another agent's committed trajectory as received: at rest at `from` until `start_time`, then
/// the shortest minimum-jerk flight to rest at `to` within 2 m/s and 2 m/s^2.
inline SharedTrajectory other_agent(AgentIndex agent, const Vec3& from, const Vec3& to,
                                    double start_time, double radius = 0.2) {
  KinematicLimits limits;
  limits.max_speed = 2.0;
  limits.max_acceleration = 2.0;
  TrajectoryPoint rest;
  rest.time = start_time;
  rest.position = from;
  const std::optional<Trajectory> flight = flight_to_rest(rest, to, limits);
  if (!flight) throw std::logic_error("other_agent: no flight from rest (cannot happen)");
  SharedTrajectory shared;
  shared.agent = agent;
  shared.radius = radius;
  shared.trajectory =
      Trajectory::hold(std::min(0.0, start_time), from).spliced(start_time, *flight);
  shared.committed = true;
  shared.sent_time = start_time;
  shared.received_time = start_time;
  return shared;
}

/// Another agent hovering at `position` for good (committed), e.g. on a candidate's path.
inline SharedTrajectory hovering_agent(AgentIndex agent, const Vec3& position, double time,
                                       double radius = 0.2) {
  SharedTrajectory shared;
  shared.agent = agent;
  shared.radius = radius;
  shared.trajectory = Trajectory::hold(time, position);
  shared.committed = true;
  shared.sent_time = time;
  shared.received_time = time;
  return shared;
}

}  // namespace foresight::testing
