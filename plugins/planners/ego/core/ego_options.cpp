#include "ego_options.hpp"

#include <string>

#include "foresight/errors.hpp"

namespace foresight::ego {

ParamSchema ego_parameters() {
  const EgoOptions d;
  ParamSchema schema;
  schema.add(ParamSpec::real("max_vel", d.max_vel, "velocity limit on each axis")
                 .greater_than(0.0)
                 .in("m/s"));
  schema.add(ParamSpec::real("max_acc", d.max_acc, "acceleration limit on each axis")
                 .greater_than(0.0)
                 .in("m/s^2"));
  schema.add(
      ParamSpec::real(
          "feasibility_tolerance", d.feasibility_tolerance,
          "a limit counts as broken above limit * (1 + this); the duration is then stretched")
          .at_least(0.0)
          .at_most(1.0));
  schema.add(
      ParamSpec::real("planning_horizon", d.planning_horizon,
                      "the local target is on the way to the goal, at most this far from the start")
          .greater_than(0.0)
          .in("m"));
  schema.add(ParamSpec::real("control_points_distance", d.control_points_distance,
                             "spacing of the control points over the horizon: one B-spline segment "
                             "per this much distance")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(ParamSpec::real("lambda_smooth", d.weights.smoothness,
                             "weight of the jerk of the control points")
                 .greater_than(0.0));
  schema.add(ParamSpec::real("lambda_collision", d.weights.collision,
                             "weight of the clearance to obstacles, boxes and agents (doubled on "
                             "each collision restart)")
                 .greater_than(0.0));
  schema.add(ParamSpec::real("lambda_feasibility", d.weights.feasibility,
                             "weight of the velocity and acceleration excess")
                 .greater_than(0.0));
  schema.add(
      ParamSpec::real(
          "lambda_terminal", d.weights.terminal,
          "weight of the distance of the end to the local target (EGO-Swarm uses lambda_collision)")
          .greater_than(0.0));
  schema.add(ParamSpec::real("dist0", d.obstacle_clearance,
                             "clearance kept to obstacles and static boxes, beyond both bodies")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(ParamSpec::real("swarm_clearance", d.swarm_clearance,
                             "clearance kept to other agents, beyond both bodies")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(
      ParamSpec::integer("samples_per_segment", d.samples_per_segment,
                         "clearance samples on each segment, at their times on the forecasts")
          .at_least(1)
          .at_most(20));
  schema.add(ParamSpec::text("uncertainty_inflation", "axes",
                             "how a forecast's covariance P grows the obstacle: axes = sqrt(P_ii) "
                             "on axis i (the box around the 1-sigma ellipsoid); ball = "
                             "sqrt(lambda_max(P)) on every axis (the paper's rule)")
                 .one_of({"axes", "ball"}));
  schema.add(ParamSpec::integer("max_iterations", d.max_iterations, "L-BFGS iterations per solve")
                 .at_least(1)
                 .at_most(10000));
  schema.add(ParamSpec::integer("lbfgs_memory", d.lbfgs_memory, "L-BFGS memory (correction pairs)")
                 .at_least(1)
                 .at_most(100));
  schema.add(ParamSpec::real("gradient_tolerance", d.gradient_tolerance,
                             "a solve stops at |gradient| <= this * max(1, |x|)")
                 .greater_than(0.0));
  schema.add(ParamSpec::integer("max_collision_restarts", d.max_collision_restarts,
                                "re-solves with lambda_collision doubled while the result collides")
                 .at_least(0)
                 .at_most(10));
  schema.add(ParamSpec::integer("max_reallocations", d.max_reallocations,
                                "re-solves with the duration stretched while a limit is broken")
                 .at_least(0)
                 .at_most(10));
  schema.add(ParamSpec::real("check_step", d.check_step,
                             "time between samples of the final collision check")
                 .greater_than(0.0)
                 .at_most(0.1)
                 .in("s"));
  schema.add(ParamSpec::text(
                 "static_rebound", "astar",
                 "how static boxes get their push directions: astar = EGO's A* around each "
                 "colliding run; sideways = as moving bodies, the side the path already passes on")
                 .one_of({"astar", "sideways"}));
  schema.add(ParamSpec::real("astar_resolution", d.astar_resolution,
                             "cell size of the A* grid around colliding runs")
                 .greater_than(0.0)
                 .at_most(1.0)
                 .in("m"));
  schema.add(ParamSpec::real("astar_margin", d.astar_margin,
                             "the A* grid reaches this far beyond a colliding run's two ends: the "
                             "widest detour it can find")
                 .greater_than(0.0)
                 .at_most(10.0)
                 .in("m"));
  return schema;
}

EgoOptions ego_options(const Params& params) {
  EgoOptions o;
  o.max_vel = params.real("max_vel");
  o.max_acc = params.real("max_acc");
  o.feasibility_tolerance = params.real("feasibility_tolerance");
  o.planning_horizon = params.real("planning_horizon");
  o.control_points_distance = params.real("control_points_distance");
  o.weights.smoothness = params.real("lambda_smooth");
  o.weights.collision = params.real("lambda_collision");
  o.weights.feasibility = params.real("lambda_feasibility");
  o.weights.terminal = params.real("lambda_terminal");
  o.obstacle_clearance = params.real("dist0");
  o.swarm_clearance = params.real("swarm_clearance");
  o.samples_per_segment = static_cast<int>(params.integer("samples_per_segment"));
  o.uncertainty_inflation = params.text("uncertainty_inflation") == "ball"
                                ? UncertaintyInflation::ball
                                : UncertaintyInflation::axes;
  o.max_iterations = static_cast<int>(params.integer("max_iterations"));
  o.lbfgs_memory = static_cast<int>(params.integer("lbfgs_memory"));
  o.gradient_tolerance = params.real("gradient_tolerance");
  o.max_collision_restarts = static_cast<int>(params.integer("max_collision_restarts"));
  o.max_reallocations = static_cast<int>(params.integer("max_reallocations"));
  o.check_step = params.real("check_step");
  o.static_rebound =
      params.text("static_rebound") == "sideways" ? StaticRebound::sideways : StaticRebound::astar;
  o.astar_resolution = params.real("astar_resolution");
  o.astar_margin = params.real("astar_margin");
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
