#include "view/recorded_run.hpp"

#include <fmt/format.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "view/run_csv.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

Json read_json(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ViewError("cannot read " + path.string() + " (no such file, or no permission)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const Json::exception& error) {
    throw ViewError(path.string() + " is not valid JSON: " + error.what());
  }
}

/// A value of run_info.json, with a message naming the file and key when it is missing or of
/// another type.
template <typename T>
T info_value(const Json& object, const char* key, const fs::path& path) {
  try {
    return object.at(key).get<T>();
  } catch (const Json::exception&) {
    throw ViewError(fmt::format("{}: '{}' is missing or not a {}", path.string(), key,
                                std::is_same_v<T, std::string> ? "string" : "number"));
  }
}

Vec3 info_vector(const Json& object, const char* key, const fs::path& path) {
  const auto values = info_value<std::vector<double>>(object, key, path);
  if (values.size() != 3)
    throw ViewError(
        fmt::format("{}: '{}' has {} numbers, not 3", path.string(), key, values.size()));
  return Vec3(values[0], values[1], values[2]);
}

void read_info(const fs::path& path, RecordedRun& run) {
  const Json info = read_json(path);
  run.seed = info_value<std::uint64_t>(info, "seed", path);
  run.config = info_value<std::string>(info, "config", path);
  run.step = info_value<double>(info, "step", path);
  for (const Json& agent : info_value<Json>(info, "agents", path)) {
    RecordedAgent a;
    a.name = info_value<std::string>(agent, "name", path);
    a.radius = info_value<double>(agent, "radius", path);
    a.start = info_vector(agent, "start", path);
    a.goal = info_vector(agent, "goal", path);
    a.predictor = info_value<std::string>(agent, "predictor", path);
    a.planner = info_value<std::string>(agent, "planner", path);
    run.agents.push_back(std::move(a));
  }
  for (const Json& obstacle : info_value<Json>(info, "obstacles", path)) {
    RecordedObstacle o;
    o.id = info_value<ObstacleId>(obstacle, "id", path);
    o.half_extent = info_vector(obstacle, "half_extent", path);
    run.obstacles.push_back(std::move(o));
  }
}

/// Files the rows of run.csv into a RecordedRun.
class RowSorter {
 public:
  RowSorter(RecordedRun& run, const ReadOptions& options, std::string path)
      : run_(run), options_(options), path_(std::move(path)) {
    for (std::size_t i = 0; i < run.agents.size(); ++i) agents_.emplace(run.agents[i].name, i);
    for (std::size_t i = 0; i < run.obstacles.size(); ++i)
      obstacles_.emplace(run.obstacles[i].id, i);
    last_plan_.assign(run.agents.size(), kNone);
  }

  void operator()(const RunCsvRow& row) {
    if (row.record == "agent")
      add_truth(run_.agents[agent(row)].truth, row);
    else if (row.record == "obstacle")
      add_truth(run_.obstacles[obstacle(row)].truth, row);
    else if (row.record == "forecast")
      add_forecast(row);
    else if (row.record == "plan")
      add_plan(row);
    else if (row.record == "candidate")
      add_candidate(row);
    else if (row.record == "hull")
      add_hull_vertex(row);
    else if (row.record == "plane")
      add_plane(row);
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  [[noreturn]] void fail(const RunCsvRow& row, const std::string& what) const {
    throw ViewError(fmt::format("{}:{}: {}", path_, row.line, what));
  }

  std::size_t agent(const RunCsvRow& row) const {
    const auto found = agents_.find(row.agent);
    if (found == agents_.end())
      fail(row,
           fmt::format("agent '{}' is not one of the run's agents in run_info.json", row.agent));
    return found->second;
  }

  std::size_t obstacle(const RunCsvRow& row) const {
    if (!row.object) fail(row, std::string(row.record) + " row without an object");
    const auto found = obstacles_.find(*row.object);
    if (found == obstacles_.end())
      fail(row, fmt::format("obstacle {} is not one of the run's obstacles in run_info.json",
                            *row.object));
    return found->second;
  }

  void add_truth(TimedPath& path, const RunCsvRow& row) const {
    if (!row.position || !row.velocity) fail(row, "a truth row needs x..z and vx..vz");
    if (!path.times.empty() && !(row.time > path.times.back()))
      fail(row, fmt::format("t = {} is not after the previous row's t = {} of the same {}",
                            row.time, path.times.back(), row.record));
    path.times.push_back(row.time);
    path.positions.push_back(*row.position);
    path.velocities.push_back(*row.velocity);
  }

  /// The obstacle a forecast is of. Without a simulated world (replayed or live data) the run
  /// lists no obstacles: they are known by their forecasts only, without truth or size.
  std::size_t forecast_obstacle(const RunCsvRow& row) {
    if (!row.object) fail(row, "forecast row without an object");
    const auto [found, added] = obstacles_.emplace(*row.object, run_.obstacles.size());
    if (added) {
      RecordedObstacle unseen;
      unseen.id = *row.object;
      run_.obstacles.push_back(unseen);
    }
    return found->second;
  }

  void add_forecast(const RunCsvRow& row) {
    const std::size_t a = agent(row);
    const ObstacleId id = run_.obstacles[forecast_obstacle(row)].id;
    if (!row.k || !row.position || !row.covariance)
      fail(row, "a forecast row needs k, x..z and cov_*");
    const auto pair = std::make_pair(a, id);
    if (*row.k == 0) {
      const auto last = last_kept_.find(pair);
      const bool keep =
          last == last_kept_.end() || row.time >= last->second + options_.forecast_interval - 1e-9;
      open_[pair] = keep ? run_.forecasts.size() : kNone;
      if (!keep) return;
      last_kept_[pair] = row.time;
      RecordedForecast forecast;
      forecast.agent = a;
      forecast.obstacle = id;
      forecast.start_time = row.time;
      forecast.hypotheses.emplace_back();
      run_.forecasts.push_back(std::move(forecast));
    }
    const auto open = open_.find(pair);
    if (open == open_.end())
      fail(row,
           fmt::format("forecast row with k = {} before any k = 0 row of agent {}, obstacle {}",
                       *row.k, row.agent, id));
    if (open->second == kNone) return;
    ForecastHypothesis& hypothesis = run_.forecasts[open->second].hypotheses.front();
    hypothesis.times.push_back(row.time);
    hypothesis.means.push_back(*row.position);
    hypothesis.covariances.push_back(*row.covariance);
  }

  /// "status:committed" or "status:kept: reason".
  void add_plan(const RunCsvRow& row) {
    RecordedPlan plan;
    plan.agent = agent(row);
    plan.time = row.time;
    const std::size_t colon = row.extra.find(':');
    if (colon == std::string_view::npos) fail(row, "a plan row's extra is not status:outcome");
    plan.status = std::string(row.extra.substr(0, colon));
    const std::string_view outcome = row.extra.substr(colon + 1);
    plan.committed = outcome == "committed";
    if (!plan.committed) {
      constexpr std::string_view kKept = "kept";
      if (outcome.substr(0, kKept.size()) != kKept)
        fail(row, fmt::format("a plan row's outcome is '{}', not committed or kept: ...", outcome));
      std::string_view reason = outcome.substr(kKept.size());
      if (!reason.empty() && reason.front() == ':') reason.remove_prefix(1);
      if (!reason.empty() && reason.front() == ' ') reason.remove_prefix(1);
      plan.reason = std::string(reason);
    }
    last_plan_[plan.agent] = run_.plans.size();
    run_.plans.push_back(std::move(plan));
  }

  void add_candidate(const RunCsvRow& row) {
    const std::size_t a = agent(row);
    if (last_plan_[a] == kNone) fail(row, "a candidate row before any plan row of its agent");
    if (!row.k || !row.position) fail(row, "a candidate row needs k and x..z");
    RecordedPlan& plan = run_.plans[last_plan_[a]];
    if (*row.k == 0) {
      if (!plan.samples.empty()) fail(row, "a second candidate for one plan row");
      double decided = 0.0;
      const auto [end, error] =
          std::from_chars(row.extra.data(), row.extra.data() + row.extra.size(), decided);
      if (row.extra.empty() || error != std::errc() || end != row.extra.data() + row.extra.size())
        fail(row, fmt::format("the first candidate row's extra is '{}', not a time", row.extra));
      plan.decided = decided;
    } else if (plan.samples.size() != static_cast<std::size_t>(*row.k)) {
      fail(row,
           fmt::format("candidate sample k = {} follows {} samples", *row.k, plan.samples.size()));
    }
    plan.sample_times.push_back(row.time);
    plan.samples.push_back(*row.position);
  }

  RecordedPlan& plan_of(const RunCsvRow& row) {
    const std::size_t a = agent(row);
    if (last_plan_[a] == kNone)
      fail(row, fmt::format("a {} row before any plan row of its agent", row.record));
    return run_.plans[last_plan_[a]];
  }

  double number_in(const RunCsvRow& row, std::string_view text) const {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      fail(row, fmt::format("a {} row's extra holds '{}', not a time", row.record, text));
    return value;
  }

  /// object = the hull's index, k = the vertex's, extra = the interval's end.
  void add_hull_vertex(const RunCsvRow& row) {
    RecordedPlan& plan = plan_of(row);
    if (!row.object || !row.k || !row.position) fail(row, "a hull row needs object, k and x..z");
    const auto hull = static_cast<std::size_t>(*row.object);
    if (*row.k == 0 && *row.object >= 0 && hull == plan.hulls.size())
      plan.hulls.push_back({row.time, number_in(row, row.extra), {}});
    else if (*row.object < 0 || hull + 1 != plan.hulls.size() ||
             static_cast<std::size_t>(*row.k) != plan.hulls.back().vertices.size())
      fail(row, fmt::format("hull {} vertex {} is out of order (the plan has {} hulls)",
                            *row.object, *row.k, plan.hulls.size()));
    plan.hulls.back().vertices.push_back(*row.position);
  }

  /// k = the hull's index, x..z = the normal, vx..vz = a point, extra = from:end.
  void add_plane(const RunCsvRow& row) {
    RecordedPlan& plan = plan_of(row);
    if (!row.object || !row.position || !row.velocity)
      fail(row, "a plane row needs object, x..z and vx..vz");
    const std::size_t colon = row.extra.find(':');
    if (colon == std::string_view::npos) fail(row, "a plane row's extra is not from:end");
    RecordedPlane plane;
    if (row.k) {
      if (*row.k < 0 || static_cast<std::size_t>(*row.k) >= plan.hulls.size())
        fail(row, fmt::format("a plane of hull {}, but the plan has {} hulls", *row.k,
                              plan.hulls.size()));
      plane.hull = static_cast<std::size_t>(*row.k);
    }
    plane.from = std::string(row.extra.substr(0, colon));
    plane.id = *row.object;
    plane.normal = *row.position;
    plane.point = *row.velocity;
    plan.planes.push_back(std::move(plane));
  }

  RecordedRun& run_;
  const ReadOptions& options_;
  std::string path_;
  std::map<std::string, std::size_t, std::less<>> agents_;
  std::map<ObstacleId, std::size_t> obstacles_;
  std::map<std::pair<std::size_t, ObstacleId>, double> last_kept_;
  std::map<std::pair<std::size_t, ObstacleId>, std::size_t> open_;  ///< kNone: being skipped
  std::vector<std::size_t> last_plan_;
};

}  // namespace

std::optional<std::size_t> RecordedRun::agent_index(const std::string& name) const {
  for (std::size_t i = 0; i < agents.size(); ++i)
    if (agents[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> RecordedRun::obstacle_index(ObstacleId id) const {
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].id == id) return i;
  return std::nullopt;
}

RecordedRun read_recorded_run(const std::string& directory, const ReadOptions& options) {
  const fs::path root(directory);
  if (!fs::is_directory(root)) throw ViewError(directory + " is not a directory");
  const fs::path csv = root / "run.csv";
  const fs::path info = root / "run_info.json";
  if (!fs::exists(csv))
    throw ViewError(directory +
                    " holds no run.csv: it is not the output directory of a run with "
                    "a run_log output");
  if (!fs::exists(info))
    throw ViewError(directory +
                    " holds run.csv but no run_info.json: the run ended before its "
                    "log was complete, or an older run_log wrote it (run it again)");
  RecordedRun run;
  run.directory = directory;
  read_info(info, run);
  read_run_csv(csv.string(), RowSorter(run, options, csv.string()));
  run.summary = read_json(root / "summary.json");
  if (fs::exists(root / "timing.json")) run.timing = read_json(root / "timing.json");
  return run;
}

}  // namespace foresight
