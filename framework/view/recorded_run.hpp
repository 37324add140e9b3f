// RecordedRun: one run as its run_log output left it (run.csv, run_info.json, summary.json and,
// when present, timing.json), read back for foresight view.
//
// What it holds is what the log holds: the agents' and obstacles' true states at the logged steps,
// the forecasts each agent was handed at each replan, and each plan() call with its status, why it
// was not committed, its candidate trajectory's samples and, where the planner recorded them, its
// hulls and separating planes. A forecast is a list of hypotheses (means and covariances over the
// horizon, with a weight); today's predictors forecast one, which is what run.csv records, and a
// log that records several reads into the same shape. Measurement rows and records this reader does
// not know are skipped.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/types.hpp"

namespace foresight {

/// Positions and velocities at logged times (ascending).
struct TimedPath {
  std::vector<double> times;
  std::vector<Vec3> positions;
  std::vector<Vec3> velocities;
};

struct RecordedAgent {
  std::string name;
  double radius = 0.0;
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  std::string predictor;  ///< instance names in the pipeline file
  std::string planner;
  TimedPath truth;
};

/// An obstacle of the run: from run_info.json with its size and its truth, or, for a run without
/// a simulated world, known only by the forecasts of it (zero size, no truth).
struct RecordedObstacle {
  ObstacleId id = 0;
  Vec3 half_extent = Vec3::Zero();
  TimedPath truth;
};

struct ForecastHypothesis {
  double weight = 1.0;
  std::vector<double> times;  ///< absolute, one per grid point written
  std::vector<Vec3> means;
  std::vector<Mat3> covariances;
};

struct RecordedForecast {
  std::size_t agent = 0;  ///< index into RecordedRun::agents
  ObstacleId obstacle = 0;
  double start_time = 0.0;  ///< when it was made
  std::vector<ForecastHypothesis> hypotheses;
};

/// A hull of a plan's candidate over one collision interval (run.csv's hull rows).
struct RecordedHull {
  double start = 0.0;
  double end = 0.0;
  std::vector<Vec3> vertices;
};

/// A separating plane of a plan (run.csv's plane rows): n . x + d < 0 on the agent's side.
struct RecordedPlane {
  std::optional<std::size_t> hull;  ///< index into the plan's hulls; none when the log names none
  std::string from;                 ///< obstacle, agent or static_box
  ObstacleId id = 0;
  Vec3 normal = Vec3::UnitX();
  Vec3 point = Vec3::Zero();  ///< the plane's point nearest its hull's centroid
};

struct RecordedPlan {
  std::size_t agent = 0;
  double time = 0.0;   ///< when planning started
  std::string status;  ///< exact, approximate, infeasible, timeout, invalid_input, crash
  bool committed = false;
  std::string reason;             ///< why it was kept (not committed)
  std::optional<double> decided;  ///< when the host committed or refused it (with a candidate)
  std::vector<double> sample_times;
  std::vector<Vec3> samples;        ///< the candidate's positions; empty without a candidate
  std::vector<RecordedHull> hulls;  ///< the planner's recorded geometry, when the log has it
  std::vector<RecordedPlane> planes;
};

struct RecordedRun {
  std::string directory;
  std::uint64_t seed = 0;
  std::string config;  ///< the pipeline file as the run named it
  double step = 0.0;
  std::vector<RecordedAgent> agents;
  std::vector<RecordedObstacle> obstacles;
  std::vector<RecordedForecast> forecasts;  ///< in the order they were made
  std::vector<RecordedPlan> plans;
  nlohmann::json summary;  ///< summary.json
  nlohmann::json timing;   ///< timing.json, or null when there is none

  /// The index of the agent named `name`, or nullopt.
  std::optional<std::size_t> agent_index(const std::string& name) const;
  /// The index of obstacle `id`, or nullopt.
  std::optional<std::size_t> obstacle_index(ObstacleId id) const;
};

struct ReadOptions {
  /// Keep a forecast of an (agent, obstacle) pair only when it was made at least this long after
  /// the last one kept of that pair (0: every forecast): a long run with many agents logs far more
  /// forecasts than a replay can show.
  double forecast_interval = 0.0;
};

/// Reads the run in `directory`. Throws ViewError naming the file (and line) and what is wrong:
/// a missing file, a row naming an agent run_info.json does not list, truth of an obstacle it
/// does not list, a candidate row without its plan row, truth times that go backwards.
RecordedRun read_recorded_run(const std::string& directory, const ReadOptions& options = {});

}  // namespace foresight
