// MaderOptions: every setting of a MADER replan, with MADER's own defaults (mader.yaml of
// mit-acl/mader, single-agent profile), declared once as the plugin's parameter schema.
//
// The paper's simulation values (v_max 10, a_max 20, j_max 30 m/s^n) belong in the pipeline
// configs, not here: the defaults are MADER's.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "foresight/params.hpp"
#include "optimization/optimizer.hpp"
#include "search/octopus_search.hpp"
#include "separation/interval_hulls.hpp"

namespace foresight::mader {

enum class OptimizerKind { fixed_planes, nlopt_joint };

struct MaderOptions {
  KinematicLimits limits{Vec3(3.5, 3.5, 3.5), Vec3(20.0, 20.0, 9.6), Vec3(30.0, 30.0, 30.0)};
  int num_pol = 4;
  /// Collision intervals per segment (spline_problem.hpp): 1 is MADER's one plane per segment.
  int separation_pieces = 1;
  planners::Basis basis = planners::Basis::minvo;
  double planning_radius = 4.0;  ///< R_a: the plan stays in this sphere around its start A
  double terminal_weight = 1000.0;
  double factor_alpha = 1.5;  ///< A is this many expected latencies ahead of now
  /// realtime: MADER's budgets, on the wall clock (the search gets kappa, the optimiser mu of the
  /// time to A); off: only work limits (max_expansions, the optimisers' iteration and evaluation
  /// limits) and the host's deadline bound a replan, so results do not depend on the machine.
  bool realtime_budget = false;
  double min_budget = 0.05;  ///< s: the replan budget is the time to A, clamped to these
  double max_budget = 0.35;
  double kappa = 0.4;  ///< share of the budget for the search
  double mu = 0.4;     ///< share for the optimisation
  OctopusOptions search;
  double factor_alloc = 1.0;        ///< time allocation: factor on the time-optimal time
  double factor_alloc_close = 1.5;  ///< ... when the goal is closer than dist_factor_alloc_close
  double dist_factor_alloc_close = 2.0;
  double inflation = 0.0;  ///< m added to every hull (MADER's alpha + beta)
  UncertaintyInflation uncertainty_inflation = UncertaintyInflation::axes;  ///< interval_hulls.hpp
  double uncertainty_cap = 0.3;  ///< m: sqrt(lambda_max(P)) of the last retry after a failed replan
  double goal_radius = 0.15;     ///< m: a committed plan ending this close to the goal is kept
  OptimizerKind optimizer = OptimizerKind::fixed_planes;
  NloptJointOptions nlopt;
  double check_step = 0.01;  ///< s between samples of the post-optimisation check
  /// The axis-aligned box the vehicle's sphere stays in (workspace_min, workspace_max); none:
  /// unbounded.
  std::optional<Eigen::AlignedBox3d> workspace;
};

ParamSchema mader_parameters();

/// Reads validated params; throws ConfigurationError for combinations the schema cannot express.
MaderOptions mader_options(const Params& params);

}  // namespace foresight::mader
