#include "ego_options.hpp"

#include <string>

#include "foresight/errors.hpp"

namespace foresight::ego {

// Ranges bound the work of one replan: at most 60 segments per horizon (checked in
// ego_options()) with at most 20 clearance samples each, at most 10000 L-BFGS iterations per
// solve and 11 x 11 solves (restarts and reallocations); a plan of at most planning_horizon at no
// less than 0.1 m/s is checked at no finer than 1 ms; the A* grid's cells are at least 1 cm (a
// grid beyond grid_astar's cell limit is refused, not searched).
ParamBinding<EgoOptions> ego_parameters() {
  ParamBinding<EgoOptions> p;
  p.add("max_vel", &EgoOptions::max_vel, "velocity limit on each axis")
      .at_least(0.1)
      .at_most(100.0)
      .in("m/s");
  p.add("max_acc", &EgoOptions::max_acc, "acceleration limit on each axis")
      .at_least(0.1)
      .at_most(1000.0)
      .in("m/s^2");
  p.add("feasibility_tolerance", &EgoOptions::feasibility_tolerance,
        "a limit counts as broken above limit * (1 + this); the duration is then stretched")
      .at_least(0.0)
      .at_most(1.0);
  p.add("planning_horizon", &EgoOptions::planning_horizon,
        "the local target is on the way to the goal, at most this far from the start")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("control_points_distance", &EgoOptions::control_points_distance,
        "spacing of the control points over the horizon: one B-spline segment per this much "
        "distance")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("lambda_smooth", member(&EgoOptions::weights, &CostWeights::smoothness),
        "weight of the jerk of the control points")
      .greater_than(0.0)
      .at_most(1e6);
  p.add("lambda_collision", member(&EgoOptions::weights, &CostWeights::collision),
        "weight of the clearance to obstacles, boxes and agents (doubled on each collision "
        "restart)")
      .greater_than(0.0)
      .at_most(1e6);
  p.add("lambda_feasibility", member(&EgoOptions::weights, &CostWeights::feasibility),
        "weight of the velocity and acceleration excess")
      .greater_than(0.0)
      .at_most(1e6);
  p.add("lambda_terminal", member(&EgoOptions::weights, &CostWeights::terminal),
        "weight of the distance of the end to the local target (EGO-Swarm uses lambda_collision)")
      .greater_than(0.0)
      .at_most(1e6);
  p.add("dist0", &EgoOptions::obstacle_clearance,
        "clearance kept to obstacles and static boxes, beyond both bodies")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("swarm_clearance", &EgoOptions::swarm_clearance,
        "clearance kept to other agents, beyond both bodies")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("bounds_clearance", &EgoOptions::bounds_clearance,
        "clearance kept to the world's bounds (the floor, an arena's sides), beyond the sphere")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("samples_per_segment", &EgoOptions::samples_per_segment,
        "clearance samples on each segment, at their times on the forecasts")
      .at_least(1)
      .at_most(20);
  p.add("uncertainty_inflation", &EgoOptions::uncertainty_inflation,
        {{"axes", UncertaintyInflation::axes}, {"ball", UncertaintyInflation::ball}},
        "how a forecast's covariance P grows the obstacle: axes = sqrt(P_ii) on axis i (the box "
        "around the 1-sigma ellipsoid); ball = sqrt(lambda_max(P)) on every axis (the paper's "
        "rule)");
  p.add("max_iterations", &EgoOptions::max_iterations, "L-BFGS iterations per solve")
      .at_least(1)
      .at_most(10000);
  p.add("lbfgs_memory", &EgoOptions::lbfgs_memory, "L-BFGS memory (correction pairs)")
      .at_least(1)
      .at_most(100);
  p.add("gradient_tolerance", &EgoOptions::gradient_tolerance,
        "a solve stops at |gradient| <= this * max(1, |x|)")
      .greater_than(0.0)
      .at_most(1000.0);
  p.add("max_collision_restarts", &EgoOptions::max_collision_restarts,
        "re-solves with lambda_collision doubled while the result collides")
      .at_least(0)
      .at_most(10);
  p.add("max_reallocations", &EgoOptions::max_reallocations,
        "re-solves with the duration stretched while a limit is broken")
      .at_least(0)
      .at_most(10);
  p.add("check_step", &EgoOptions::check_step, "time between samples of the final collision check")
      .at_least(1e-3)
      .at_most(0.1)
      .in("s");
  p.add("static_rebound", &EgoOptions::static_rebound,
        {{"astar", StaticRebound::astar}, {"sideways", StaticRebound::sideways}},
        "how static boxes get their push directions: astar = EGO's A* around each colliding run; "
        "sideways = as moving bodies, the side the path already passes on");
  p.add("failed_replan", &EgoOptions::evade, {{"keep_committed", false}, {"evade", true}},
        "what a failed replan leaves the agent flying: keep_committed = the committed trajectory; "
        "evade (the default) = the committed trajectory while it keeps clear of the newest "
        "forecasts (at evasion_uncertainty_cap), else the "
        "flight to rest, among a brake and brakes towards points beside, above, below, behind and "
        "ahead of the stop, that keeps the most clearance from them");
  p.add("evasion_uncertainty_cap", &EgoOptions::evasion_uncertainty_cap,
        "with failed_replan evade: the evasion keeps clear of the newest forecasts with every "
        "sqrt(lambda_max(P)) capped at this")
      .at_least(1e-3)
      .at_most(100.0)
      .in("m");
  p.add("astar_resolution", &EgoOptions::astar_resolution,
        "cell size of the A* grid around colliding runs")
      .at_least(0.01)
      .at_most(1.0)
      .in("m");
  p.add("astar_margin", &EgoOptions::astar_margin,
        "the A* grid reaches this far beyond a colliding run's two ends: the widest detour it can "
        "find")
      .greater_than(0.0)
      .at_most(10.0)
      .in("m");
  return p;
}

EgoOptions ego_options(const Params& params) {
  const EgoOptions o = ego_parameters().read(params);
  // More segments per horizon than this make the problem larger without
  // changing what EGO plans (about 20 control points over its 7.5 m horizon).
  constexpr double kMaxSegmentsPerHorizon = 60.0;
  if (o.planning_horizon / o.control_points_distance > kMaxSegmentsPerHorizon)
    throw ConfigurationError("ego: planning_horizon / control_points_distance must be at most " +
                             std::to_string(static_cast<int>(kMaxSegmentsPerHorizon)) +
                             " segments, got " + std::to_string(o.planning_horizon) + " / " +
                             std::to_string(o.control_points_distance));
  return o;
}

}  // namespace foresight::ego
