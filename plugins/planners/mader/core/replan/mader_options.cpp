#include "replan/mader_options.hpp"

#include <sstream>

#include "foresight/errors.hpp"

namespace foresight::mader {
namespace {

/// workspace_min and workspace_max: both or neither, min below max on every axis.
std::optional<Eigen::AlignedBox3d> workspace_from(const std::optional<Vec3>& low,
                                                  const std::optional<Vec3>& high) {
  if (!low && !high) return std::nullopt;
  if (!low || !high)
    throw ConfigurationError(
        "mader: workspace_min and workspace_max must be given together (3 values each); got only " +
        std::string(low ? "workspace_min" : "workspace_max"));
  const Eigen::AlignedBox3d box(*low, *high);
  for (int axis = 0; axis < 3; ++axis) {
    if (box.min()(axis) < box.max()(axis)) continue;
    std::ostringstream message;
    message << "mader: workspace_min must be below workspace_max on every axis (axis "
            << "xyz"[axis] << ": " << box.min()(axis) << " is not below " << box.max()(axis) << ")";
    throw ConfigurationError(message.str());
  }
  return box;
}

/// samples_x * samples_y * samples_z * max_expansions within kMaxSearchNodes.
void check_search_size(const OctopusOptions& search) {
  const double nodes = static_cast<double>(search.samples_x) * search.samples_y * search.samples_z *
                       static_cast<double>(search.max_expansions);
  if (nodes <= kMaxSearchNodes) return;
  std::ostringstream message;
  message << "mader: samples_x * samples_y * samples_z * max_expansions is " << nodes
          << ", the search nodes a replan may make; at most " << kMaxSearchNodes
          << " are allowed (about 1 GB): lower max_expansions or the samples";
  throw ConfigurationError(message.str());
}

}  // namespace

// A plan's duration is at most 10 (factor_alloc) times the time-optimal time over at most
// planning_radius, from a start within the limits (at least 0.1 m/s and 0.1 m/s^2 per axis: under
// about 2000 s), and check_step is at least 1 ms: the check after the optimiser takes at most a few
// 10^7 samples of a plan, however the limits are set.
ParamBinding<MaderOptions> mader_parameters() {
  ParamBinding<MaderOptions> p;
  p.add("v_max", member(&MaderOptions::limits, &KinematicLimits::v_max), "velocity limit per axis")
      .at_least(0.1)
      .at_most(100.0)
      .in("m/s");
  p.add("a_max", member(&MaderOptions::limits, &KinematicLimits::a_max),
        "acceleration limit per axis")
      .at_least(0.1)
      .at_most(1000.0)
      .in("m/s^2");
  p.add("j_max", member(&MaderOptions::limits, &KinematicLimits::j_max), "jerk limit per axis")
      .at_least(0.1)
      .at_most(1e4)
      .in("m/s^3");
  p.add("num_pol", &MaderOptions::num_pol, "B-spline segments per plan").at_least(3).at_most(20);
  p.add("separation_pieces", &MaderOptions::separation_pieces,
        "each segment is cut into this many equal time pieces, each with its own hulls and "
        "separating planes: 1 is MADER's one plane per obstacle and segment; more pieces let the "
        "plan pass where an obstacle will be later or was earlier within a segment")
      .at_least(1)
      .at_most(8);
  p.add("basis", &MaderOptions::basis,
        {{"MINVO", planners::Basis::minvo},
         {"BEZIER", planners::Basis::bezier},
         {"B_SPLINE", planners::Basis::b_spline}},
        "basis of the hulls of the own trajectory");
  p.add("planning_radius", &MaderOptions::planning_radius,
        "R_a: the planning sphere's radius around the start point A")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add("weight", &MaderOptions::terminal_weight,
        "weight of the distance of the plan's end to the sub-goal")
      .at_least(0.0)
      .at_most(1e8);
  p.add("factor_alpha", &MaderOptions::factor_alpha,
        "A is placed this many expected latencies ahead")
      .at_least(1.0)
      .at_most(10.0);
  p.add("time_budget", &MaderOptions::realtime_budget, {{"work", false}, {"realtime", true}},
        "work: a replan is bounded by max_expansions and the optimisers' iteration limits (and the "
        "host's deadline), so simulated runs give the same results on any machine and load; "
        "realtime: MADER's wall-clock budgets (kappa and mu of the time to A, clamped to the two "
        "runtime bounds), for flights");
  // An NLopt evaluation costs tens of microseconds: 10^5 of them are seconds per optimisation.
  p.add("nlopt_max_evaluations", member(&MaderOptions::nlopt, &NloptJointOptions::max_evaluations),
        "nlopt_joint: cost evaluations per optimisation, 0 = until the budget (needs time_budget: "
        "realtime)")
      .at_least(0)
      .at_most(100000);
  p.add("lower_bound_runtime", &MaderOptions::min_budget, "smallest replan budget")
      .greater_than(0.0)
      .at_most(10.0)
      .in("s");
  p.add("upper_bound_runtime", &MaderOptions::max_budget, "largest replan budget")
      .greater_than(0.0)
      .at_most(10.0)
      .in("s");
  p.add("kappa", &MaderOptions::kappa, "share of the budget for the initial-guess search")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("mu", &MaderOptions::mu, "share of the budget for the optimisation")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("samples_x", member(&MaderOptions::search, &OctopusOptions::samples_x),
        "search: velocity samples along x")
      .at_least(1)
      .at_most(50);
  p.add("samples_y", member(&MaderOptions::search, &OctopusOptions::samples_y),
        "search: velocity samples along y")
      .at_least(1)
      .at_most(50);
  p.add("samples_z", member(&MaderOptions::search, &OctopusOptions::samples_z),
        "search: velocity samples along z")
      .at_least(1)
      .at_most(50);
  p.add("fraction_voxel_size", member(&MaderOptions::search, &OctopusOptions::fraction_voxel_size),
        "search: voxel size as a fraction of the spacing of the sampled children of q_2 (MADER: "
        "of the step-length range)")
      .at_least(0.0)
      .at_most(1.0);
  p.add("bias", member(&MaderOptions::search, &OctopusOptions::bias),
        "search: weight of the distance to the goal in the priority")
      .at_least(0.0)
      .at_most(1e6);
  p.add("alpha_shrink", member(&MaderOptions::search, &OctopusOptions::alpha_shrink),
        "search: shrink of the sampled velocity window")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("max_expansions", member(&MaderOptions::search, &OctopusOptions::max_expansions),
        "search: node expansions per replan (a budget that is the same on every machine); with "
        "the samples per axis, at most 10^7 nodes")
      .at_least(1)
      .at_most(1e6);
  p.add("factor_alloc", &MaderOptions::factor_alloc,
        "time allocation: factor on the time-optimal time")
      .at_least(1.0)
      .at_most(10.0);
  p.add("factor_alloc_close", &MaderOptions::factor_alloc_close,
        "time allocation factor near the goal")
      .at_least(1.0)
      .at_most(10.0);
  p.add("dist_factor_alloc_close", &MaderOptions::dist_factor_alloc_close,
        "distance to the goal under which factor_alloc_close applies")
      .at_least(0.0)
      .at_most(1000.0)
      .in("m");
  p.add("inflation", &MaderOptions::inflation,
        "added to every obstacle and agent hull (MADER's alpha + beta)")
      .at_least(0.0)
      .at_most(100.0)
      .in("m");
  p.add("uncertainty_inflation", &MaderOptions::uncertainty_inflation,
        {{"axes", UncertaintyInflation::axes}, {"ball", UncertaintyInflation::ball}},
        "how a forecast's covariance P inflates the obstacle: axes = sqrt(P_ii) on axis i (the box "
        "around the 1-sigma ellipsoid); ball = sqrt(lambda_max(P)) on every axis (the paper's "
        "rule)");
  // Each retry halves the uncertainty down to the cap: from 1 km to 1 mm is 20 retries.
  p.add("uncertainty_cap", &MaderOptions::uncertainty_cap,
        "a failed replan is retried with every forecast's sqrt(lambda_max(P)) halved, and halved "
        "again, down to this")
      .at_least(1e-3)
      .at_most(100.0)
      .in("m");
  p.add("failed_replan", &MaderOptions::evade, {{"keep_committed", false}, {"evade", true}},
        "what a replan that failed (its uncertainty retries too) leaves the agent flying: "
        "keep_committed = the committed trajectory (MADER's rule); evade = the committed "
        "trajectory while it keeps clear of the newest forecasts (at uncertainty_cap), else the "
        "flight to rest, among a brake and brakes towards points beside, above, below, behind and "
        "ahead of the stop, that keeps the most clearance from them");
  p.add("record_geometry", &MaderOptions::record_geometry,
        "each candidate from the optimisation carries the own hulls of its collision intervals "
        "and the separating planes that keep them from the obstacles', agents' and static boxes' "
        "hulls, for the run log (hull and plane rows) and the viewer; changes no plan");
  p.add("goal_radius", &MaderOptions::goal_radius,
        "a committed plan ending this close to the goal is kept")
      .greater_than(0.0)
      .at_most(100.0)
      .in("m");
  p.add(
      "optimizer", &MaderOptions::optimizer,
      {{"fixed_planes", OptimizerKind::fixed_planes}, {"nlopt_joint", OptimizerKind::nlopt_joint}},
      "fixed_planes: planes from the search, convex problem; nlopt_joint: MADER's NLopt joint "
      "optimisation");
  p.add("nlopt_local", member(&MaderOptions::nlopt, &NloptJointOptions::local_algorithm),
        "nlopt_joint: the local algorithm inside AUGLAG");
  p.add("xtol_rel", member(&MaderOptions::nlopt, &NloptJointOptions::xtol_rel),
        "nlopt_joint: relative tolerance on the variables")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("ftol_rel", member(&MaderOptions::nlopt, &NloptJointOptions::ftol_rel),
        "nlopt_joint: relative tolerance on the cost")
      .greater_than(0.0)
      .at_most(1.0);
  p.add("epsilon_tol_constraints",
        member(&MaderOptions::nlopt, &NloptJointOptions::constraint_tolerance),
        "nlopt_joint: constraint tolerance")
      .greater_than(0.0)
      .at_most(0.02);
  p.add("workspace_min", &MaderOptions::workspace_min,
        "the lower corner of the box the vehicle's sphere stays in (empty: unbounded; with "
        "workspace_max)")
      .at_least(-1e5)
      .at_most(1e5)
      .in("m");
  p.add("workspace_max", &MaderOptions::workspace_max,
        "the upper corner of that box (empty: unbounded; with workspace_min)")
      .at_least(-1e5)
      .at_most(1e5)
      .in("m");
  p.add("check_step", &MaderOptions::check_step,
        "time between samples of the post-optimisation safety check")
      .at_least(1e-3)
      .at_most(0.1)
      .in("s");
  return p;
}

MaderOptions mader_options(const Params& params) {
  MaderOptions o = mader_parameters().read(params);
  complete_options(o);
  return o;
}

void complete_options(MaderOptions& o) {
  o.workspace = workspace_from(o.workspace_min, o.workspace_max);
  if (o.min_budget > o.max_budget)
    throw ConfigurationError("mader: lower_bound_runtime (" + std::to_string(o.min_budget) +
                             " s) must not exceed upper_bound_runtime (" +
                             std::to_string(o.max_budget) + " s)");
  if (o.optimizer == OptimizerKind::nlopt_joint && !o.realtime_budget &&
      o.nlopt.max_evaluations == 0)
    throw ConfigurationError(
        "mader: optimizer nlopt_joint is anytime: with time_budget: work it needs "
        "nlopt_max_evaluations > 0 (e.g. 3000), "
        "or use time_budget: realtime");
  if (o.kappa + o.mu > 1.0)
    throw ConfigurationError(
        "mader: kappa + mu must not exceed 1 (they share the replan budget), got " +
        std::to_string(o.kappa + o.mu));
  check_search_size(o.search);
}

}  // namespace foresight::mader
