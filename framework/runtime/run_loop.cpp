#include "runtime/run_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include "comm/comm_bus.hpp"
#include "foresight/commit_check.hpp"
#include "loader/boundary.hpp"
#include "metrics/run_metrics_recorder.hpp"
#include "runtime/clock.hpp"
#include "runtime/cpu_time.hpp"
#include "runtime/final_approach.hpp"
#include "runtime/input_digest.hpp"
#include "runtime/plan_workers.hpp"
#include "runtime/seeds.hpp"
#include "tracking/track_manager.hpp"

namespace foresight {
namespace {

/// A plan whose result becomes available at commit_time: then published and validated, and
/// either committed or refused at once, or (with a delay check) validated again at each of
/// recheck_times and committed or refused at the last.
struct PendingPlan {
  double started = 0.0;
  double commit_time = 0.0;
  double charged_latency = 0.0;
  double compute_seconds = 0.0;  ///< wall time of plan()
  double cpu_seconds = 0.0;      ///< CPU time of the thread that ran plan()
  bool computed = false;         ///< `result` is in: taken back from the planning threads
  PlanResult result;
  std::vector<SharedTrajectory> arrived;  ///< received while the plan was in flight
  bool published = false;                 ///< broadcast as not committed; in its delay check
  std::vector<double> recheck_times;      ///< the delay check's validate() instants, on the grid
  std::size_t next_recheck = 0;

  /// When the host must next act on this plan.
  double due() const { return published ? recheck_times[next_recheck] : commit_time; }
  /// When it is committed if nothing refuses it.
  double final_time() const { return recheck_times.empty() ? commit_time : recheck_times.back(); }
};

/// What a planning thread hands back for one plan() call.
struct PlanOutput {
  PlanResult result;
  double wall_seconds = 0.0;
  double cpu_seconds = 0.0;
};

struct AgentRun {
  AgentRun(const AgentSpec& agent_spec, AgentPlugins& agent_plugins)
      : spec(agent_spec),
        plugins(agent_plugins),
        tracks(agent_plugins.predictor.plugin,
               {agent_spec.perception_range, agent_spec.grace_period}),
        committed(Trajectory::hold(0.0, agent_spec.start)),
        flown(committed) {}

  const AgentSpec& spec;
  AgentPlugins& plugins;
  TrackManager tracks;
  Trajectory committed;  ///< from about now on
  Trajectory flown;      ///< every committed piece as spliced together
  double next_replan = 0.0;
  std::optional<PendingPlan> pending;
  PlanningProblem problem;  ///< reused across replans; the planning thread's while a plan runs
  PlanOutput plan_output;   ///< written by the planning thread, read once its job has finished
  std::map<AgentIndex, SharedTrajectory> committed_of_others;
  std::map<AgentIndex, SharedTrajectory> candidates_of_others;
  double last_compute_seconds = 0.0;
  ReplanTally tally;
  /// planning.final_approach: from when the agent's flight rests at its goal (once its approach is
  /// committed), and when to try the approach again after a refusal.
  std::optional<double> rests_at_goal;
  double next_approach = 0.0;
};

/// `text` with every number (sign, digits, decimals, exponent) as '#', so that reasons differing
/// only in their numbers group.
std::string number_shape(const std::string& text) {
  const auto digit = [&text](std::size_t i) {
    return i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) != 0;
  };
  const auto sign = [&text](std::size_t i) {
    return i < text.size() && (text[i] == '-' || text[i] == '+');
  };
  std::string shape;
  for (std::size_t i = 0; i < text.size();) {
    const bool signed_number =
        sign(i) && digit(i + 1) &&
        (i == 0 || std::isalnum(static_cast<unsigned char>(text[i - 1])) == 0);
    if (!digit(i) && !signed_number) {
      shape += text[i++];
      continue;
    }
    shape += '#';
    i += signed_number ? 1 : 0;
    while (digit(i) || text[i] == '.' ||
           ((text[i] == 'e' || text[i] == 'E') && (digit(i + 1) || (sign(i + 1) && digit(i + 2)))))
      i += (text[i] == 'e' || text[i] == 'E') && sign(i + 1) ? 2 : 1;
  }
  return shape;
}

AgentState state_on(const Trajectory& trajectory, AgentIndex agent, double t) {
  const TrajectoryPoint point = trajectory.at(t);
  AgentState state;
  state.agent = agent;
  state.time = t;
  state.position = point.position;
  state.velocity = point.velocity;
  state.acceleration = point.acceleration;
  state.yaw = point.yaw;
  return state;
}

class RunLoop {
 public:
  RunLoop(Pipeline& pipeline, const RunControls& controls)
      : pipeline_(pipeline),
        controls_(controls),
        spec_(pipeline.spec),
        step_(spec_.clock.step),
        clock_(make_clock(spec_.clock)),
        comm_(spec_.agents.size(), comm_options(spec_.comm), derive_seed(pipeline.seed, "comm")),
        metrics_(metrics_setup(spec_), spec_.metrics.lookaheads, 0.0,
                 StaticWorld{pipeline.static_boxes, world_bounds(spec_)}),
        workers_(controls.threads, spec_.agents.size()) {
    agents_.reserve(spec_.agents.size());
    for (std::size_t i = 0; i < spec_.agents.size(); ++i)
      agents_.emplace_back(spec_.agents[i], pipeline.agents[i]);
    if (spec_.planning.replan_phase == PlanningSpec::Phase::staggered) stagger_first_replans();
    for (const AgentRun& agent : agents_) motions_.push_back(agent.committed);
  }

  RunMetrics run() {
    try {
      return run_steps();
    } catch (...) {
      // Plans still running use the agents' planners: they end before the pipeline winds down.
      workers_.finish_all_quietly();
      throw;
    }
  }

  /// The metrics up to the moment the run stopped, for the outputs' abort_run() (never a success).
  RunMetrics metrics_so_far() const {
    RunMetrics metrics = metrics_.finish(now_, false, tracking_counts(), pipeline_.seed);
    metrics.success = false;
    return metrics;
  }

  std::vector<ReplanTally> tallies() const {
    std::vector<ReplanTally> tallies;
    for (const AgentRun& agent : agents_) tallies.push_back(agent.tally);
    return tallies;
  }

 private:
  RunMetrics run_steps() {
    std::uint64_t* const input_digest = controls_.input_digest;
    digest_ = input_digest != nullptr ? &digest_storage_ : nullptr;
    if (digest_ != nullptr && pipeline_.world)
      digest_->add_world(*pipeline_.world, pipeline_.static_boxes, spec_.clock.max_duration);
    begin();
    const std::int64_t last_step = run_step_count(spec_.clock);
    bool timed_out = false;
    double t = 0.0;
    for (std::int64_t k = 0;; ++k) {
      t = static_cast<double>(k) * step_;
      now_ = t;
      clock_->wait_until(t);
      stop_if_asked(t);
      try {
        process_instant(t);
        if (metrics_.all_reached_goal() && flights_over(t)) break;
        if (k >= last_step) {
          timed_out = !metrics_.all_reached_goal();
          break;
        }
        metrics_.record_interval(t, t + step_, motions_, pipeline_.world.get());
      } catch (const WorldEvaluationError& error) {
        throw world_error(error.failure());
      } catch (const PluginError&) {
        // A plugin that asked the world (sim_mocap, oracle) failed because the world did.
        if (pipeline_.world && pipeline_.world->first_failure())
          throw world_error(*pipeline_.world->first_failure());
        throw;
      }
    }
    // A plan still in flight is never committed, but a crash inside it is still the run's end.
    for (std::size_t i = 0; i < agents_.size(); ++i) workers_.finish(i);
    if (input_digest != nullptr) *input_digest = digest_storage_.value();
    return finish(t, timed_out);
  }

  /// limits.max_measurements, for a sensing source that does not check it in configure().
  void check_measurement_count(double t) {
    measurements_delivered_ += static_cast<std::int64_t>(measurements_.size());
    const std::int64_t limit = spec_.limits.max_measurements;
    if (measurements_delivered_ > limit)
      throw PluginError(fmt::format(
          "{} delivered {} measurements by t = {} s, more than limits.max_measurements ({})",
          pipeline_.sensing.who, measurements_delivered_, t, limit));
  }

  /// limits.max_forecast_samples, for a predictor that does not check it in configure().
  void check_forecast_sizes(const AgentRun& agent, const std::vector<Forecast>& forecasts) const {
    const std::int64_t limit = spec_.limits.max_forecast_samples;
    for (const Forecast& forecast : forecasts)
      if (static_cast<std::int64_t>(forecast.means.size()) > limit)
        throw PluginError(fmt::format(
            "{} made a forecast of {} points for obstacle {}, more than "
            "limits.max_forecast_samples ({})",
            agent.plugins.predictor.who, forecast.means.size(), forecast.obstacle, limit));
  }

  RunError world_error(const WorldFailure& failure) const {
    return RunError(format_diagnostic(
        {obstacle_location(spec_, failure.index, failure.axis), describe_world_failure(failure)}));
  }
  void stop_if_asked(double t) const {
    if (controls_.stop_signal == nullptr) return;
    const int signal = controls_.stop_signal->load();
    if (signal == 0) return;
    const char* name = ::strsignal(signal);
    throw RunInterrupted(fmt::format("stopped by signal {} ({}) at t = {:.3f} s", signal,
                                     name != nullptr ? name : "unknown", t));
  }

  /// plan()'s deadline. A run on the simulated clock with fixed latency gives none unless the
  /// pipeline asks (planning.budget_in_sim): there a wall-clock deadline would make the result
  /// depend on how fast the machine is (a replan cut short under valgrind), and nothing else does.
  Deadline plan_deadline() const {
    const bool machine_independent = spec_.clock.mode == ClockSpec::Mode::sim &&
                                     spec_.planning.latency == PlanningSpec::Latency::fixed;
    if (machine_independent && !spec_.planning.budget_in_sim) return Deadline::never();
    return Deadline::in_seconds(spec_.planning.budget);
  }

  /// The world's bounds as the referee reads them and the planners are told: the floor, and the
  /// box when there is one.
  static WorldBounds world_bounds(const PipelineSpec& spec) {
    WorldBounds bounds;
    if (!spec.world) return bounds;
    const BoundsSpec& given = spec.world->bounds;
    if (given.floor) bounds.min.z() = *given.floor;
    if (given.min && given.max) {
      bounds.min = bounds.min.cwiseMax(*given.min);
      bounds.max = *given.max;
    }
    return bounds;
  }

  static CommOptions comm_options(const CommSpec& comm) {
    CommOptions options;
    options.delay = comm.delay;
    options.delay_jitter = comm.delay_jitter;
    options.drop_rate = comm.drop_rate;
    options.clock_offsets = comm.clock_offsets;
    if (comm.range) options.range = *comm.range;
    return options;
  }

  static std::vector<AgentMetricsSetup> metrics_setup(const PipelineSpec& spec) {
    std::vector<AgentMetricsSetup> setup;
    for (const AgentSpec& agent : spec.agents)
      setup.push_back({agent.name, agent.radius, agent.goal, agent.goal_tolerance});
    return setup;
  }

  /// Agent i of N first replans at i/N of its replan period (on the step grid).
  void stagger_first_replans() {
    const double count = static_cast<double>(agents_.size());
    for (std::size_t i = 0; i < agents_.size(); ++i)
      agents_[i].next_replan =
          on_grid(agents_[i].spec.replan_period * static_cast<double>(i) / count);
  }

  void begin() {
    RunInfo info;
    info.seed = pipeline_.seed;
    info.config_path = spec_.path;
    info.step = step_;
    for (const AgentSpec& agent : spec_.agents)
      info.agents.push_back(
          {agent.name, agent.radius, agent.start, agent.goal, agent.predictor, agent.planner});
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "begin_run()", [&] { output.plugin->begin_run(info); });
    place_agents(0.0);
    for (std::size_t i = 0; i < agents_.size(); ++i)
      broadcast(static_cast<AgentIndex>(i), agents_[i].committed, true, 0.0);
  }

  /// Tells a range-limited comm bus where the agents are at t.
  void place_agents(double t) {
    if (!comm_.range_limited()) return;
    agent_positions_.clear();
    for (const AgentRun& agent : agents_) agent_positions_.push_back(agent.committed.position(t));
    comm_.place_agents(agent_positions_);
  }

  void process_instant(double t) {
    place_agents(t);
    measurements_.clear();
    updates_.clear();
    // Outputs get every track update with its estimate; without outputs nobody reads them.
    std::vector<TrackUpdate>* updates = pipeline_.outputs.empty() ? nullptr : &updates_;
    call_plugin(pipeline_.sensing.who, "poll()",
                [&] { pipeline_.sensing.plugin->poll(t, measurements_); });
    check_measurement_count(t);
    if (digest_ != nullptr && t <= kSensingDigestSeconds + kTimeEpsilon)
      digest_->add_measurements(measurements_);
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      AgentRun& agent = agents_[i];
      receive(static_cast<AgentIndex>(i), agent, t);
      const Vec3 position = agent.committed.position(t);
      const std::size_t first = updates_.size();
      call_plugin(agent.plugins.predictor.who, "a track update",
                  [&] { agent.tracks.process(measurements_, position, t, updates); });
      for (std::size_t u = first; u < updates_.size(); ++u)
        updates_[u].agent = static_cast<AgentIndex>(i);
    }
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      AgentRun& agent = agents_[i];
      if (agent.pending && agent.pending->due() <= t + kTimeEpsilon)
        advance(static_cast<AgentIndex>(i), agent, t);
      if (!agent.pending && !metrics_.reached_goal(static_cast<AgentIndex>(i)) &&
          t >= agent.next_replan - kTimeEpsilon)
        replan(static_cast<AgentIndex>(i), agent, t);
      if (spec_.planning.final_approach && !agent.pending && !agent.rests_at_goal &&
          metrics_.reached_goal(static_cast<AgentIndex>(i)) &&
          t >= agent.next_approach - kTimeEpsilon)
        approach_goal(static_cast<AgentIndex>(i), agent, t);
    }
    commit_measured_plans(t);
    emit_step(t);
  }

  void receive(AgentIndex index, AgentRun& agent, double t) {
    for (SharedTrajectory& message : comm_.deliver(index, t)) {
      if (agent.pending) agent.pending->arrived.push_back(message);
      if (message.committed) {
        agent.candidates_of_others.erase(message.agent);
        agent.committed_of_others[message.agent] = std::move(message);
      } else {
        agent.candidates_of_others[message.agent] = std::move(message);
      }
    }
  }

  void replan(AgentIndex index, AgentRun& agent, double t) {
    const bool fixed = spec_.planning.latency == PlanningSpec::Latency::fixed;
    // Measured latency is not known before planning: the planner is told the last replan's, at
    // least one step, and a plan that takes longer than that is refused as late.
    const double expected_latency =
        fixed ? spec_.planning.fixed_latency : std::max(agent.last_compute_seconds, step_);
    PlanningProblem& problem = agent.problem;
    problem.agent = index;
    problem.now = t;
    problem.earliest_start = on_grid(t + expected_latency);
    problem.state = state_on(agent.committed, index, t);
    problem.committed = agent.committed.without_past(t);
    problem.goal = agent.spec.goal;
    problem.radius = agent.spec.radius;
    gather_surroundings(agent, t);
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "on_forecasts()",
                  [&] { output.plugin->on_forecasts(t, index, problem.obstacles); });
    if (pipeline_.world) metrics_.record_forecasts(problem.obstacles, *pipeline_.world);

    PendingPlan pending;
    pending.started = t;
    agent.pending = std::move(pending);
    agent.next_replan = t + agent.spec.replan_period;
    workers_.start(static_cast<std::size_t>(index), [this, &agent] { compute_plan(agent); });
    if (!fixed) {
      // Its commit time is known once it has run; until then nothing is due.
      agent.pending->commit_time = std::numeric_limits<double>::infinity();
      measured_plans_.push_back(index);
      return;
    }
    agent.pending->charged_latency = spec_.planning.fixed_latency;
    agent.pending->commit_time = on_grid(t + agent.pending->charged_latency);
    if (agent.pending->commit_time <= t + kTimeEpsilon) advance(index, agent, t);
  }

  /// On a planning thread: plan() on the problem the loop prepared for the agent. It touches the
  /// agent's problem, planner and plan_output only, which the loop leaves alone until it takes the
  /// plan back (collect()).
  void compute_plan(AgentRun& agent) const {
    guard_this_thread();
    PlanOutput& output = agent.plan_output;
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    try {
      const Deadline deadline = plan_deadline();
      output.result = call_plugin(agent.plugins.planner.who, "plan()", [&] {
        return agent.plugins.planner.plugin->plan(agent.problem, deadline);
      });
    } catch (const PluginError& error) {
      output.result = PlanResult();
      output.result.status = PlanStatus::crash;
      output.result.message = error.what();
    }
    output.cpu_seconds = std::max(0.0, thread_cpu_seconds() - cpu_start);
    output.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }

  /// Takes the agent's pending plan back from the planning threads (waiting for it if it is still
  /// running); a crash inside plan() is rethrown here. With measured latency, its commit time is
  /// set now.
  void collect(AgentIndex index, AgentRun& agent) {
    PendingPlan& pending = *agent.pending;
    if (pending.computed) return;
    workers_.finish(static_cast<std::size_t>(index));
    pending.computed = true;
    pending.result = std::move(agent.plan_output.result);
    pending.compute_seconds = agent.plan_output.wall_seconds;
    pending.cpu_seconds = agent.plan_output.cpu_seconds;
    agent.last_compute_seconds = pending.compute_seconds;
    if (spec_.planning.latency == PlanningSpec::Latency::measured) {
      pending.charged_latency = pending.compute_seconds;
      pending.commit_time = on_grid(pending.started + pending.charged_latency);
    }
  }

  /// With measured latency, the plans in flight, in the agents' order: each that has run gets its
  /// commit time (its start plus its wall time, on the grid) and is committed at t if that is due.
  /// On the simulated clock the loop waits here for every plan started at t (they run at once), so
  /// a run is the same with any thread count. On the real-time clock it never waits: a plan still
  /// running is taken back at the first step after it returns, and meanwhile the loop keeps the
  /// other agents' replans and the outputs' streams going (with one planning thread a plan runs
  /// inside replan(), so a slow one still holds the loop up).
  void commit_measured_plans(double t) {
    const bool wait = spec_.clock.mode == ClockSpec::Mode::sim;
    std::vector<AgentIndex> running;
    for (const AgentIndex index : measured_plans_) {
      AgentRun& agent = agents_[static_cast<std::size_t>(index)];
      if (!wait && !workers_.has_run(static_cast<std::size_t>(index))) {
        running.push_back(index);
        continue;
      }
      collect(index, agent);
      // Taken back late (the loop polls once a step), it commits now, never in the past.
      if (!wait) agent.pending->commit_time = std::max(agent.pending->commit_time, t);
      if (agent.pending->commit_time <= t + kTimeEpsilon) advance(index, agent, t);
    }
    measured_plans_ = std::move(running);
  }

  /// What agent.problem holds of the agent's surroundings at t: forecasts of every track, the
  /// other agents' latest trajectories, the static boxes and the world's bounds.
  void gather_surroundings(AgentRun& agent, double t) {
    PlanningProblem& problem = agent.problem;
    call_plugin(agent.plugins.predictor.who, "forecast()",
                [&] { agent.tracks.forecasts(t, problem.obstacles); });
    check_forecast_sizes(agent, problem.obstacles);
    problem.others.clear();
    for (const auto& [sender, message] : agent.committed_of_others)
      problem.others.push_back(message);
    for (const auto& [sender, message] : agent.candidates_of_others)
      problem.others.push_back(message);
    problem.static_boxes = pipeline_.static_boxes;
    problem.bounds = metrics_.static_world().bounds;
  }

  /// planning.final_approach (runtime/final_approach.hpp): the flight of an agent that has passed
  /// its goal test, with no plan pending, is ended at its goal at rest by an approach from its
  /// state now, committed and broadcast as a plan is; a refused approach is tried again a replan
  /// period later. Each attempt reaches the outputs as a plan made and settled at t. It runs on the
  /// loop's thread: with no plan pending, no planning thread holds the agent's problem or planner
  /// (a plan is pending from its start until settle(), which takes it back first).
  void approach_goal(AgentIndex index, AgentRun& agent, double t) {
    PlanningProblem& problem = agent.problem;
    problem.agent = index;
    problem.now = t;
    problem.earliest_start = t;
    problem.state = state_on(agent.committed, index, t);
    problem.committed = agent.committed.without_past(t);
    problem.goal = agent.spec.goal;
    problem.radius = agent.spec.radius;
    gather_surroundings(agent, t);
    const FinalApproach approach =
        plan_final_approach(problem, *spec_.planning.final_approach, step_);
    PlanRecord record;
    record.time = t;
    record.agent = index;
    record.commit_time = t;
    record.committed = approach.refusal.empty();
    if (record.committed) {
      commit(index, agent, approach.trajectory, t);
      agent.rests_at_goal = approach.trajectory.end_time();
      record.status = PlanStatus::exact;
      record.trajectory = approach.trajectory;
    } else {
      agent.next_approach = t + agent.spec.replan_period;
      record.status = PlanStatus::infeasible;
      record.reason = "final approach: " + approach.refusal;
    }
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "on_plan()", [&] { output.plugin->on_plan(record); });
  }

  /// Whether the run may end at t once every agent has passed its goal test: at once without a
  /// final approach; with one, when every agent's flight rests at its goal.
  bool flights_over(double t) const {
    if (!spec_.planning.final_approach) return true;
    return std::all_of(agents_.begin(), agents_.end(), [t](const AgentRun& agent) {
      return agent.rests_at_goal && t >= *agent.rests_at_goal - kTimeEpsilon;
    });
  }

  /// The second phase of the commit at the plan's commit time (publish, validate) and at each of
  /// its delay check's instants (validate again); the plan is settled at the first refusal or
  /// after the last validation.
  void advance(AgentIndex index, AgentRun& agent, double t) {
    // Commits of other agents earlier in this same instant have been broadcast by now: deliver
    // them first, so that two agents never both validate against each other's old trajectories.
    receive(index, agent, t);
    collect(index, agent);
    PendingPlan& pending = *agent.pending;
    const PlanResult& result = pending.result;
    std::string refusal;
    if (!pending.published) {
      refusal = publication_refusal(result);
      if (refusal.empty()) {
        broadcast(index, result.trajectory, false, t);
        pending.published = true;
        pending.recheck_times = recheck_times(result.delay_check, t);
        refusal = validation_refusal(agent, result.trajectory, pending.arrived);
      }
    } else {
      ++pending.next_recheck;
      refusal = validation_refusal(agent, result.trajectory, pending.arrived);
    }
    if (refusal.empty() && pending.next_recheck < pending.recheck_times.size()) return;
    settle(index, agent, t, refusal);
  }

  static std::string publication_refusal(const PlanResult& result) {
    if (!has_solution(result.status))
      return std::string("no solution (") + to_string(result.status) + ")" +
             (result.message.empty() ? "" : ": " + result.message);
    const DelayCheck& check = result.delay_check;
    if (!(std::isfinite(check.duration) && check.duration >= 0.0) ||
        (check.duration > 0.0 && check.rechecks < 1))
      return fmt::format(
          "the planner asked for an invalid delay check (duration {} s, {} rechecks; allowed: a "
          "finite duration >= 0, and at least one recheck when it is > 0)",
          check.duration, check.rechecks);
    return {};
  }

  /// The delay check's instants after publication at t: `rechecks` evenly spaced over its
  /// duration, the last at its end, each on the step grid (instants that round to the same step
  /// are one).
  std::vector<double> recheck_times(const DelayCheck& check, double t) const {
    std::vector<double> times;
    if (check.duration <= 0.0) return times;
    for (int k = 1; k <= check.rechecks; ++k)
      times.push_back(on_grid(t + check.duration * static_cast<double>(k) /
                                      static_cast<double>(check.rechecks)));
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
  }

  /// Commits the pending plan unless `refusal` (or the host's own commit check) says no, then
  /// records it.
  void settle(AgentIndex index, AgentRun& agent, double t, std::string refusal) {
    PendingPlan pending = std::move(*agent.pending);
    agent.pending.reset();
    const PlanResult& result = pending.result;
    const double commit_time = pending.final_time();
    if (refusal.empty()) refusal = commit_refusal(agent.committed, result.trajectory, commit_time);
    if (refusal.empty()) commit(index, agent, result.trajectory, t);
    metrics_.record_replan(index, pending.charged_latency, pending.compute_seconds,
                           pending.cpu_seconds, refusal.empty());
    agent.tally.add(refusal);
    PlanRecord record;
    record.time = pending.started;
    record.agent = index;
    record.status = result.status;
    record.committed = refusal.empty();
    record.commit_time = commit_time;
    record.reason = refusal;
    record.trajectory = result.trajectory;
    record.geometry = result.geometry;
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "on_plan()", [&] { output.plugin->on_plan(record); });
  }

  /// Splices `trajectory` (checked) into the agent's committed and flown trajectories at its start
  /// and broadcasts the committed one at t.
  void commit(AgentIndex index, AgentRun& agent, const Trajectory& trajectory, double t) {
    const double start = trajectory.start_time();
    agent.committed = agent.committed.without_past(t).spliced(start, trajectory);
    agent.flown = agent.flown.spliced(start, trajectory);
    motions_[static_cast<std::size_t>(index)] = agent.committed;
    broadcast(index, agent.committed, true, t);
  }

  std::string validation_refusal(AgentRun& agent, const Trajectory& candidate,
                                 const std::vector<SharedTrajectory>& arrived) {
    try {
      const Validation validation = call_plugin(agent.plugins.planner.who, "validate()", [&] {
        return agent.plugins.planner.plugin->validate(agent.problem, candidate, arrived);
      });
      return validation.accepted ? std::string()
                                 : "rejected by the planner's validation: " + validation.reason;
    } catch (const PluginError& error) {
      return std::string("validation failed: ") + error.what();
    }
  }

  void broadcast(AgentIndex index, const Trajectory& trajectory, bool committed, double t) {
    SharedTrajectory message;
    message.agent = index;
    message.radius = spec_.agents[static_cast<std::size_t>(index)].radius;
    message.trajectory = trajectory;
    message.committed = committed;
    message.sent_time = t;
    comm_.broadcast(message);
  }

  void emit_step(double t) {
    if (pipeline_.outputs.empty()) return;
    StepRecord record;
    record.time = t;
    for (std::size_t i = 0; i < agents_.size(); ++i)
      record.agents.push_back(state_on(agents_[i].committed, static_cast<AgentIndex>(i), t));
    if (pipeline_.world)
      for (std::size_t j = 0; j < pipeline_.world->obstacle_count(); ++j)
        record.obstacles.push_back(pipeline_.world->obstacle(j, t));
    record.measurements = measurements_;
    record.updates = updates_;
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "on_step()", [&] { output.plugin->on_step(record); });
  }

  TrackingCounts tracking_counts() const {
    TrackingCounts tracking;
    for (const AgentRun& agent : agents_) {
      const TrackingCounts& c = agent.tracks.counts();
      tracking.measurements += c.measurements;
      tracking.accepted += c.accepted;
      tracking.reinitialised += c.reinitialised;
      tracking.rejected_invalid += c.rejected_invalid;
      tracking.rejected_outlier += c.rejected_outlier;
      tracking.rejected_out_of_order += c.rejected_out_of_order;
      tracking.tracks_created += c.tracks_created;
      tracking.tracks_dropped += c.tracks_dropped;
    }
    return tracking;
  }

  RunMetrics finish(double t, bool timed_out) {
    RunMetrics metrics = metrics_.finish(t, timed_out, tracking_counts(), pipeline_.seed);
    for (auto& output : pipeline_.outputs)
      call_plugin(output.who, "end_run()", [&] { output.plugin->end_run(metrics); });
    return metrics;
  }

  /// The first step time at or after t.
  double on_grid(double t) const { return std::ceil(t / step_ - 1e-9) * step_; }

  static constexpr double kTimeEpsilon = 1e-9;

  Pipeline& pipeline_;
  const RunControls& controls_;
  const PipelineSpec& spec_;
  const double step_;
  std::unique_ptr<Clock> clock_;
  CommBus comm_;
  std::vector<Vec3> agent_positions_;  ///< place_agents()'s, kept for its storage
  RunMetricsRecorder metrics_;
  std::vector<AgentRun> agents_;
  std::vector<Trajectory> motions_;  ///< each agent's committed trajectory, for the metrics
  std::vector<Measurement> measurements_;
  std::int64_t measurements_delivered_ = 0;
  std::vector<TrackUpdate> updates_;        ///< this step's, for the outputs
  double now_ = 0.0;                        ///< the step being processed
  std::vector<AgentIndex> measured_plans_;  ///< in flight, with measured latency, in start order
  InputDigest digest_storage_;
  InputDigest* digest_ = nullptr;  ///< null when nobody asked for the digest
  /// Last, so that it is destroyed first: its running jobs use the members above.
  PlanWorkers workers_;
};

/// What stopped the run, from the exception in flight (for abort_run()).
std::string failure_reason() {
  try {
    throw;
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "an exception of unknown type";
  }
}

/// The run stopped before its end: every output saves what it has, marked incomplete; then the
/// pipeline is wound down. Failures on the way are dropped: the run's own failure is the one
/// worth reporting.
void abort_run(Pipeline& pipeline, const RunMetrics& so_far, const std::string& reason,
               bool active) {
  for (auto& output : pipeline.outputs) {
    try {
      call_plugin(output.who, "abort_run()", [&] { output.plugin->abort_run(so_far, reason); });
    } catch (const std::exception&) {
    }
  }
  try {
    if (active) pipeline.deactivate();
  } catch (const std::exception&) {
  }
  try {
    pipeline.cleanup();
  } catch (const std::exception&) {
  }
}

}  // namespace

void ReplanTally::add(const std::string& reason) {
  ++replans;
  if (reason.empty()) return;
  ++not_committed;
  const std::string shape = number_shape(reason);
  for (Reason& known : reasons)
    if (known.shape == shape) {
      ++known.count;
      return;
    }
  if (reasons.size() < kReasonsKept)
    reasons.push_back({reason, shape, 1});
  else
    ++other;
}

RunMetrics run_pipeline(Pipeline& pipeline, const RunControls& controls) {
  RunMetrics empty;
  empty.seed = pipeline.seed;
  try {
    pipeline.activate();
  } catch (...) {
    abort_run(pipeline, empty, failure_reason(), false);
    throw;
  }
  std::optional<RunLoop> loop;
  try {
    loop.emplace(pipeline, controls);
    RunMetrics metrics = loop->run();
    if (controls.tallies != nullptr) *controls.tallies = loop->tallies();
    pipeline.deactivate();
    pipeline.cleanup();
    return metrics;
  } catch (...) {
    const std::string reason = failure_reason();
    RunMetrics so_far = empty;
    if (loop) {
      if (controls.tallies != nullptr) *controls.tallies = loop->tallies();
      try {
        so_far = loop->metrics_so_far();
      } catch (const std::exception&) {
        // No metrics to give (the recorder itself failed): the outputs get the reason only.
      }
    }
    abort_run(pipeline, so_far, reason, true);
    throw;
  }
}

}  // namespace foresight
