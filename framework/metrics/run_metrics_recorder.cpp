#include "metrics/run_metrics_recorder.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "metrics/agent_pairs.hpp"
#include "metrics/contact_scan.hpp"

namespace foresight {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Relative slack when checking that intervals are contiguous, and that a look-ahead lies inside
/// a forecast's horizon (start + k * step may round a few ulps past end_time()).
constexpr double kTimeSlack = 1e-9;
/// Longest sub-interval of the path-length quadrature (s).
constexpr double kPathQuadratureStep = 0.01;
/// A half-space (the region beyond one face of the bounds) is scanned as a box this deep behind
/// the face: the contact scan's box test then measures the distance to the face exactly, to about
/// 1e-10 m, for every position within this distance of it.
constexpr double kHalfSpaceDepth = 1e6;

[[noreturn]] void invalid(const std::string& what) {
  throw std::invalid_argument("RunMetricsRecorder: " + what);
}

bool same_time(double a, double b) { return std::abs(a - b) <= kTimeSlack * (1.0 + std::abs(a)); }

/// sqrt(e' P^-1 e); for a covariance that is not positive definite (hold_last's and the oracle's
/// zero one), 0 where the error is zero and infinity elsewhere.
double mahalanobis_distance(const Vec3& error, const Mat3& covariance) {
  const Eigen::LLT<Mat3> factor(covariance);
  if (factor.info() != Eigen::Success) return error.isZero(0.0) ? 0.0 : kInfinity;
  return factor.matrixL().solve(error).norm();
}

void check_setup(const AgentMetricsSetup& agent, std::size_t index) {
  const std::string where = "agent " + std::to_string(index) + " ('" + agent.name + "'): ";
  if (!(std::isfinite(agent.radius) && agent.radius > 0.0))
    invalid(where + "radius must be finite and > 0, got " + std::to_string(agent.radius));
  if (!agent.goal.allFinite()) invalid(where + "goal is not finite");
  if (!(std::isfinite(agent.goal_tolerance) && agent.goal_tolerance >= 0.0))
    invalid(where + "goal_tolerance must be finite and >= 0, got " +
            std::to_string(agent.goal_tolerance));
}

/// Integral of |velocity| over [a, b]: 5-point Gauss-Legendre on sub-intervals of at most
/// kPathQuadratureStep that never straddle a piece boundary, so each integrand is smooth.
double arc_length(const Trajectory& motion, double a, double b) {
  static constexpr double kNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                       0.5384693101056831, 0.9061798459386640};
  static constexpr double kWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                         0.4786286704993665, 0.2369268850561891};
  std::vector<double> cuts{a};
  for (const TrajectoryPiece& piece : motion.pieces())
    if (piece.start_time > a && piece.start_time < b) cuts.push_back(piece.start_time);
  cuts.push_back(b);

  double length = 0.0;
  for (std::size_t c = 1; c < cuts.size(); ++c) {
    const double span = cuts[c] - cuts[c - 1];
    const auto parts = static_cast<int>(std::max(1.0, std::ceil(span / kPathQuadratureStep)));
    const double h = span / parts;
    for (int p = 0; p < parts; ++p) {
      const double centre = cuts[c - 1] + (p + 0.5) * h;
      for (int k = 0; k < 5; ++k)
        length += 0.5 * h * kWeights[k] * motion.derivative(centre + 0.5 * h * kNodes[k], 1).norm();
    }
  }
  return length;
}

/// Runs one contact scan, naming the pair in any error.
template <typename Describe>
void scan_pair(const detail::RelativeMotion& motion, const detail::ContactShape& shape, double t0,
               double t1, detail::ScanMinima minima, std::vector<detail::TimeInterval>& contacts,
               Describe describe) {
  contacts.clear();
  try {
    detail::scan_contacts(motion, shape, t0, t1, minima, contacts);
  } catch (const std::invalid_argument& error) {
    invalid(describe() + ": " + error.what());
  }
}

void check_static_world(const StaticWorld& world) {
  for (std::size_t k = 0; k < world.boxes.size(); ++k) {
    const AxisAlignedBox& box = world.boxes[k];
    if (!box.center.allFinite() || !box.half_extent.allFinite() ||
        (box.half_extent.array() < 0.0).any())
      invalid("static box " + std::to_string(k) + " must have a finite centre and size >= 0");
  }
  const WorldBounds& bounds = world.bounds;
  for (int axis = 0; axis < 3; ++axis)
    if (std::isnan(bounds.min[axis]) || std::isnan(bounds.max[axis]) ||
        !(bounds.min[axis] < bounds.max[axis]))
      invalid("bounds on axis " + std::to_string(axis) + " must have min < max, got [" +
              std::to_string(bounds.min[axis]) + ", " + std::to_string(bounds.max[axis]) + "]");
}

/// The agent's offset from one face of the bounds, as the contact scan's box test reads it: the
/// box of half-depth kHalfSpaceDepth behind the face holds every position beyond it.
detail::RelativeMotion beyond_face(const Trajectory& motion, int axis, double face, double side) {
  return [&motion, axis, face, side](double t) {
    detail::RelativeState state;
    state.offset[axis] = side * (motion.position(t)[axis] - face) + kHalfSpaceDepth;
    state.velocity[axis] = side * motion.derivative(t, 1)[axis];
    return state;
  };
}

}  // namespace

/// The agents' and the moving obstacles' states at the two ends of one interval. The contact scan
/// samples every pair at both ends, so each body is evaluated there once rather than once per pair
/// it is in (an obstacle's motion may be an expression, costly to evaluate); inside the interval,
/// where only the pairs being refined are sampled, the motions are evaluated as asked.
struct RunMetricsRecorder::IntervalEnds {
  struct AgentState {
    Vec3 position = Vec3::Zero();
    Vec3 velocity = Vec3::Zero();
  };

  IntervalEnds(double begin, double end, const std::vector<Trajectory>& agent_motions,
               const GroundTruth* obstacles)
      : t0(begin), t1(end), motions(agent_motions), world(obstacles) {
    for (const Trajectory& motion : motions) {
      agents_at_t0.push_back({motion.position(t0), motion.derivative(t0, 1)});
      agents_at_t1.push_back({motion.position(t1), motion.derivative(t1, 1)});
    }
    const std::size_t count = world != nullptr ? world->obstacle_count() : 0;
    for (std::size_t j = 0; j < count; ++j) {
      obstacles_at_t0.push_back(world->obstacle(j, t0));
      obstacles_at_t1.push_back(world->obstacle(j, t1));
    }
  }

  AgentState agent(std::size_t i, double t) const {
    if (t == t0) return agents_at_t0[i];
    if (t == t1) return agents_at_t1[i];
    return {motions[i].position(t), motions[i].derivative(t, 1)};
  }

  ObstacleTruth obstacle(std::size_t j, double t) const {
    if (t == t0) return obstacles_at_t0[j];
    if (t == t1) return obstacles_at_t1[j];
    return world->obstacle(j, t);
  }

  std::size_t obstacle_count() const { return obstacles_at_t0.size(); }

  const double t0;
  const double t1;
  const std::vector<Trajectory>& motions;
  const GroundTruth* const world;
  std::vector<AgentState> agents_at_t0;
  std::vector<AgentState> agents_at_t1;
  std::vector<ObstacleTruth> obstacles_at_t0;
  std::vector<ObstacleTruth> obstacles_at_t1;
};

RunMetricsRecorder::RunMetricsRecorder(std::vector<AgentMetricsSetup> agents,
                                       std::vector<double> lookaheads, double start_time,
                                       StaticWorld static_world)
    : static_world_(std::move(static_world)),
      lookaheads_(std::move(lookaheads)),
      squared_error_sums_(lookaheads_.size(), 0.0),
      error_samples_(lookaheads_.size(), 0),
      inside_1sigma_(lookaheads_.size(), 0),
      inside_2sigma_(lookaheads_.size(), 0),
      start_time_(start_time),
      recorded_until_(start_time) {
  if (agents.empty()) invalid("no agents");
  if (!std::isfinite(start_time)) invalid("start_time is not finite");
  check_static_world(static_world_);
  for (std::size_t k = 0; k < lookaheads_.size(); ++k)
    if (!(std::isfinite(lookaheads_[k]) && lookaheads_[k] >= 0.0))
      invalid("lookaheads[" + std::to_string(k) + "] must be finite and >= 0 s, got " +
              std::to_string(lookaheads_[k]));
  for (std::size_t i = 0; i < agents.size(); ++i) {
    check_setup(agents[i], i);
    AgentRecord record;
    record.metrics.name = agents[i].name;
    record.setup = std::move(agents[i]);
    agents_.push_back(std::move(record));
  }
}

std::size_t RunMetricsRecorder::checked_agent(AgentIndex agent) const {
  if (agent < 0 || static_cast<std::size_t>(agent) >= agents_.size())
    invalid("agent index " + std::to_string(agent) + " is not in [0, " +
            std::to_string(agents_.size()) + ")");
  return static_cast<std::size_t>(agent);
}

void RunMetricsRecorder::record_interval(double t0, double t1,
                                         const std::vector<Trajectory>& motions,
                                         const GroundTruth* world) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0)
    invalid("interval [" + std::to_string(t0) + ", " + std::to_string(t1) +
            "] is not a finite, ordered interval");
  if (!same_time(t0, recorded_until_))
    invalid("interval starts at " + std::to_string(t0) + " s but the recording reached " +
            std::to_string(recorded_until_) + " s; intervals must be contiguous");
  if (motions.size() != agents_.size())
    invalid(std::to_string(motions.size()) + " motions for " + std::to_string(agents_.size()) +
            " agents");
  for (std::size_t i = 0; i < motions.size(); ++i)
    if (motions[i].empty()) invalid("the motion of agent " + std::to_string(i) + " is empty");

  const IntervalEnds ends(t0, t1, motions, world);
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    record_goal_and_path(agents_[i], motions[i], t0, t1);
    if (world != nullptr || !static_world_.boxes.empty()) record_obstacles(i, ends);
    record_bounds(agents_[i], motions[i], t0, t1);
  }
  record_agent_pairs(ends);
  recorded_until_ = t1;
}

void RunMetricsRecorder::record_goal_and_path(AgentRecord& agent, const Trajectory& motion,
                                              double t0, double t1) {
  if (agent.metrics.reached_goal) return;
  const Vec3 goal = agent.setup.goal;
  const detail::RelativeMotion to_goal = [&motion, goal](double t) {
    return detail::RelativeState{motion.position(t) - goal, motion.derivative(t, 1)};
  };
  std::vector<detail::TimeInterval> inside;
  scan_pair(to_goal, {Vec3::Zero(), agent.setup.goal_tolerance}, t0, t1, {}, inside,
            [&] { return "agent '" + agent.setup.name + "' on its way to the goal"; });
  if (inside.empty()) {
    agent.metrics.path_length += arc_length(motion, t0, t1);
    return;
  }
  agent.goal_time = inside.front().begin;
  agent.metrics.path_length += arc_length(motion, t0, agent.goal_time);
  agent.metrics.reached_goal = true;
  agent.metrics.navigation_duration = agent.goal_time - start_time_;
  agent.metrics.mean_velocity = agent.metrics.navigation_duration > 0.0
                                    ? agent.metrics.path_length / agent.metrics.navigation_duration
                                    : kNaN;
}

void RunMetricsRecorder::record_obstacles(std::size_t index, const IntervalEnds& ends) {
  AgentRecord& agent = agents_[index];
  const Trajectory& motion = ends.motions[index];
  const double t0 = ends.t0;
  const double t1 = ends.t1;
  const std::size_t count = ends.obstacle_count();
  agent.touching.resize(count, 0);
  agent.touching_box.resize(static_world_.boxes.size(), 0);
  std::vector<detail::TimeInterval> pair_contacts;
  std::vector<detail::TimeInterval> all_contacts;
  for (std::size_t j = 0; j < count; ++j) {
    const detail::RelativeMotion relative = [&ends, index, j](double t) {
      const IntervalEnds::AgentState self = ends.agent(index, t);
      const ObstacleTruth truth = ends.obstacle(j, t);
      return detail::RelativeState{self.position - truth.position, self.velocity - truth.velocity};
    };
    const ObstacleTruth& at_start = ends.obstacles_at_t0[j];
    const detail::ContactShape shape{at_start.half_extent, agent.setup.radius};
    const detail::ScanMinima minima{&agent.metrics.min_obstacle_separation,
                                    &agent.metrics.min_obstacle_clearance};
    scan_pair(relative, shape, t0, t1, minima, pair_contacts, [&] {
      return "agent '" + agent.setup.name + "' and obstacle " + std::to_string(at_start.id);
    });
    agent.metrics.obstacle_collisions +=
        detail::new_contacts(pair_contacts, t0, agent.touching[j] != 0);
    agent.touching[j] = !pair_contacts.empty() && pair_contacts.back().end >= t1;
    all_contacts.insert(all_contacts.end(), pair_contacts.begin(), pair_contacts.end());
  }
  for (std::size_t k = 0; k < static_world_.boxes.size(); ++k) {
    const AxisAlignedBox& box = static_world_.boxes[k];
    const detail::RelativeMotion relative = [&motion, &box](double t) {
      return detail::RelativeState{motion.position(t) - box.center, motion.derivative(t, 1)};
    };
    const detail::ScanMinima minima{nullptr, &agent.metrics.min_obstacle_clearance};
    scan_pair(relative, {box.half_extent, agent.setup.radius}, t0, t1, minima, pair_contacts, [&] {
      return "agent '" + agent.setup.name + "' and static box " + std::to_string(k);
    });
    agent.metrics.obstacle_collisions +=
        detail::new_contacts(pair_contacts, t0, agent.touching_box[k] != 0);
    agent.touching_box[k] = !pair_contacts.empty() && pair_contacts.back().end >= t1;
    all_contacts.insert(all_contacts.end(), pair_contacts.begin(), pair_contacts.end());
  }
  agent.metrics.time_in_collision += detail::union_length(std::move(all_contacts));
}

void RunMetricsRecorder::record_bounds(AgentRecord& agent, const Trajectory& motion, double t0,
                                       double t1) {
  const WorldBounds& bounds = static_world_.bounds;
  std::vector<detail::TimeInterval> face_contacts;
  std::vector<detail::TimeInterval> outside;
  for (int axis = 0; axis < 3; ++axis)
    for (const auto& [face, side] : {std::pair<double, double>{bounds.min[axis], 1.0},
                                     std::pair<double, double>{bounds.max[axis], -1.0}}) {
      if (!std::isfinite(face)) continue;
      Vec3 depth = Vec3::Zero();
      depth[axis] = kHalfSpaceDepth;
      scan_pair(beyond_face(motion, axis, face, side), {depth, agent.setup.radius}, t0, t1, {},
                face_contacts, [&] {
                  return "agent '" + agent.setup.name + "' and the world's bounds on axis " +
                         std::to_string(axis);
                });
      outside.insert(outside.end(), face_contacts.begin(), face_contacts.end());
    }
  const std::vector<detail::TimeInterval> exits = detail::merged_intervals(std::move(outside));
  agent.metrics.bounds_exits += detail::new_contacts(exits, t0, agent.outside);
  agent.outside = !exits.empty() && exits.back().end >= t1;
}

void RunMetricsRecorder::record_agent_pairs(const IntervalEnds& ends) {
  std::vector<detail::SweptAgent> swept;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const IntervalEnds::AgentState& start = ends.agents_at_t0[i];
    const IntervalEnds::AgentState& end = ends.agents_at_t1[i];
    swept.push_back({start.position,
                     detail::motion_reach(start.position, start.velocity, end.position,
                                          end.velocity, ends.t1 - ends.t0),
                     agents_[i].setup.radius, agents_[i].metrics.min_agent_separation});
  }
  for (const auto& [first, second] : detail::near_agent_pairs(swept))
    record_agent_pair(first, second, ends);
}

void RunMetricsRecorder::record_agent_pair(std::size_t first, std::size_t second,
                                           const IntervalEnds& ends) {
  const detail::RelativeMotion relative = [&ends, first, second](double t) {
    const IntervalEnds::AgentState a = ends.agent(first, t);
    const IntervalEnds::AgentState b = ends.agent(second, t);
    return detail::RelativeState{a.position - b.position, a.velocity - b.velocity};
  };
  AgentRecord& a = agents_[first];
  AgentRecord& b = agents_[second];
  const double contact_distance = a.setup.radius + b.setup.radius;
  // The scan refines where the pair could set a new closest approach for either agent; what it
  // samples below that bound is the pair's own separation, which then lowers both agents' minima.
  const double could_lower =
      std::max(a.metrics.min_agent_separation, b.metrics.min_agent_separation);
  double closest = could_lower;
  std::vector<detail::TimeInterval> contacts;
  scan_pair(relative, {Vec3::Zero(), contact_distance}, ends.t0, ends.t1, {&closest, nullptr},
            contacts, [&] { return "agents '" + a.setup.name + "' and '" + b.setup.name + "'"; });
  const std::pair<std::size_t, std::size_t> key{first, second};
  const bool was_touching = touching_pairs_.count(key) != 0;
  const int fresh = detail::new_contacts(contacts, ends.t0, was_touching);
  if (!contacts.empty() && contacts.back().end >= ends.t1)
    touching_pairs_.insert(key);
  else
    touching_pairs_.erase(key);
  for (AgentRecord* agent : {&a, &b}) {
    agent->metrics.agent_collisions += fresh;
    if (closest < could_lower)
      agent->metrics.min_agent_separation = std::min(agent->metrics.min_agent_separation, closest);
  }
}

void RunMetricsRecorder::record_forecasts(const std::vector<Forecast>& forecasts,
                                          const GroundTruth& world) {
  for (const Forecast& forecast : forecasts) {
    const std::optional<std::size_t> index = world.index_of(forecast.obstacle);
    if (forecast.means.empty() || !(forecast.step > 0.0) || !std::isfinite(forecast.start_time) ||
        !index) {
      ++unscored_forecasts_;
      continue;
    }
    const double horizon_end = forecast.end_time();
    for (std::size_t k = 0; k < lookaheads_.size(); ++k) {
      const double t = forecast.start_time + lookaheads_[k];
      if (t > horizon_end + kTimeSlack * (1.0 + std::abs(horizon_end))) continue;
      const Vec3 error = forecast.mean_at(t) - world.obstacle(*index, t).position;
      squared_error_sums_[k] += error.squaredNorm();
      ++error_samples_[k];
      const double distance = mahalanobis_distance(error, forecast.covariance_at(t));
      inside_1sigma_[k] += distance <= 1.0 ? 1 : 0;
      inside_2sigma_[k] += distance <= 2.0 ? 1 : 0;
    }
  }
}

void RunMetricsRecorder::record_replan(AgentIndex agent, double charged_latency,
                                       double compute_seconds, double cpu_seconds, bool committed) {
  AgentRecord& record = agents_[checked_agent(agent)];
  if (!(std::isfinite(charged_latency) && charged_latency >= 0.0))
    invalid("charged_latency must be finite and >= 0 s, got " + std::to_string(charged_latency));
  if (!(std::isfinite(compute_seconds) && compute_seconds >= 0.0))
    invalid("compute_seconds must be finite and >= 0 s, got " + std::to_string(compute_seconds));
  if (!(std::isfinite(cpu_seconds) && cpu_seconds >= 0.0))
    invalid("cpu_seconds must be finite and >= 0 s, got " + std::to_string(cpu_seconds));
  ++record.metrics.replans;
  ++(committed ? record.metrics.commits : record.metrics.replan_failures);
  record.charged_latency.push_back(charged_latency);
  record.compute_latency.push_back(compute_seconds);
  record.cpu_latency.push_back(cpu_seconds);
}

bool RunMetricsRecorder::reached_goal(AgentIndex agent) const {
  return agents_[checked_agent(agent)].metrics.reached_goal;
}

bool RunMetricsRecorder::all_reached_goal() const {
  return std::all_of(agents_.begin(), agents_.end(),
                     [](const AgentRecord& a) { return a.metrics.reached_goal; });
}

RunMetrics RunMetricsRecorder::finish(double end_time, bool timed_out,
                                      const TrackingCounts& tracking, std::uint64_t seed) const {
  if (!std::isfinite(end_time) || end_time < start_time_)
    invalid("end_time " + std::to_string(end_time) + " is not a finite time after start_time " +
            std::to_string(start_time_));
  RunMetrics run;
  run.seed = seed;
  run.duration = end_time - start_time_;
  run.timed_out = timed_out;
  run.tracking = tracking;
  run.success = true;
  for (const AgentRecord& record : agents_) {
    AgentMetrics metrics = record.metrics;
    metrics.success = metrics.reached_goal && metrics.obstacle_collisions == 0 &&
                      metrics.agent_collisions == 0 && metrics.bounds_exits == 0;
    metrics.replan_latency = LatencySummary::of(record.charged_latency);
    metrics.compute_latency = LatencySummary::of(record.compute_latency);
    metrics.compute_cpu_latency = LatencySummary::of(record.cpu_latency);
    run.success = run.success && metrics.success;
    run.agents.push_back(std::move(metrics));
  }
  run.forecast.lookahead = lookaheads_;
  run.forecast.unscored = unscored_forecasts_;
  for (std::size_t k = 0; k < lookaheads_.size(); ++k) {
    const std::size_t n = error_samples_[k];
    run.forecast.samples.push_back(n);
    const double count = static_cast<double>(n);
    run.forecast.rmse.push_back(n == 0 ? kNaN : std::sqrt(squared_error_sums_[k] / count));
    run.forecast.coverage_1sigma.push_back(n == 0 ? kNaN
                                                  : static_cast<double>(inside_1sigma_[k]) / count);
    run.forecast.coverage_2sigma.push_back(n == 0 ? kNaN
                                                  : static_cast<double>(inside_2sigma_[k]) / count);
  }
  return run;
}

}  // namespace foresight
