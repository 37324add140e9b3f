// The run loop: one run of a pipeline, from activate() to cleanup().
//
// Run time advances in fixed steps (clock.step). At each step time t, in this order:
//   1. sensing: the source's measurements taken up to t;
//   2. comm: each agent receives the trajectories that have reached it by t;
//   3. perception and tracking: each agent's perception gate and track manager (Algorithm 1);
//   4. commits due at t: the second phase of the two-phase commit (publish the candidate as not
//      committed, validate, check, splice, broadcast committed) for plans whose latency has
//      elapsed, one agent after the other, each seeing the commits broadcast before it in the
//      same instant. A plan with a delay check (planner.hpp, DelayCheck) is published and
//      validated then, validated again at each of its instants while the agent flies its
//      committed trajectory (no replan meanwhile), and spliced, checked and broadcast committed
//      only after the last; a rejection at any instant discards it (without retracting it:
//      receivers keep it until the agent's next commit, as in RMADER);
//   5. replans due at t (for agents with no plan pending): forecasts from every track and the
//      problem, handed to the planning threads (plan_workers.hpp) for plan(); the commit is
//      scheduled at t + latency (rounded up to a step), where latency is fixed or the measured
//      compute time; with planning.final_approach, an agent that has passed its goal test and has
//      no plan pending gets instead its final approach to the goal, at rest
//      (runtime/final_approach.hpp), computed on the loop's thread;
//   6. outputs: the step's truth and measurements;
//   7. metrics over [t, t + step]: the referee (metrics/run_metrics_recorder.hpp) checks every
//      agent against the obstacles, the static boxes, the other agents and the world's bounds.
// Planning threads: plan() runs off the loop's thread, and the loop takes its result back when it
// needs it: at the commit time with fixed latency (so plans overlapping in simulated time run at
// once, whatever instant each started at), at the end of step 5 with measured latency (whose
// commit time is the compute time; plans started at the same instant run at once). The problem
// a plan sees is made in step 5 and the loop reads the result at a fixed point of the schedule,
// so the run is the same for any number of threads (RunControls::threads); a plugin's half of
// this contract is in planner.hpp ("Threads"). A crash inside plan() stops the run when its
// result is taken back, also with one thread. Everything else (sensing, tracking, forecasts and
// their limits, the input digest, commits, the final approach, outputs and metrics) stays on the
// loop's thread.
// The run ends when every agent has reached its goal (with planning.final_approach: and rests at
// it) or at max_duration (timed out if an agent had not reached its goal). Vehicles
// track their committed trajectory exactly (simulation).
#pragma once

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/run_metrics.hpp"
#include "runtime/pipeline.hpp"

namespace foresight {

/// The run could not go on for a reason outside any plugin, e.g. an obstacle's expression path
/// leaving its domain (sqrt of a negative number) at some time of the run. A world failure is
/// described as a configuration diagnostic, "file:line:column: key: the world cannot be evaluated
/// at t = ...", naming the obstacle's key (its x, y or z for an expression), also when a plugin
/// that asked the world (sim_mocap, oracle) is the one that failed.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The run was stopped by a signal (Ctrl-C, SIGTERM) before its end.
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why one agent's replans did not commit, for the report of `foresight run`: the first few
/// distinct reasons, with how often each came. Reasons that differ only in their numbers ("does
/// not end at rest: speed 1.5 m/s" and "... speed 1.4 m/s") are one; the first is kept as the
/// example.
struct ReplanTally {
  static constexpr std::size_t kReasonsKept = 3;
  struct Reason {
    std::string example;
    std::string shape;  ///< the example with every number as '#'
    int count = 0;
  };
  int replans = 0;
  int not_committed = 0;
  std::vector<Reason> reasons;  ///< in order of first appearance, at most kReasonsKept
  int other = 0;                ///< not committed for a reason not among `reasons`

  void add(const std::string& reason);
};

/// What the caller of run_pipeline() may watch or ask for.
struct RunControls {
  /// When it becomes non-zero (the number of the signal that asked for it), the run stops at the
  /// next step with RunInterrupted.
  const std::atomic<int>* stop_signal = nullptr;
  /// Filled with one tally per agent (in the order of the pipeline's agents), also when the run
  /// fails.
  std::vector<ReplanTally>* tallies = nullptr;
  /// Threads that compute plans (1 to PlanWorkers::kMaxThreads): the plans of agents in flight at
  /// the same time run at once. The run's results are the same for every count.
  int threads = 1;
  /// When given, receives the digest of what the seed gave the run (runtime/input_digest.hpp).
  std::uint64_t* input_digest = nullptr;
};

/// Runs `pipeline` once, for run_step_count(clock) steps at most. Plugin failures during the run
/// propagate as PluginError (also a sensing source that delivers more than limits.max_measurements
/// measurements, or a predictor a forecast longer than limits.max_forecast_samples), a crash
/// inside a plugin as PluginCrash, a failing world as RunError and a stop request as
/// RunInterrupted; before they do, every output gets abort_run() with the metrics so far and the
/// reason, and the pipeline is deactivated and cleaned up. A planner that throws inside plan() is
/// a failed replan (status crash), not a failed run.
///
/// With the simulated clock and fixed latency, plan() gets no wall-clock deadline unless
/// planning.budget_in_sim asks for it, so such a run's result does not depend on the machine.
RunMetrics run_pipeline(Pipeline& pipeline, const RunControls& controls = {});

}  // namespace foresight
