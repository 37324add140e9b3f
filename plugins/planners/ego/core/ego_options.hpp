// EgoOptions: every setting of an EGO-style replan, with EGO-Swarm's own defaults
// (advanced_param.xml and run_in_sim.launch of ego-planner-swarm), declared once as the plugin's
// parameters (ego_parameters() binds each key to its member here; the initialisers are the
// defaults).
//
// The paper's simulation values (v 10 m/s, a 20 m/s^2) belong in the pipeline configs, not here:
// the defaults are EGO's. Limits are per axis, as in EGO's feasibility check (a diagonal speed may
// reach sqrt(3) max_vel; MADER's limits follow the same convention).
#pragma once

#include "foresight/param_binding.hpp"

namespace foresight::ego {

/// How a forecast's position covariance P grows an obstacle's box (see foresight/forecast.hpp).
enum class UncertaintyInflation {
  axes,  ///< by sqrt(P_ii) on axis i: the box around the 1-sigma ellipsoid
  ball,  ///< by sqrt(lambda_max(P)) on every axis: the POF+MADER paper's rule
};

/// How static boxes get their {p, v} pairs (rebound.hpp).
enum class StaticRebound {
  astar,     ///< EGO's: A* around each colliding run of samples
  sideways,  ///< as moving bodies: the side the path already passes the box on
};

/// The keys are lambda_smooth, lambda_collision, lambda_feasibility, lambda_terminal.
struct CostWeights {
  double smoothness = 1.0;   ///< EGO's lambda_smooth (lambda1)
  double collision = 0.5;    ///< EGO's lambda_collision (lambda2): obstacles and agents
  double feasibility = 0.1;  ///< EGO's lambda_feasibility (lambda3)
  double terminal = 0.5;     ///< EGO-Swarm reuses lambda2 for the pull to the local target
};

/// The parameters (each member's comment names its key where the two differ).
struct EgoOptions {
  double max_vel = 2.0;                  ///< m/s per axis
  double max_acc = 3.0;                  ///< m/s^2 per axis
  double feasibility_tolerance = 0.05;   ///< a limit is broken above limit * (1 + this)
  double planning_horizon = 7.5;         ///< m: the local target is at most this far
  double control_points_distance = 0.4;  ///< m: sets the number of segments over the horizon
  CostWeights weights;
  double obstacle_clearance = 0.5;  ///< dist0 (m): EGO's gap kept to obstacles and boxes
  double swarm_clearance = 0.5;     ///< m: gap kept to other agents
  /// m: gap kept to the world's bounds. Smaller than dist0: a floor or wall is where it is (no
  /// forecast error), and an agent flying 1 m above the floor would otherwise be pushed up from
  /// the start of every plan.
  double bounds_clearance = 0.1;
  int samples_per_segment = 3;  ///< clearance samples on each B-spline segment
  UncertaintyInflation uncertainty_inflation = UncertaintyInflation::axes;
  int max_iterations = 200;  ///< L-BFGS iterations per solve
  int lbfgs_memory = 16;
  double gradient_tolerance = 0.01;  ///< stop at |g| <= this * max(1, |x|) (EGO's rule)
  int max_collision_restarts = 3;    ///< re-solves with the collision weight doubled
  int max_reallocations = 3;         ///< re-solves with the duration stretched
  double check_step = 0.01;          ///< s between samples of the final collision check
  StaticRebound static_rebound = StaticRebound::astar;
  /// failed_replan evade (the default): after a failed replan, fly an evasion (evasion/evasion.hpp)
  /// instead of a committed trajectory that touches the newest forecasts (their uncertainty capped
  /// at evasion_uncertainty_cap); keep_committed: always keep it. On the swarm bench 31 of 40
  /// swarms arrive whole with it against 17 (every agent that hit an obstacle had failed every
  /// replan of the second before and flown its stale plan into it); POF+EGO random motions 88.6%
  /// -> 92.8%, Table 1 80.6% -> 86.2%.
  bool evade = true;
  /// m: the evasion is scored against the newest forecasts with each sqrt(lambda_max(P)) capped at
  /// this (planners::capped_uncertainty), as mader scores its own at uncertainty_cap: the far
  /// look-aheads' uncertainty, never capped in ego's plans, would otherwise fill the room to evade
  /// in.
  double evasion_uncertainty_cap = 0.3;
  double astar_resolution = 0.1;  ///< m: A* cell size (EGO's step)
  double astar_margin = 1.5;      ///< m: the A* grid reaches this far beyond a run's two ends
};

ParamBinding<EgoOptions> ego_parameters();

/// Reads validated params; throws ConfigurationError for combinations the schema cannot express.
EgoOptions ego_options(const Params& params);

}  // namespace foresight::ego
