// Surroundings: every body one replan must keep away from, as rounded boxes at any time t.
//
// Obstacles come as forecasts (mean and covariance over time): their box grows by the forecast's
// uncertainty at t, so a POF forecast widens the clearance as its covariance grows, and a
// hold_last forecast keeps the obstacle where it was seen. Other agents come as their latest
// shared trajectories, committed or not (EGO-Swarm avoids every trajectory it has received),
// spheres of their radius. Static boxes stay where they are. Each kind carries its own wanted
// clearance: dist0 for obstacles and boxes, swarm_clearance for agents.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clearance.hpp"
#include "ego_options.hpp"
#include "foresight/planner.hpp"

namespace foresight::ego {

class Surroundings {
 public:
  /// own_radius: the planning agent's sphere, added to every body's radius.
  Surroundings(double own_radius, UncertaintyInflation inflation)
      : own_radius_(own_radius), inflation_(inflation) {}

  void add_forecasts(const std::vector<Forecast>& forecasts, double clearance);
  void add_agents(const std::vector<SharedTrajectory>& agents, double clearance);
  void add_boxes(const std::vector<AxisAlignedBox>& boxes, double clearance);

  std::size_t size() const { return bodies_.size(); }

  /// The indices (among all bodies) of the static boxes, in the order they were added.
  std::vector<std::size_t> static_bodies() const;

  /// Appends the bodies at time t to `out`, in the order they were added.
  void append_at(double t, std::vector<ClearanceTarget>& out) const;

  /// "obstacle 3", "agent 2" or "static box 0".
  std::string describe(std::size_t body) const;

 private:
  struct Body {
    const Forecast* forecast = nullptr;
    const SharedTrajectory* agent = nullptr;
    const AxisAlignedBox* box = nullptr;
    std::size_t index = 0;  ///< the box's index, for describe()
    double clearance = 0.0;
  };

  ClearanceTarget at(const Body& body, double t) const;

  double own_radius_;
  UncertaintyInflation inflation_;
  std::vector<Body> bodies_;  // points into the containers passed in: they outlive this object
};

/// The first sample, every `step` seconds from the trajectory's start to its end (both included),
/// at which the agent's sphere touches a body grown by nothing but its uncertainty (the wanted
/// clearances are what the optimisation aims for, not what safety needs); nullopt when none does.
std::optional<std::string> first_collision(const Trajectory& trajectory,
                                           const Surroundings& surroundings, double step);

}  // namespace foresight::ego
