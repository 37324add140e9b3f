#include "replan/replanner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "evasion/evasion.hpp"
#include "foresight/geometry.hpp"
#include "foresight/world_bounds.hpp"
#include "spline/time_allocation.hpp"

namespace foresight::mader {
namespace {

/// Shortest interval a replan may use: below it the spline's matrices are ill-conditioned and a
/// plan is shorter than the host's step anyway.
constexpr double kMinimumDeltaT = 0.02;
/// Relative slack of the post-optimisation check on the kinematic limits (the optimisers' own
/// constraint tolerance is 1e-6 of the constraint's scale).
constexpr double kLimitSlack = 1e-5;
/// Metres a position may lie outside the workspace in the check: round-off, no more.
constexpr double kBoundsSlack = 1e-6;
/// Metres the optimiser's position bounds keep inside the workspace and the world's bounds (at
/// most a quarter of the box's width). An approximate optimum may end a little outside its bounds
/// (0.1-0.2 mm at the Crazyflie arena's limits), and the check must show the curve inside between
/// its samples too (up to a quarter of a millimetre at the paper's a_max and a 10 ms check step);
/// the margin leaves room for both, so that a plan along a wall is neither refused by the check
/// nor, a few micrometres out, by an output's own arena check.
constexpr double kWorkspaceMargin = 1e-3;

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

Deadline within(double seconds, const Deadline& outer) {
  return Deadline::in_seconds(std::max(0.0, std::min(seconds, outer.remaining_seconds())));
}

Eigen::Matrix<double, 3, 8> cube_corners(const Vec3& centre, double half_side) {
  Eigen::Matrix<double, 3, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners.col(i) =
        centre + half_side * Vec3(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0);
  return corners;
}

bool inside(const Eigen::AlignedBox3d& box, const Vec3& point) {
  return (point.array() >= box.min().array() - kBoundsSlack).all() &&
         (point.array() <= box.max().array() + kBoundsSlack).all();
}

std::string describe(const Vec3& v) {
  std::ostringstream out;
  out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return out.str();
}

/// Halvings of a check interval where the sag bound alone cannot show the curve inside: at the
/// paper's a_max (20 m/s^2) and the default 10 ms step, four bring the sag under kBoundsSlack;
/// eight leave room for larger limits and steps (at a_max 1000 and a 0.1 s step a sag of 19
/// micrometres remains, and such a plan is refused).
constexpr int kRoomRefinements = 8;

/// Whether `trajectory` stays in `box` (with kBoundsSlack) between its samples `from` at t0 and
/// `to` at t1: each axis lies within the samples' range widened by the sag a (t1 - t0)^2 / 8 a
/// curve can have under its chord, with a the largest acceleration the interval can reach from
/// its ends under j_max. Where that bound leaves the box, the interval is halved (up to
/// `refinements` times) and each half shown inside on its own; a sample outside the box refuses.
bool interval_inside(const Eigen::AlignedBox3d& box, const Trajectory& trajectory, double t0,
                     const TrajectoryPoint& from, double t1, const TrajectoryPoint& to,
                     const Vec3& j_max, int refinements = kRoomRefinements) {
  const auto within = [&](const Vec3& low, const Vec3& high) {
    return inside(box, low) && inside(box, high);
  };
  const Vec3 low = from.position.cwiseMin(to.position);
  const Vec3 high = from.position.cwiseMax(to.position);
  if (!within(low, high)) return false;
  const double dt = t1 - t0;
  const Vec3 acceleration =
      from.acceleration.cwiseAbs().cwiseMax(to.acceleration.cwiseAbs()) + 0.5 * dt * j_max;
  const Vec3 sag = acceleration * (dt * dt / 8.0);
  if (within(low - sag, high + sag)) return true;
  if (refinements == 0) return false;
  const double middle = 0.5 * (t0 + t1);
  const TrajectoryPoint centre = trajectory.at(middle);
  return interval_inside(box, trajectory, t0, from, middle, centre, j_max, refinements - 1) &&
         interval_inside(box, trajectory, middle, centre, t1, to, j_max, refinements - 1);
}

bool within_limits(const Vec3& value, const Vec3& limit) {
  return (value.cwiseAbs().array() <= limit.array() * (1.0 + kLimitSlack) + 1e-9).all();
}

std::unique_ptr<Optimizer> make_optimizer(const MaderOptions& options) {
  if (options.optimizer == OptimizerKind::nlopt_joint)
    return make_nlopt_joint_optimizer(options.nlopt);
  return make_fixed_planes_optimizer();
}

/// Why the search stopped, for the plan's message: a user tuning samples or max_expansions needs
/// it.
std::string search_summary(const SearchStats& stats) {
  const char* stop = stats.timed_out   ? "its time budget ran out"
                     : stats.exhausted ? "every node was tried"
                                       : "max_expansions was reached";
  return " (" + std::to_string(stats.expansions) + " expansions; " + stop + ")";
}

PlanResult failure(PlanStatus status, std::string message) {
  PlanResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

/// The candidate's spline segments, taken as its pieces (see Replanner::conflict()).
IntervalGrid segment_grid(const Trajectory& candidate) {
  const double span = candidate.end_time() - candidate.start_time();
  if (!(span > 0.0)) return {candidate.start_time(), 1.0, 0};  // a hold: its rest alone
  const int segments = static_cast<int>(candidate.pieces().size());
  return {candidate.start_time(), span / segments, segments};
}

bool same_pieces(const Trajectory& a, const Trajectory& b) {
  if (a.pieces().size() != b.pieces().size()) return false;
  for (std::size_t i = 0; i < a.pieces().size(); ++i) {
    const TrajectoryPiece& p = a.pieces()[i];
    const TrajectoryPiece& q = b.pieces()[i];
    if (p.start_time != q.start_time || p.duration != q.duration || p.position != q.position)
      return false;
  }
  return true;
}

}  // namespace

Replanner::Replanner(const MaderOptions& options, std::uint64_t seed)
    : options_(options),
      seed_(seed),
      basis_(options.num_pol, options.separation_pieces),
      search_(options.search),
      optimizer_(make_optimizer(options)) {
  spline_problem_.basis = &basis_;
  spline_problem_.hull_basis = options.basis;
  spline_problem_.limits = options.limits;
  spline_problem_.sphere_radius = options.planning_radius;
  spline_problem_.terminal_weight = options.terminal_weight;
}

PlanResult Replanner::keep_committed(const PlanningProblem& problem, double t_a) {
  PlanResult result;
  result.status = PlanStatus::exact;
  result.trajectory = problem.committed.after(t_a);
  result.message = "the committed trajectory already ends at the goal";
  return result;
}

std::optional<double> Replanner::interval_length(const TrajectoryPoint& a, const Vec3& sub_goal,
                                                 double distance_to_goal, std::string* why) const {
  const double factor = distance_to_goal < options_.dist_factor_alloc_close
                            ? options_.factor_alloc_close
                            : options_.factor_alloc;
  const double total =
      factor * planners::min_time_double_integrator(a.position, a.velocity, sub_goal,
                                                    options_.limits.v_max, options_.limits.a_max);
  double delta_t = std::max(total / options_.num_pol, kMinimumDeltaT);
  // The second B-spline velocity control point is v0 + a0 delta_t / 2; it must respect v_max.
  for (int axis = 0; axis < 3; ++axis) {
    const double v0 = a.velocity(axis);
    const double a0 = a.acceleration(axis);
    const double v_max = options_.limits.v_max(axis);
    if (std::abs(v0 + a0 * delta_t / 2.0) <= v_max || a0 == 0.0) continue;
    const double bound = a0 > 0.0 ? 2.0 * (v_max - v0) / a0 : 2.0 * (-v_max - v0) / a0;
    if (bound < kMinimumDeltaT) {
      std::ostringstream message;
      message << "the start state cannot keep the velocity within v_max on axis " << axis
              << " (v0 = " << v0 << " m/s, a0 = " << a0 << " m/s^2)";
      *why = message.str();
      return std::nullopt;
    }
    delta_t = std::min(delta_t, bound);
  }
  return delta_t;
}

void Replanner::add_relevant(IntervalHulls hulls, const Vec3& centre, SeparatedFrom from,
                             std::int64_t id) {
  // Every own vertex stays in the planning sphere around A, hence in this cube.
  const Eigen::Matrix<double, 3, 8> cube = cube_corners(centre, options_.planning_radius);
  // A vertex this far inside the cube certifies that the hull meets it, as GJK would find.
  const Vec3 inner_half = Vec3::Constant(options_.planning_radius - kBoxGap);
  const Eigen::AlignedBox3d inner(centre - inner_half, centre + inner_half);
  const bool reaches = std::any_of(hulls.begin(), hulls.end(), [&](const Eigen::Matrix3Xd& hull) {
    for (Eigen::Index v = 0; v < hull.cols(); ++v)
      if (inner.contains(hull.col(v))) return true;
    return !separator_.apart(hull, cube);
  });
  if (!reaches) return;
  spline_problem_.obstacles.push_back(std::move(hulls));
  obstacle_sources_.emplace_back(from, id);
}

PlanGeometry Replanner::geometry_of(const SplineSolution& solution) const {
  PlanGeometry geometry;
  const IntervalGrid intervals = collision_grid(spline_problem_.grid, basis_.pieces_per_segment());
  for (int c = 0; c < intervals.intervals; ++c) {
    const Eigen::Matrix<double, 3, 4> vertices =
        solution.control_points.middleCols<4>(basis_.segment_of_piece(c)) *
        basis_.piece_vertices(c, spline_problem_.hull_basis);
    PlanHull hull{intervals.start(c), intervals.end(c), {}};
    for (int v = 0; v < 4; ++v) hull.vertices.push_back(vertices.col(v));
    geometry.hulls.push_back(std::move(hull));
  }
  // MADER's planes have the obstacle's side at n . a + d >= 1 and the own at <= -1: normalised,
  // the own side is negative, as SeparatingPlane has it.
  for (std::size_t o = 0; o < solution.planes.size() && o < obstacle_sources_.size(); ++o)
    for (std::size_t c = 0; c < solution.planes[o].size() && c < geometry.hulls.size(); ++c) {
      const Plane& plane = solution.planes[o][c];
      const double norm = plane.normal.norm();
      if (!(norm > 0.0)) continue;
      geometry.planes.push_back({static_cast<int>(c), obstacle_sources_[o].first,
                                 obstacle_sources_[o].second, plane.normal / norm,
                                 plane.offset / norm});
    }
  return geometry;
}

std::string Replanner::check(const Trajectory& trajectory, const std::vector<Forecast>& obstacles,
                             const std::vector<AxisAlignedBox>& static_boxes, double radius) const {
  const double start = trajectory.start_time();
  const double end = trajectory.end_time();
  const auto samples = static_cast<int>(std::ceil((end - start) / options_.check_step));
  TrajectoryPoint previous;
  double previous_t = start;
  for (int k = 0; k <= samples; ++k) {
    const double t = std::min(end, start + k * options_.check_step);
    const TrajectoryPoint point = trajectory.at(t);
    if (room_ && !interval_inside(*room_, trajectory, previous_t, k == 0 ? point : previous, t,
                                  point, options_.limits.j_max))
      return "the check found the plan leaving the workspace between t = " +
             std::to_string(previous_t) + " and " + std::to_string(t) + ", near " +
             describe(point.position);
    previous = point;
    previous_t = t;
    if (!within_limits(point.velocity, options_.limits.v_max) ||
        !within_limits(point.acceleration, options_.limits.a_max) ||
        !within_limits(point.jerk, options_.limits.j_max))
      return "the check found the kinematic limits broken at t = " + std::to_string(t);
    for (const Forecast& forecast : obstacles) {
      const AxisAlignedBox box{
          forecast.mean_at(t),
          forecast.half_extent +
              uncertainty_half_widths(forecast, t, options_.uncertainty_inflation) +
              Vec3::Constant(options_.inflation)};
      if (sphere_intersects_box(point.position, radius, box))
        return "the check found the plan inside obstacle " + std::to_string(forecast.obstacle) +
               "'s inflated box at t = " + std::to_string(t);
    }
    for (std::size_t b = 0; b < static_boxes.size(); ++b) {
      const AxisAlignedBox box{static_boxes[b].center,
                               static_boxes[b].half_extent + Vec3::Constant(options_.inflation)};
      if (sphere_intersects_box(point.position, radius, box))
        return "the check found the plan inside static box " + std::to_string(b) +
               " at t = " + std::to_string(t);
    }
  }
  return {};
}

std::string Replanner::bound_positions(const PlanningProblem& problem, const Vec3& a) {
  spline_problem_.position_bounds.reset();
  room_.reset();
  std::optional<Eigen::AlignedBox3d> bounds = centre_region(problem.bounds, problem.radius);
  if (bounds && !bounds->isEmpty()) bounds->extend(a);  // already out: the plan may come back in
  const std::string what = !options_.workspace ? "the world's bounds"
                           : bounds            ? "the workspace and the world's bounds"
                                               : "the workspace";
  if (options_.workspace) {
    const Vec3 margin = Vec3::Constant(problem.radius);
    const Eigen::AlignedBox3d workspace(options_.workspace->min() + margin,
                                        options_.workspace->max() - margin);
    bounds = bounds ? bounds->intersection(workspace) : workspace;
  }
  if (!bounds) return {};
  if (bounds->isEmpty())
    return what + ": narrower than the agent's diameter (radius " + std::to_string(problem.radius) +
           " m)";
  const std::string shrunk = " is outside " + what + " shrunk by the agent's radius, " +
                             describe(bounds->min()) + " to " + describe(bounds->max());
  if (!inside(*bounds, problem.goal)) return "the goal " + describe(problem.goal) + shrunk;
  if (!inside(*bounds, a)) return "the start point " + describe(a) + shrunk;
  room_ = bounds;
  // Only the free control points are bounded (A's three come from its state, the goal is a cost),
  // so the inset box need not hold A or the goal: a plan from A within the margin heads inside it.
  const Vec3 inset = (bounds->sizes() / 4.0).cwiseMin(Vec3::Constant(kWorkspaceMargin));
  spline_problem_.position_bounds =
      Eigen::AlignedBox3d(bounds->min() + inset, bounds->max() - inset);
  return {};
}

PlanResult Replanner::plan(const PlanningProblem& problem, const Deadline& deadline,
                           const ReplanRequest& request) {
  ++replans_;
  if (!problem.goal.allFinite() || !(problem.radius >= 0.0) || problem.committed.empty() ||
      !std::isfinite(problem.earliest_start))
    return failure(PlanStatus::invalid_input,
                   "the problem has a non-finite goal or earliest_start, a negative radius or no "
                   "committed trajectory");

  const double ready = problem.earliest_start + request.commit_delay;
  const double t_a = std::max(ready, problem.now + options_.factor_alpha * (ready - problem.now));
  const TrajectoryPoint a = problem.committed.at(t_a);
  const Vec3 committed_end = problem.committed.position(problem.committed.end_time());
  if ((committed_end - problem.goal).norm() <= options_.goal_radius)
    return keep_committed(problem, t_a);
  const std::string outside = bound_positions(problem, a.position);
  if (!outside.empty()) return failure(PlanStatus::invalid_input, outside);

  const Vec3 to_goal = problem.goal - a.position;
  const double distance_to_goal = to_goal.norm();
  const bool goal_in_reach = distance_to_goal <= options_.planning_radius;
  const Vec3 sub_goal =
      goal_in_reach
          ? problem.goal
          : (a.position + (options_.planning_radius - 1e-3) * to_goal / distance_to_goal).eval();
  std::string why;
  const std::optional<double> delta_t = interval_length(a, sub_goal, distance_to_goal, &why);
  if (!delta_t) return failure(PlanStatus::infeasible, why);

  spline_problem_.grid = {t_a, *delta_t, options_.num_pol};
  spline_problem_.p0 = a.position;
  spline_problem_.v0 = a.velocity;
  spline_problem_.a0 = a.acceleration;
  spline_problem_.goal = sub_goal;
  const double budget = std::clamp(t_a - problem.now, options_.min_budget, options_.max_budget);
  // The retries share the replan's budget; without a real-time budget only the host's deadline.
  const Deadline replan_deadline = options_.realtime_budget ? within(budget, deadline) : deadline;
  PlanResult result = attempt(problem, problem.obstacles, replan_deadline, request);
  // Halve the uncertainty until a plan respects it or the cap is reached: the plan keeps as much
  // of the forecast's uncertainty as the obstacles leave room for.
  const std::string full_failure = result.message;
  double cap = largest_uncertainty(problem.obstacles);
  const auto retry = [&] {
    return !has_solution(result.status) && result.status != PlanStatus::timeout &&
           result.status != PlanStatus::invalid_input && cap > options_.uncertainty_cap;
  };
  if (retry() && !uncertainty_may_matter_)
    result.message +=
        "; no forecast stopped the search, so it was not retried with their "
        "uncertainty capped";
  while (retry() && uncertainty_may_matter_) {
    cap = std::max(cap / 2.0, options_.uncertainty_cap);
    PlanResult capped = attempt(problem, planners::capped_uncertainty(problem.obstacles, cap),
                                replan_deadline, request);
    capped.stats.iterations += result.stats.iterations;
    capped.message = has_solution(capped.status)
                         ? "planned with the forecast uncertainty capped at " +
                               std::to_string(cap) + " m: with all of it, " + full_failure
                         : full_failure + "; with the uncertainty capped at " +
                               std::to_string(cap) + " m, " + capped.message;
    result = std::move(capped);
  }
  if (has_solution(result.status)) {
    result.status = goal_in_reach ? PlanStatus::exact : PlanStatus::approximate;
    return result;
  }
  if (!options_.evade || result.status == PlanStatus::invalid_input) return result;
  return evade(problem, a, request, std::move(result), deadline);
}

PlanResult Replanner::evade(const PlanningProblem& problem, const TrajectoryPoint& a,
                            const ReplanRequest& request, PlanResult failed,
                            const Deadline& deadline) const {
  const std::vector<Forecast> newest =
      planners::capped_uncertainty(problem.obstacles, options_.uncertainty_cap);
  const double horizon = planners::forecast_horizon(newest, a.time);
  if (!(horizon > 0.0)) return failed;  // no forecast reaches past A: nothing to evade

  planners::EvasionProblem evasion;
  evasion.radius = problem.radius;
  evasion.limits.max_axis_velocity = options_.limits.v_max;
  evasion.limits.max_axis_acceleration = options_.limits.a_max;
  evasion.limits.max_axis_jerk = options_.limits.j_max;
  evasion.room = spline_problem_.position_bounds;
  evasion.obstacles = &newest;
  evasion.region = [this](const Forecast& forecast, double t) {
    return AxisAlignedBox{forecast.mean_at(t),
                          forecast.half_extent +
                              uncertainty_half_widths(forecast, t, options_.uncertainty_inflation) +
                              Vec3::Constant(options_.inflation)};
  };
  evasion.static_boxes = &problem.static_boxes;
  evasion.static_inflation = options_.inflation;
  if (request.agents)
    for (const SharedTrajectory& other : *request.agents) evasion.others.push_back(&other);
  else
    for (const SharedTrajectory& other : problem.others)
      if (other.committed) evasion.others.push_back(&other);
  evasion.horizon = horizon;
  evasion.step = std::max(options_.check_step, 0.02);

  const std::optional<planners::Fallback> fallback =
      planners::evasion_instead_of(problem.committed.after(a.time), a, evasion, deadline);
  if (!fallback) return failed;
  return planners::evasion_plan(failed, *fallback);
}

double Replanner::largest_uncertainty(const std::vector<Forecast>& obstacles) {
  double largest = 0.0;
  for (const Forecast& forecast : obstacles)
    for (const Mat3& p : forecast.covariances)
      largest = std::max(largest, Forecast::largest_eigenvalue(p));
  return std::sqrt(largest);
}

PlanResult Replanner::attempt(const PlanningProblem& problem,
                              const std::vector<Forecast>& obstacles, const Deadline& deadline,
                              const ReplanRequest& request) {
  spline_problem_.obstacles.clear();
  obstacle_sources_.clear();
  const double own_radius = problem.radius + options_.inflation;
  const Vec3& a = spline_problem_.p0;
  const IntervalGrid intervals = collision_grid(spline_problem_.grid, basis_.pieces_per_segment());
  try {
    for (const Forecast& forecast : obstacles)
      add_relevant(obstacle_hulls(forecast, intervals, own_radius, options_.uncertainty_inflation),
                   a, SeparatedFrom::obstacle, forecast.obstacle);
    for (std::size_t b = 0; b < problem.static_boxes.size(); ++b)
      add_relevant(static_box_hulls(problem.static_boxes[b], intervals, own_radius), a,
                   SeparatedFrom::static_box, static_cast<std::int64_t>(b));
    if (request.agents)
      for (const SharedTrajectory& other : *request.agents)
        add_relevant(agent_hulls(other, intervals, own_radius), a, SeparatedFrom::agent,
                     other.agent);
    else
      for (const SharedTrajectory& other : problem.others)
        if (other.committed)
          add_relevant(agent_hulls(other, intervals, own_radius), a, SeparatedFrom::agent,
                       other.agent);
  } catch (const std::invalid_argument& malformed) {
    // A forecast without grid points or with non-finite values, an agent without a trajectory, a
    // static box that is not finite.
    return failure(PlanStatus::invalid_input, malformed.what());
  }

  const double budget = deadline.remaining_seconds();
  const std::optional<SplineSolution> guess =
      search_.run(spline_problem_,
                  options_.realtime_budget ? within(options_.kappa * budget, deadline) : deadline,
                  mix(seed_ ^ mix(replans_)));
  PlanResult result;
  result.stats.iterations = static_cast<int>(search_.stats().expansions);
  uncertainty_may_matter_ = true;
  if (!guess || (!guess->collision_free && options_.optimizer == OptimizerKind::fixed_planes)) {
    uncertainty_may_matter_ = search_refused_by_forecast();
    result.status = search_.stats().timed_out ? PlanStatus::timeout : PlanStatus::infeasible;
    result.message = (guess ? "the search found no collision-free guess"
                            : "the search found no feasible first segment") +
                     search_summary(search_.stats());
    return result;
  }

  OptimizerResult optimized = optimizer_->optimize(
      spline_problem_, *guess,
      options_.realtime_budget ? within(options_.mu * budget, deadline) : deadline);
  const SplineSolution* solution = &optimized.solution;
  if (!optimized.solved) {
    if (!guess->collision_free) {
      result.status = deadline.expired() ? PlanStatus::timeout : PlanStatus::infeasible;
      result.message =
          "the optimiser failed (" + optimized.message + ") and the guess is not collision-free";
      return result;
    }
    solution = &*guess;
    result.message = "the optimiser failed (" + optimized.message + "); using the search's guess";
  }

  Trajectory trajectory = planners::to_trajectory(
      solution->control_points, basis_, spline_problem_.grid.t_start, spline_problem_.grid.delta_t);
  const std::string problem_found =
      check(trajectory, obstacles, problem.static_boxes, problem.radius);
  if (!problem_found.empty()) {
    result.status = PlanStatus::infeasible;
    result.message = problem_found;
    return result;
  }
  result.status = PlanStatus::approximate;
  result.trajectory = std::move(trajectory);
  if (options_.record_geometry) result.geometry = geometry_of(*solution);
  return result;
}

bool Replanner::search_refused_by_forecast() const {
  for (std::size_t o = 0; o < obstacle_sources_.size(); ++o)
    if (obstacle_sources_[o].first == SeparatedFrom::obstacle && search_.blocked_by(o)) return true;
  return false;
}

std::string Replanner::conflict(const PlanningProblem& problem, const Trajectory& candidate,
                                const std::vector<SharedTrajectory>& others,
                                CheckedTrajectories checked) {
  const auto is_checked = [checked](const SharedTrajectory& other) {
    return other.committed || checked == CheckedTrajectories::all;
  };
  if (std::none_of(others.begin(), others.end(), is_checked)) return {};
  if (candidate.empty()) return "the candidate is empty";
  if (!problem.committed.empty() &&
      same_pieces(candidate, problem.committed.after(candidate.start_time())))
    return {};
  const IntervalGrid segments = segment_grid(candidate);
  const IntervalGrid intervals = collision_grid(segments, basis_.pieces_per_segment());
  const IntervalHulls own = trajectory_hulls(candidate, intervals);
  for (const SharedTrajectory& other : others) {
    if (!is_checked(other)) continue;
    const std::string whose = std::string(other.committed ? "committed" : "uncommitted") +
                              " trajectory of agent " + std::to_string(other.agent);
    const IntervalHulls hulls = agent_hulls(other, intervals, problem.radius + options_.inflation);
    for (int c = 0; c < intervals.intervals; ++c)
      if (!separator_.apart(hulls[static_cast<std::size_t>(c)], own[static_cast<std::size_t>(c)]))
        return "conflicts in interval " + std::to_string(c) + " with the " + whose;
    if (!rest_clear_of(candidate, other, problem.radius, segments.delta_t))
      return "conflicts, at rest after its end, with the " + whose;
  }
  return {};
}

bool Replanner::rest_clear_of(const Trajectory& candidate, const SharedTrajectory& other,
                              double own_radius, double delta_t) {
  // After its end the candidate rests at its end point for good, while the other agent may still
  // be moving: its hulls from then until it too is at rest must keep clear of that point.
  const double own_end = candidate.end_time();
  const double other_end = other.trajectory.end_time();
  if (!(other_end > own_end)) return true;
  const IntervalGrid tail{own_end, delta_t,
                          static_cast<int>(std::ceil((other_end - own_end) / delta_t))};
  const Eigen::Matrix<double, 3, 4> rest = candidate.position(own_end).replicate<1, 4>();
  for (const Eigen::Matrix3Xd& hull : agent_hulls(other, tail, own_radius + options_.inflation))
    if (!separator_.apart(hull, rest)) return false;
  return true;
}

}  // namespace foresight::mader
