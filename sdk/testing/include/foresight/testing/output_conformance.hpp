// Output conformance: the contract of output.hpp checked on an output plugin, for plugin authors
// to run from their own GoogleTest suites.
//
//   TEST(MyOutput, Conforms) {
//     my::MyOutput output;
//     foresight::testing::expect_output_conforms(output);
//   }
//
// Over two lifecycle cycles (configure, activate, a whole run, deactivate, cleanup) it feeds the
// output a two-agent run as the host would: begin_run, `steps` steps with agent and obstacle truth,
// measurements and track updates, forecasts, plans that were committed, refused (late) and had no
// solution (an empty trajectory), and end_run with metrics holding the values the host writes for
// "none" (NaN navigation time, infinite separation). It checks that no call throws, and, for a
// deterministic output, that both cycles leave the same files, byte for byte, in the run's
// output directory (a fresh temporary directory unless the context names one). Failures go
// through GoogleTest and name the call concerned.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/minimum_jerk.hpp"
#include "foresight/output.hpp"
#include "foresight/testing/planning_problems.hpp"
#include "foresight/testing/plugin_checks.hpp"

namespace foresight::testing {

struct OutputConformanceOptions {
  /// Parameter values given to the plugin; resolve() fills in the defaults of the rest.
  std::map<std::string, ParamValue> params;
  /// Handed to configure(). An empty output_directory is replaced by a fresh temporary directory
  /// (removed afterwards); a logger is supplied when it has none.
  PluginContext context;
  int steps = 40;
  double step = 0.05;               ///< s between steps
  bool deterministic_files = true;  ///< both cycles must leave the same files
};

namespace detail::output_conformance {

/// The run the output is fed: two agents flying 4 m along x at 1 m apart, one obstacle.
struct Run {
  RunInfo info;
  std::vector<Trajectory> flights;
  std::vector<StepRecord> steps;
  RunMetrics metrics;
};

inline Run make_run(const OutputConformanceOptions& o) {
  Run run;
  run.info.seed = 1;
  run.info.config_path = "output_conformance.yaml";
  run.info.step = o.step;
  KinematicLimits limits;
  limits.max_speed = 2.0;
  limits.max_acceleration = 2.0;
  for (int i = 0; i < 2; ++i) {
    AgentDescription agent;
    agent.name = "uav" + std::to_string(i);
    agent.radius = 0.15;
    agent.start = Vec3(0.0, static_cast<double>(i), 1.0);
    agent.goal = agent.start + Vec3(4.0, 0.0, 0.0);
    agent.predictor = "predictor";
    agent.planner = "planner";
    run.info.agents.push_back(agent);
    TrajectoryPoint rest;
    rest.time = 0.1;
    rest.position = agent.start;
    run.flights.push_back(
        Trajectory::hold(0.0, agent.start).spliced(0.1, *flight_to_rest(rest, agent.goal, limits)));
  }
  for (int k = 0; k < o.steps; ++k) {
    StepRecord step;
    step.time = k * o.step;
    for (int i = 0; i < 2; ++i) {
      const TrajectoryPoint p = run.flights[static_cast<std::size_t>(i)].at(step.time);
      AgentState state;
      state.agent = i;
      state.time = step.time;
      state.position = p.position;
      state.velocity = p.velocity;
      state.acceleration = p.acceleration;
      step.agents.push_back(state);
    }
    ObstacleTruth obstacle;
    obstacle.id = 3;
    obstacle.position = Vec3(2.0, 3.0 - step.time, 1.0);
    obstacle.velocity = Vec3(0.0, -1.0, 0.0);
    obstacle.half_extent = Vec3::Constant(0.15);
    step.obstacles.push_back(obstacle);
    Measurement m;
    m.obstacle = obstacle.id;
    m.time = step.time;
    m.position = obstacle.position;
    m.covariance = 0.01 * Mat3::Identity();
    m.half_extent = obstacle.half_extent;
    step.measurements.push_back(m);
    TrackUpdate update;
    update.agent = 0;
    update.obstacle = obstacle.id;
    update.time = m.time;
    update.outcome.result = k % 7 == 3 ? UpdateResult::rejected_outlier : UpdateResult::accepted;
    update.outcome.nis = k == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.5 * k;
    update.estimate.time = m.time;
    update.estimate.state << m.position, obstacle.velocity;
    update.estimate.covariance = 0.01 * Mat6::Identity();
    step.updates.push_back(update);
    run.steps.push_back(step);
  }
  run.metrics.seed = 1;
  run.metrics.duration = o.steps * o.step;
  for (const AgentDescription& agent : run.info.agents) {
    AgentMetrics a;
    a.name = agent.name;
    a.replans = 3;
    a.replan_failures = 2;
    a.commits = 1;
    a.replan_latency = LatencySummary::of({0.1, 0.1, 0.1});
    a.compute_latency = LatencySummary::of({0.001, 0.002, 0.003});
    run.metrics.agents.push_back(a);  // not arrived: NaN navigation time, infinite separations
  }
  run.metrics.forecast.lookahead = {0.5, 1.0};
  run.metrics.forecast.rmse = {0.1, std::numeric_limits<double>::quiet_NaN()};
  run.metrics.forecast.samples = {10, 0};
  return run;
}

inline std::vector<PlanRecord> plans(const Run& run, double time, AgentIndex agent) {
  const Trajectory& flight = run.flights[static_cast<std::size_t>(agent)];
  PlanRecord committed;
  committed.time = time;
  committed.agent = agent;
  committed.status = PlanStatus::exact;
  committed.committed = true;
  committed.commit_time = 0.1;
  committed.trajectory = flight.after(0.1);
  PlanRecord late = committed;
  late.time = time + 0.5;
  late.status = PlanStatus::approximate;
  late.committed = false;
  late.commit_time = time + 0.6;
  late.reason =
      "late: the candidate starts at t = 0.1000 s, before it could be committed at t = "
      "0.6000 s";
  PlanRecord none;
  none.time = time + 1.0;
  none.agent = agent;
  none.status = PlanStatus::infeasible;
  none.commit_time = time + 1.1;
  none.reason = "no solution (infeasible): boxed in, with a comma";
  return {committed, late, none};
}

/// Calls `call` on the output; false (with a failure) when it threw.
inline bool call(const std::string& name, const std::function<void()>& call) {
  try {
    call();
    return true;
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << " threw: " << e.what();
  } catch (...) {
    ADD_FAILURE() << name << " threw an exception that is not a std::exception";
  }
  return false;
}

/// One whole run; false when a call threw.
inline bool feed(Output& output, const Run& run) {
  if (!call("begin_run()", [&] { output.begin_run(run.info); })) return false;
  for (std::size_t k = 0; k < run.steps.size(); ++k) {
    const StepRecord& step = run.steps[k];
    const std::string at = " at t = " + std::to_string(step.time) + " s";
    if (!call("on_step()" + at, [&] { output.on_step(step); })) return false;
    if (k == 0) {
      for (AgentIndex agent = 0; agent < 2; ++agent) {
        const std::vector<Forecast> forecasts{
            moving_obstacle(3, step.obstacles[0].position, step.obstacles[0].velocity, step.time,
                            2.0, step.obstacles[0].half_extent, 0.1)};
        if (!call("on_forecasts()" + at, [&] { output.on_forecasts(step.time, agent, forecasts); }))
          return false;
        for (const PlanRecord& plan : plans(run, step.time, agent))
          if (!call("on_plan() of a plan " + std::string(to_string(plan.status)) +
                        (plan.committed ? ", committed" : ", refused") + at,
                    [&] { output.on_plan(plan); }))
            return false;
      }
    }
  }
  return call("end_run()", [&] { output.end_run(run.metrics); });
}

/// Every regular file under `directory`, by relative path, with its bytes.
inline std::map<std::string, std::string> files_in(const std::filesystem::path& directory) {
  std::map<std::string, std::string> files;
  if (!std::filesystem::is_directory(directory)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files[std::filesystem::relative(entry.path(), directory).string()] = bytes.str();
  }
  return files;
}

inline std::filesystem::path fresh_directory() {
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("foresight-output-conformance-" + std::to_string(stamp));
  std::filesystem::create_directories(path);
  return path;
}

}  // namespace detail::output_conformance

/// Runs every check on `output` (a freshly constructed, unconfigured instance).
inline void expect_output_conforms(Output& output, OutputConformanceOptions options = {}) {
  namespace check = detail::output_conformance;
  EXPECT_EQ(output.kind(), PluginKind::output);
  const std::optional<Params> params = conformance_params(output, options.params);
  if (!params) return;
  SilentLogger logger;
  if (options.context.logger == nullptr) options.context.logger = &logger;
  std::optional<std::filesystem::path> temporary;
  if (options.context.output_directory.empty()) {
    temporary = check::fresh_directory();
    options.context.output_directory = temporary->string();
  }
  const check::Run run = check::make_run(options);
  std::map<std::string, std::string> first_cycle;
  for (int cycle = 1; cycle <= 2; ++cycle) {
    SCOPED_TRACE("lifecycle cycle " + std::to_string(cycle) +
                 " (configure, activate, a run, deactivate, cleanup)");
    if (!check::call("configure() and activate()", [&] {
          output.configure(*params, options.context);
          output.activate();
        }))
      break;
    const bool fed = check::feed(output, run);
    check::call("deactivate() and cleanup()", [&] {
      output.deactivate();
      output.cleanup();
    });
    if (!fed) break;
    const auto files = check::files_in(options.context.output_directory);
    if (cycle == 1) first_cycle = files;
    if (cycle == 2 && options.deterministic_files) {
      EXPECT_TRUE(files == first_cycle)
          << "the same run fed twice left other files in the output directory (" << files.size()
          << " files against " << first_cycle.size()
          << "); an output must be a function of what it is fed";
    }
  }
  if (temporary) std::filesystem::remove_all(*temporary);
}

}  // namespace foresight::testing
