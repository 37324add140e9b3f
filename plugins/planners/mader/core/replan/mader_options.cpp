#include "replan/mader_options.hpp"

#include <sstream>

#include "foresight/errors.hpp"

namespace foresight::mader {
namespace {

std::vector<double> as_list(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 as_vec3(const std::vector<double>& list) { return Vec3(list[0], list[1], list[2]); }

/// workspace_min and workspace_max: both or neither, min below max on every axis.
std::optional<Eigen::AlignedBox3d> workspace_from(const std::vector<double>& low,
                                                  const std::vector<double>& high) {
  if (low.empty() && high.empty()) return std::nullopt;
  if (low.empty() || high.empty())
    throw ConfigurationError(
        "mader: workspace_min and workspace_max must be given together (3 values each); got only " +
        std::string(low.empty() ? "workspace_max" : "workspace_min"));
  const Eigen::AlignedBox3d box(as_vec3(low), as_vec3(high));
  for (int axis = 0; axis < 3; ++axis) {
    if (box.min()(axis) < box.max()(axis)) continue;
    std::ostringstream message;
    message << "mader: workspace_min must be below workspace_max on every axis (axis "
            << "xyz"[axis] << ": " << box.min()(axis) << " is not below " << box.max()(axis) << ")";
    throw ConfigurationError(message.str());
  }
  return box;
}

}  // namespace

ParamSchema mader_parameters() {
  const MaderOptions d;
  ParamSchema schema;
  schema.add(ParamSpec::real_list("v_max", as_list(d.limits.v_max), "velocity limit per axis")
                 .sizes({3})
                 .greater_than(0.0)
                 .in("m/s"));
  schema.add(ParamSpec::real_list("a_max", as_list(d.limits.a_max), "acceleration limit per axis")
                 .sizes({3})
                 .greater_than(0.0)
                 .in("m/s^2"));
  schema.add(ParamSpec::real_list("j_max", as_list(d.limits.j_max), "jerk limit per axis")
                 .sizes({3})
                 .greater_than(0.0)
                 .in("m/s^3"));
  schema.add(ParamSpec::integer("num_pol", d.num_pol, "B-spline segments per plan")
                 .at_least(3)
                 .at_most(20));
  schema.add(
      ParamSpec::integer(
          "separation_pieces", d.separation_pieces,
          "each segment is cut into this many equal time pieces, each with its own hulls and "
          "separating planes: 1 is MADER's one plane per obstacle and segment; more pieces let the "
          "plan pass where an obstacle will be later or was earlier within a segment")
          .at_least(1)
          .at_most(8));
  schema.add(ParamSpec::text("basis", "MINVO", "basis of the hulls of the own trajectory")
                 .one_of({"MINVO", "BEZIER", "B_SPLINE"}));
  schema.add(ParamSpec::real("planning_radius", d.planning_radius,
                             "R_a: the planning sphere's radius around the start point A")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(ParamSpec::real("weight", d.terminal_weight,
                             "weight of the distance of the plan's end to the sub-goal")
                 .at_least(0.0));
  schema.add(ParamSpec::real("factor_alpha", d.factor_alpha,
                             "A is placed this many expected latencies ahead")
                 .at_least(1.0)
                 .at_most(10.0));
  schema.add(
      ParamSpec::text("time_budget", "work",
                      "work: a replan is bounded by max_expansions and the optimisers' iteration "
                      "limits (and the host's deadline), so simulated runs give the same results "
                      "on any machine and load; realtime: MADER's wall-clock budgets (kappa and mu "
                      "of the time to A, clamped to the two runtime bounds), for flights")
          .one_of({"work", "realtime"}));
  schema.add(ParamSpec::integer("nlopt_max_evaluations", d.nlopt.max_evaluations,
                                "nlopt_joint: cost evaluations per optimisation, 0 = until the "
                                "budget (needs time_budget: realtime)")
                 .at_least(0)
                 .at_most(100000000));
  schema.add(ParamSpec::real("lower_bound_runtime", d.min_budget, "smallest replan budget")
                 .greater_than(0.0)
                 .in("s"));
  schema.add(ParamSpec::real("upper_bound_runtime", d.max_budget, "largest replan budget")
                 .greater_than(0.0)
                 .in("s"));
  schema.add(ParamSpec::real("kappa", d.kappa, "share of the budget for the initial-guess search")
                 .greater_than(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::real("mu", d.mu, "share of the budget for the optimisation")
                 .greater_than(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::integer("samples_x", d.search.samples_x, "search: velocity samples along x")
                 .at_least(1)
                 .at_most(50));
  schema.add(ParamSpec::integer("samples_y", d.search.samples_y, "search: velocity samples along y")
                 .at_least(1)
                 .at_most(50));
  schema.add(ParamSpec::integer("samples_z", d.search.samples_z, "search: velocity samples along z")
                 .at_least(1)
                 .at_most(50));
  schema.add(ParamSpec::real("fraction_voxel_size", d.search.fraction_voxel_size,
                             "search: voxel size as a fraction of the spacing of the sampled "
                             "children of q_2 (MADER: of the step-length range)")
                 .at_least(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::real("bias", d.search.bias,
                             "search: weight of the distance to the goal in the priority")
                 .at_least(0.0));
  schema.add(ParamSpec::real("alpha_shrink", d.search.alpha_shrink,
                             "search: shrink of the sampled velocity window")
                 .greater_than(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::integer(
                 "max_expansions", static_cast<std::int64_t>(d.search.max_expansions),
                 "search: node expansions per replan (a budget that is the same on every machine)")
                 .at_least(1));
  schema.add(ParamSpec::real("factor_alloc", d.factor_alloc,
                             "time allocation: factor on the time-optimal time")
                 .at_least(1.0));
  schema.add(ParamSpec::real("factor_alloc_close", d.factor_alloc_close,
                             "time allocation factor near the goal")
                 .at_least(1.0));
  schema.add(ParamSpec::real("dist_factor_alloc_close", d.dist_factor_alloc_close,
                             "distance to the goal under which factor_alloc_close applies")
                 .at_least(0.0)
                 .in("m"));
  schema.add(ParamSpec::real("inflation", d.inflation,
                             "added to every obstacle and agent hull (MADER's alpha + beta)")
                 .at_least(0.0)
                 .in("m"));
  schema.add(ParamSpec::text("uncertainty_inflation", "axes",
                             "how a forecast's covariance P inflates the obstacle: axes = "
                             "sqrt(P_ii) on axis i (the box around the 1-sigma ellipsoid); ball = "
                             "sqrt(lambda_max(P)) on every axis (the paper's rule)")
                 .one_of({"axes", "ball"}));
  schema.add(ParamSpec::real("uncertainty_cap", d.uncertainty_cap,
                             "a failed replan is retried with every forecast's sqrt(lambda_max(P)) "
                             "halved, and halved again, down to this")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(ParamSpec::real("goal_radius", d.goal_radius,
                             "a committed plan ending this close to the goal is kept")
                 .greater_than(0.0)
                 .in("m"));
  schema.add(ParamSpec::text("optimizer", "fixed_planes",
                             "fixed_planes: planes from the search, convex problem; nlopt_joint: "
                             "MADER's NLopt joint optimisation")
                 .one_of({"fixed_planes", "nlopt_joint"}));
  schema.add(ParamSpec::text("nlopt_local", d.nlopt.local_algorithm,
                             "nlopt_joint: the local algorithm inside AUGLAG"));
  schema.add(ParamSpec::real("xtol_rel", d.nlopt.xtol_rel,
                             "nlopt_joint: relative tolerance on the variables")
                 .greater_than(0.0));
  schema.add(
      ParamSpec::real("ftol_rel", d.nlopt.ftol_rel, "nlopt_joint: relative tolerance on the cost")
          .greater_than(0.0));
  schema.add(ParamSpec::real("epsilon_tol_constraints", d.nlopt.constraint_tolerance,
                             "nlopt_joint: constraint tolerance")
                 .greater_than(0.0)
                 .at_most(0.02));
  schema.add(ParamSpec::real_list("workspace_min", {},
                                  "the lower corner of the box the vehicle's sphere stays in "
                                  "(empty: unbounded; with workspace_max)")
                 .sizes({0, 3})
                 .in("m"));
  schema.add(
      ParamSpec::real_list("workspace_max", {},
                           "the upper corner of that box (empty: unbounded; with workspace_min)")
          .sizes({0, 3})
          .in("m"));
  schema.add(ParamSpec::real("check_step", d.check_step,
                             "time between samples of the post-optimisation safety check")
                 .greater_than(0.0)
                 .at_most(0.1)
                 .in("s"));
  return schema;
}

MaderOptions mader_options(const Params& params) {
  MaderOptions o;
  o.limits.v_max = as_vec3(params.real_list("v_max"));
  o.limits.a_max = as_vec3(params.real_list("a_max"));
  o.limits.j_max = as_vec3(params.real_list("j_max"));
  o.num_pol = static_cast<int>(params.integer("num_pol"));
  o.separation_pieces = static_cast<int>(params.integer("separation_pieces"));
  o.basis = planners::basis_from_string(params.text("basis"));
  o.planning_radius = params.real("planning_radius");
  o.terminal_weight = params.real("weight");
  o.factor_alpha = params.real("factor_alpha");
  o.realtime_budget = params.text("time_budget") == "realtime";
  o.nlopt.max_evaluations = static_cast<int>(params.integer("nlopt_max_evaluations"));
  o.min_budget = params.real("lower_bound_runtime");
  o.max_budget = params.real("upper_bound_runtime");
  o.kappa = params.real("kappa");
  o.mu = params.real("mu");
  o.search.samples_x = static_cast<int>(params.integer("samples_x"));
  o.search.samples_y = static_cast<int>(params.integer("samples_y"));
  o.search.samples_z = static_cast<int>(params.integer("samples_z"));
  o.search.fraction_voxel_size = params.real("fraction_voxel_size");
  o.search.bias = params.real("bias");
  o.search.alpha_shrink = params.real("alpha_shrink");
  o.search.max_expansions = static_cast<std::size_t>(params.integer("max_expansions"));
  o.factor_alloc = params.real("factor_alloc");
  o.factor_alloc_close = params.real("factor_alloc_close");
  o.dist_factor_alloc_close = params.real("dist_factor_alloc_close");
  o.inflation = params.real("inflation");
  o.uncertainty_inflation = params.text("uncertainty_inflation") == "ball"
                                ? UncertaintyInflation::ball
                                : UncertaintyInflation::axes;
  o.uncertainty_cap = params.real("uncertainty_cap");
  o.goal_radius = params.real("goal_radius");
  o.optimizer = params.text("optimizer") == "nlopt_joint" ? OptimizerKind::nlopt_joint
                                                          : OptimizerKind::fixed_planes;
  o.nlopt.local_algorithm = params.text("nlopt_local");
  o.nlopt.xtol_rel = params.real("xtol_rel");
  o.nlopt.ftol_rel = params.real("ftol_rel");
  o.nlopt.constraint_tolerance = params.real("epsilon_tol_constraints");
  o.check_step = params.real("check_step");
  o.workspace =
      workspace_from(params.real_list("workspace_min"), params.real_list("workspace_max"));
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
  return o;
}

}  // namespace foresight::mader
