// Replanner: one MADER replan from the host's PlanningProblem to a candidate trajectory, and the
// check of that candidate against other agents' trajectories. mader and rmader share it; a
// ReplanRequest says where RMADER departs (what it avoids, how late its plan may start).
//
// A replan (MADER's, "MADER: Trajectory Planner in Multi-Agent and Dynamic Environments", with the
// POF+MADER forecasts of the POF+MADER paper's IV-C):
//   1. the start point A on the committed trajectory, factor_alpha expected latencies ahead of now
//      (never before problem.earliest_start), and the state there; with a commit delay (RMADER's
//      delay check) the latency counts the delay too, and A is never before earliest_start + it;
//   2. if the committed trajectory already ends within goal_radius of the goal, keep it;
//   3. the sub-goal G: the goal, or its projection onto the planning sphere of radius R_a around A;
//      with a workspace or world bounds (the problem's: the floor, the arena), the box they leave
//      for the centre (each shrunk by the radius; the world's grown to hold A when the agent is
//      already out, so that the plan can come back in) bounds every position control point, and
//      both A and the goal must be inside it (else invalid_input: the goal and the radius come
//      with each problem, so the configuration cannot check them); G, on the segment from A to
//      the goal, is then inside it too (the box is convex) and needs no clamping;
//   4. time allocation: factor_alloc (or factor_alloc_close near the goal) times the
//      time-optimal double-integrator time from A to G, split into num_pol intervals, shortened
//      if needed so that the second velocity control point respects v_max;
//   5. hulls per interval of every forecast obstacle, every static box of the problem (as MADER
//      treats static obstacles) and every other agent's committed trajectory
//      (with a request's agents: every trajectory listed, committed or not), inflated by the own
//      radius (plus `inflation`); those that cannot reach the cube of half-side R_a around A in any
//      interval are dropped;
//   6. the octopus search (kappa of the budget), then the optimiser (mu of the budget); when the
//      optimiser fails but the search's guess is collision-free and feasible, the guess is used;
//   7. a check of the resulting trajectory, sampled every check_step, against every forecast's
//      inflated box, the static boxes, the kinematic limits and the workspace: the last line of
//      defence, which should never fire;
//   8. the exact conversion to an SDK trajectory that starts at A and ends at rest;
//   9. if steps 5 to 8 found nothing, they run again with every covariance scaled so that
//      sqrt(lambda_max(P)) is at most half the largest one, then a quarter, ..., down to
//      uncertainty_cap. MADER would keep the committed trajectory, which was planned against
//      older forecasts and may now cross the obstacle; a plan that respects as much of the new
//      forecasts' uncertainty as the obstacles leave room for is the safer of the two. The
//      retries are skipped when the search failed and no forecast refused any of its nodes (other
//      agents or static boxes did): capping cannot change that search;
//  10. if that fails too (failed_replan: evade), the committed trajectory from A is kept (MADER's
//      rule) while it keeps clear of the newest forecasts (inflated as in step 7, at
//      uncertainty_cap: the uncertainty of the last retry), the static boxes and the agents a
//      replan avoids (evasion/evasion.hpp); else the evasion from A that keeps the most clearance
//      from them, if it keeps more than the committed trajectory, is the candidate (approximate),
//      validated as any other.
// The budget is the time from now to A, clamped to [lower, upper]_bound_runtime, and never beyond
// the host's deadline.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "foresight/planner.hpp"
#include "foresight/trajectory.hpp"
#include "replan/mader_options.hpp"

namespace foresight::mader {

/// How a replan departs from MADER's. The default is MADER.
struct ReplanRequest {
  /// The other agents' trajectories to avoid, committed or not (RMADER's store); null: the
  /// committed ones among problem.others (MADER).
  const std::vector<SharedTrajectory>* agents = nullptr;
  /// s the candidate is held after it is ready before it can be committed (RMADER's delay check).
  double commit_delay = 0.0;
};

/// Which of a list of other agents' trajectories a conflict check tests.
enum class CheckedTrajectories { committed, all };

class Replanner {
 public:
  /// Throws std::invalid_argument for options no optimiser accepts (e.g. an unknown NLopt name).
  Replanner(const MaderOptions& options, std::uint64_t seed);

  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline,
                  const ReplanRequest& request = {});

  /// Why `candidate` (planned for `problem`) conflicts with one of `others` (the committed ones,
  /// or all), or an empty string: MADER's check against what was received while planning, and
  /// RMADER's delay check against everything stored. It judges the candidate it is given, from
  /// the candidate alone: its collision intervals are its pieces (a plan's spline segments) cut
  /// into separation_pieces, and its hull per interval is the enclosing simplex agent_hulls()
  /// takes of another agent's trajectory. Separation is tested per interval between that hull and
  /// the other's, inflated by both radii (and `inflation`), and then between the point where the
  /// candidate ends at rest and the other's hulls until the other is at rest too. A candidate
  /// that keeps the committed trajectory (problem.committed from its start on) needs no check:
  /// it is what a refusal leaves the agent flying.
  std::string conflict(const PlanningProblem& problem, const Trajectory& candidate,
                       const std::vector<SharedTrajectory>& others,
                       CheckedTrajectories checked = CheckedTrajectories::committed);

  const MaderOptions& options() const { return options_; }

 private:
  PlanResult keep_committed(const PlanningProblem& problem, double t_a);
  /// Step 10: `failed` unless the committed trajectory from `a` meets a forecast, a static box or
  /// an agent and an evasion from `a` keeps more clearance than it.
  PlanResult evade(const PlanningProblem& problem, const TrajectoryPoint& a,
                   const ReplanRequest& request, PlanResult failed, const Deadline& deadline) const;
  /// Whether `other` keeps clear of `candidate`'s rest point after its end; `delta_t` is the
  /// length of the intervals the other's motion is cut into (the candidate's segments).
  bool rest_clear_of(const Trajectory& candidate, const SharedTrajectory& other, double own_radius,
                     double delta_t);
  std::optional<double> interval_length(const TrajectoryPoint& a, const Vec3& sub_goal,
                                        double distance_to_goal, std::string* why) const;
  /// Adds `hulls` (of `from` with `id`) to the problem unless they cannot reach the cube around
  /// `centre` in any interval.
  void add_relevant(IntervalHulls hulls, const Vec3& centre, SeparatedFrom from, std::int64_t id);
  /// record_geometry: the own hulls of `solution` per collision interval and its planes, unit
  /// normals, for spline_problem_ as it stands.
  PlanGeometry geometry_of(const SplineSolution& solution) const;
  /// Steps 5 to 8 against `obstacles`, from the grid and start state already in spline_problem_;
  /// the status is `approximate` on success (plan() decides between exact and approximate).
  PlanResult attempt(const PlanningProblem& problem, const std::vector<Forecast>& obstacles,
                     const Deadline& deadline, const ReplanRequest& request);
  /// Whether a forecast obstacle refused a node of the last search (OctopusSearch::blocked_by).
  bool search_refused_by_forecast() const;
  /// The largest sqrt(lambda_max(P)) over every forecast point.
  static double largest_uncertainty(const std::vector<Forecast>& obstacles);
  std::string check(const Trajectory& trajectory, const std::vector<Forecast>& obstacles,
                    const std::vector<AxisAlignedBox>& static_boxes, double radius) const;
  /// The workspace and the world's bounds (problem.bounds, grown to hold A when A is already out),
  /// both shrunk by the radius, into room_, and kWorkspaceMargin inside that into
  /// spline_problem_.position_bounds; why A or the goal cannot be planned for in them, or an empty
  /// string.
  std::string bound_positions(const PlanningProblem& problem, const Vec3& a);

  MaderOptions options_;
  std::uint64_t seed_;
  std::uint64_t replans_ = 0;
  planners::SplineBasis basis_;
  OctopusSearch search_;
  std::unique_ptr<Optimizer> optimizer_;
  Separator separator_;
  SplineProblem spline_problem_;  ///< reused across replans
  /// Where the check keeps the agent's centre: the workspace and the world's bounds shrunk by the
  /// radius (the optimiser's bounds lie kWorkspaceMargin inside); none when unbounded.
  std::optional<Eigen::AlignedBox3d> room_;
  /// What each of spline_problem_.obstacles is, for the planes of a recorded geometry.
  std::vector<std::pair<SeparatedFrom, std::int64_t>> obstacle_sources_;
  /// False when the last attempt failed in its search and no forecast refused any of its nodes:
  /// the forecasts' hulls only shrink when their uncertainty is capped, and the others stay as
  /// they are, so a capped retry would search the same nodes to the same failure.
  bool uncertainty_may_matter_ = true;
};

}  // namespace foresight::mader
