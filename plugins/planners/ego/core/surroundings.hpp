// Surroundings: every body one replan must keep away from, as rounded boxes at any time t.
//
// Obstacles come as forecasts (mean and covariance over time): their box grows by the forecast's
// uncertainty at t, so a POF forecast widens the clearance as its covariance grows, and a
// hold_last forecast keeps the obstacle where it was seen. Other agents come as their latest
// shared trajectories, committed or not (EGO-Swarm avoids every trajectory it has received),
// spheres of their radius. Static boxes stay where they are. The world's bounds (the floor, the
// arena's sides) are walls: a box behind each bounded side, deep and wide enough to hold every
// position past it. Each kind carries its own wanted clearance: dist0 for obstacles, boxes and
// walls, swarm_clearance for agents.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clearance.hpp"
#include "ego_options.hpp"
#include "foresight/planner.hpp"
#include "foresight/world_bounds.hpp"

namespace foresight::ego {

class Surroundings {
 public:
  /// own_radius: the planning agent's sphere, added to every body's radius.
  Surroundings(double own_radius, UncertaintyInflation inflation)
      : own_radius_(own_radius), inflation_(inflation) {}
  // Bodies point at the walls this object holds: a copy would point at the original's.
  Surroundings(const Surroundings&) = delete;
  Surroundings& operator=(const Surroundings&) = delete;

  void add_forecasts(const std::vector<Forecast>& forecasts, double clearance);
  void add_agents(const std::vector<SharedTrajectory>& agents, double clearance);
  void add_boxes(const std::vector<AxisAlignedBox>& boxes, double clearance);
  /// A wall behind each bounded side of `bounds`; called at most once.
  void add_bounds(const WorldBounds& bounds, double clearance);

  std::size_t size() const { return bodies_.size(); }

  /// The indices (among all bodies) of the static boxes and walls, in the order they were added.
  std::vector<std::size_t> static_bodies() const;
  /// Those bodies' boxes, in the same order.
  std::vector<AxisAlignedBox> static_boxes() const;

  /// Appends the bodies at time t to `out`, in the order they were added.
  void append_at(double t, std::vector<ClearanceTarget>& out) const;

  /// "obstacle 3", "agent 2", "static box 0" or "the world's bound z min".
  std::string describe(std::size_t body) const;

 private:
  struct Body {
    const Forecast* forecast = nullptr;
    const SharedTrajectory* agent = nullptr;
    const AxisAlignedBox* box = nullptr;
    std::size_t index = 0;  ///< the box's index, for describe()
    double clearance = 0.0;
    bool wall = false;  ///< `box` is one of walls_, `index` its side (axis * 2 + (max ? 1 : 0))
  };

  ClearanceTarget at(const Body& body, double t) const;

  double own_radius_;
  UncertaintyInflation inflation_;
  std::vector<Body> bodies_;  // points into the containers passed in: they outlive this object
  std::vector<AxisAlignedBox> walls_;  // room for all six sides up front: bodies point into it
};

/// The first sample, every `step` seconds from the trajectory's start to its end (both included),
/// at which the agent's sphere touches a body grown by nothing but its uncertainty (the wanted
/// clearances are what the optimisation aims for, not what safety needs); nullopt when none does.
std::optional<std::string> first_collision(const Trajectory& trajectory,
                                           const Surroundings& surroundings, double step);

}  // namespace foresight::ego
