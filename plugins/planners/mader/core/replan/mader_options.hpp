// MaderOptions: every setting of a MADER replan, with MADER's own defaults (mader.yaml of
// mit-acl/mader, single-agent profile), declared once as the plugin's parameters
// (mader_parameters() binds each key to its member here; the initialisers are the defaults).
//
// The paper's simulation values (v_max 10, a_max 20, j_max 30 m/s^n) belong in the pipeline
// configs, not here: the defaults are MADER's.
//
// Ranges bound the work of one replan (mader_options.cpp says why for each): the plan's duration
// (the limits, planning_radius and the time-allocation factors) and check_step bound the samples of
// the check after the optimiser to about 10^7; the search keeps at most kMaxSearchNodes nodes
// (samples_x * samples_y * samples_z children per expansion, max_expansions expansions).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "foresight/param_binding.hpp"
#include "optimization/optimizer.hpp"
#include "search/octopus_search.hpp"
#include "separation/interval_hulls.hpp"

namespace foresight::mader {

enum class OptimizerKind { fixed_planes, nlopt_joint };

/// The search's node pool grows by up to samples_x * samples_y * samples_z nodes (104 bytes each)
/// per expansion: their product with max_expansions may not exceed this (about 1 GB), four times
/// what MADER's defaults (5 x 5 x 5 samples, 20000 expansions) allow.
inline constexpr double kMaxSearchNodes = 1e7;

/// The parameters (each member's comment names its key where the two differ), then what
/// mader_options() derives from them.
struct MaderOptions {
  /// v_max, a_max, j_max
  KinematicLimits limits{Vec3(3.5, 3.5, 3.5), Vec3(20.0, 20.0, 9.6), Vec3(30.0, 30.0, 30.0)};
  int num_pol = 4;
  /// Collision intervals per segment (spline_problem.hpp): 1 is MADER's one plane per segment.
  int separation_pieces = 1;
  planners::Basis basis = planners::Basis::minvo;
  double planning_radius = 4.0;     ///< R_a: the plan stays in this sphere around its start A
  double terminal_weight = 1000.0;  ///< weight
  double factor_alpha = 1.5;        ///< A is this many expected latencies ahead of now
  /// time_budget realtime: MADER's budgets, on the wall clock (the search gets kappa, the
  /// optimiser mu of the time to A); work: only work limits (max_expansions, the optimisers'
  /// iteration and evaluation limits) and the host's deadline bound a replan, so results do not
  /// depend on the machine.
  bool realtime_budget = false;
  /// lower_bound_runtime, upper_bound_runtime (s): the replan budget is the time to A, clamped
  double min_budget = 0.05;
  double max_budget = 0.35;
  double kappa = 0.4;         ///< share of the budget for the search
  double mu = 0.4;            ///< share for the optimisation
  OctopusOptions search;      ///< samples_x, _y, _z, fraction_voxel_size, bias, alpha_shrink, ...
  double factor_alloc = 1.0;  ///< time allocation: factor on the time-optimal time
  double factor_alloc_close = 1.5;  ///< ... when the goal is closer than dist_factor_alloc_close
  double dist_factor_alloc_close = 2.0;
  double inflation = 0.0;  ///< m added to every hull (MADER's alpha + beta)
  UncertaintyInflation uncertainty_inflation = UncertaintyInflation::axes;  ///< interval_hulls.hpp
  double uncertainty_cap = 0.3;  ///< m: sqrt(lambda_max(P)) of the last retry after a failed replan
  double goal_radius = 0.15;     ///< m: a committed plan ending this close to the goal is kept
  /// failed_replan evade: after a failed replan (retries included), fly an evasion
  /// (evasion/evasion.hpp) instead of a committed trajectory that collides with the newest
  /// forecasts; keep_committed: MADER's rule, always keep it.
  bool evade = true;
  /// record_geometry: each candidate from the spline optimisation carries its hulls per collision
  /// interval and the separating planes that show it safe (PlanResult::geometry), for the run
  /// log and the viewer; it changes no plan.
  bool record_geometry = false;
  OptimizerKind optimizer = OptimizerKind::fixed_planes;
  /// nlopt_local, xtol_rel, ftol_rel, epsilon_tol_constraints, nlopt_max_evaluations
  NloptJointOptions nlopt;
  double check_step = 0.01;           ///< s between samples of the post-optimisation check
  std::optional<Vec3> workspace_min;  ///< m; none: unbounded (with workspace_max)
  std::optional<Vec3> workspace_max;

  // Derived by mader_options():
  /// The axis-aligned box the vehicle's sphere stays in; none: unbounded.
  std::optional<Eigen::AlignedBox3d> workspace;
};

ParamBinding<MaderOptions> mader_parameters();

/// Reads validated params; throws ConfigurationError for combinations the schema cannot express.
MaderOptions mader_options(const Params& params);

/// Checks the combinations of `options` that the schema cannot and derives `workspace`; throws
/// ConfigurationError naming the keys. mader_options() ends with it; rmader calls it too.
void complete_options(MaderOptions& options);

}  // namespace foresight::mader
