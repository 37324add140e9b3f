// Output: receives what happens in a run (truth, measurements, forecasts, plans, metrics) and
// writes or streams it: run logs, Crazyswarm files and setpoint streams, plots.
//
// Calls arrive in run order from the runtime thread: begin_run, then per step on_step and, when an
// agent replans, on_forecasts and on_plan; finally end_run with the metrics of a run that reached
// its end, or abort_run when it stopped before (a plugin failed or crashed, the simulated world
// failed, the run was interrupted): then nothing more of the run arrives, and an output saves
// what it holds, marked incomplete, and writes nothing that only a whole run may give (a flight
// plan).
// Records are valid for the call only: an output copies what it keeps.
#pragma once

#include <string>
#include <vector>

#include "foresight/agent_state.hpp"
#include "foresight/forecast.hpp"
#include "foresight/ground_truth.hpp"
#include "foresight/measurement.hpp"
#include "foresight/planner.hpp"
#include "foresight/plugin.hpp"
#include "foresight/predictor.hpp"
#include "foresight/run_metrics.hpp"
#include "foresight/trajectory.hpp"

namespace foresight {

struct AgentDescription {
  std::string name;
  double radius = 0.0;
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  std::string predictor;  ///< instance names from the pipeline YAML
  std::string planner;
};

struct RunInfo {
  std::uint64_t seed = 0;
  std::string config_path;
  double step = 0.0;  ///< s between on_step calls
  std::vector<AgentDescription> agents;
};

/// One measurement an agent's track of an obstacle was given, and the filter's estimate after it.
struct TrackUpdate {
  AgentIndex agent = 0;
  ObstacleId obstacle = 0;
  double time = 0.0;       ///< the measurement's time
  UpdateOutcome outcome;   ///< a track's first measurement: accepted (it created the filter)
  TrackEstimate estimate;  ///< TrackFilter::estimate() after the update
};

struct StepRecord {
  double time = 0.0;
  std::vector<AgentState> agents;         ///< true vehicle states
  std::vector<ObstacleTruth> obstacles;   ///< true obstacle states; empty outside simulation
  std::vector<Measurement> measurements;  ///< taken since the previous step, before gating
  /// Every measurement an agent's perception gate let through to a track this step, in order
  /// (agent by agent), with its outcome and the estimate after it.
  std::vector<TrackUpdate> updates;
};

struct PlanRecord {
  double time = 0.0;  ///< when planning started
  AgentIndex agent = 0;
  PlanStatus status = PlanStatus::infeasible;
  bool committed = false;
  double commit_time = 0.0;
  std::string reason;     ///< why it was not committed
  Trajectory trajectory;  ///< the candidate (empty when there was none)
  PlanGeometry geometry;  ///< the planner's hulls and planes for it, when it recorded them
};

class Output : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::output;
  PluginKind kind() const final { return kKind; }
  virtual void begin_run(const RunInfo& info) { (void)info; }
  virtual void on_step(const StepRecord& step) { (void)step; }
  virtual void on_forecasts(double time, AgentIndex agent, const std::vector<Forecast>& forecasts) {
    (void)time;
    (void)agent;
    (void)forecasts;
  }
  virtual void on_plan(const PlanRecord& plan) { (void)plan; }
  virtual void end_run(const RunMetrics& metrics) { (void)metrics; }
  /// The run stopped before its end, for `reason` (e.g. "predictor 'pof' (kf_cv) of agent uav0
  /// failed in forecast(): ..."); `metrics` covers it up to then (its duration is when it stopped).
  /// Called instead of end_run, also when begin_run was never called (activate() failed).
  virtual void abort_run(const RunMetrics& metrics, const std::string& reason) {
    (void)metrics;
    (void)reason;
  }
};

}  // namespace foresight
