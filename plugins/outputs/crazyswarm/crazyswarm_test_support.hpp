// Test helpers of the crazyswarm adapter's tests: flights with known closed forms, an independent
// reader of uav_trajectory CSVs (written from the format's description, not from the writer), a
// configured plugin and a scratch directory.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "crazyswarm_output.hpp"
#include "foresight/params.hpp"
#include "foresight/trajectory.hpp"

namespace foresight::crazyswarm::testing {

/// p(t) = c0 + c1 s + c2 s^2 + c3 s^3 per axis with s = t - origin, yaw = yaw_rate * s: a motion
/// whose every derivative is known in closed form.
struct Cubic {
  double origin = 0.0;
  Vec3 c0{0.5, -0.2, 1.0};
  Vec3 c1{0.4, 0.1, 0.05};
  Vec3 c2{-0.03, 0.02, 0.0};
  Vec3 c3{0.001, -0.002, 0.0005};
  double yaw_rate = 0.2;
  Vec3 position(double t) const {
    const double s = t - origin;
    return c0 + s * c1 + s * s * c2 + s * s * s * c3;
  }
  Vec3 velocity(double t) const {
    const double s = t - origin;
    return c1 + 2.0 * s * c2 + 3.0 * s * s * c3;
  }
  Vec3 acceleration(double t) const { return 2.0 * c2 + 6.0 * (t - origin) * c3; }
  double yaw(double t) const { return yaw_rate * (t - origin); }

  /// The same cubic starting at rest at `at`.
  static Cubic from_rest(double at) {
    Cubic cubic;
    cubic.origin = at;
    cubic.c1 = Vec3::Zero();
    cubic.c2 = Vec3::Zero();
    cubic.c3 = Vec3(0.08, -0.05, 0.02);
    cubic.yaw_rate = 0.0;
    return cubic;
  }
};

/// The cubic from `start` on, in `count` pieces of `duration`, each expanded about its own start.
inline Trajectory cubic_in_pieces(const Cubic& cubic, double start, int count, double duration) {
  std::vector<TrajectoryPiece> pieces;
  for (int i = 0; i < count; ++i) {
    TrajectoryPiece piece;
    piece.start_time = start + duration * i;
    piece.duration = duration;
    const double s = piece.start_time;
    piece.position.col(0) = cubic.position(s);
    piece.position.col(1) = cubic.velocity(s);
    piece.position.col(2) = cubic.acceleration(s) / 2.0;
    piece.position.col(3) = cubic.c3;
    piece.yaw(0) = cubic.yaw(s);
    piece.yaw(1) = cubic.yaw_rate;
    pieces.push_back(piece);
  }
  return Trajectory(pieces);
}

/// One uav_trajectory row as the format describes it: duration, then 8 ascending coefficients each
/// of x, y, z, yaw in the time since the piece began.
struct CsvPiece {
  double duration = 0.0;
  double coefficients[4][8] = {};
  /// d^order/dtau^order of row `axis` at tau, summed term by term.
  double value(int axis, double tau, int order) const {
    double sum = 0.0;
    for (int k = order; k < 8; ++k) {
      double factor = 1.0;
      for (int j = 0; j < order; ++j) factor *= k - j;
      sum += factor * coefficients[axis][k] * std::pow(tau, k - order);
    }
    return sum;
  }
};

struct CsvFile {
  std::string header;
  std::vector<CsvPiece> pieces;
  std::vector<std::size_t> columns;  ///< per row

  double duration() const {
    double total = 0.0;
    for (const CsvPiece& piece : pieces) total += piece.duration;
    return total;
  }
  /// Like uav_trajectory.Trajectory.eval: the first piece whose end is at or after t.
  double value(double t, int axis, int order) const {
    double start = 0.0;
    for (const CsvPiece& piece : pieces) {
      if (t <= start + piece.duration || &piece == &pieces.back())
        return piece.value(axis, t - start, order);
      start += piece.duration;
    }
    throw std::logic_error("an empty CSV");
  }
};

/// Reads `text` the way numpy.loadtxt(skiprows=1, delimiter=",") does: the first line is skipped,
/// every other line is a row of numbers.
inline CsvFile read_uav_trajectory_csv(const std::string& text) {
  CsvFile file;
  std::istringstream lines(text);
  std::getline(lines, file.header);
  for (std::string line; std::getline(lines, line);) {
    std::vector<double> values;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) values.push_back(std::stod(cell));
    file.columns.push_back(values.size());
    if (values.size() < 33) continue;
    CsvPiece piece;
    piece.duration = values[0];
    for (int axis = 0; axis < 4; ++axis)
      for (int k = 0; k < 8; ++k)
        piece.coefficients[axis][k] = values[static_cast<std::size_t>(1 + 8 * axis + k)];
    file.pieces.push_back(piece);
  }
  return file;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A directory of its own, removed at the end of the test.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::random_device device;
    path_ = std::filesystem::temp_directory_path() /
            ("foresight-crazyswarm-" + std::to_string(device()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// A configured, activated `crazyswarm` output writing under `directory`, in the simulated `world`
/// when one is given.
inline std::unique_ptr<CrazyswarmOutput> configured_output(
    const std::filesystem::path& directory, const std::map<std::string, ParamValue>& given,
    const GroundTruth* world = nullptr, const RunBounds& run = {}) {
  auto output = std::make_unique<CrazyswarmOutput>();
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(output->parameters(), given, &issues);
  if (!params) throw std::logic_error(issues.front().message);
  PluginContext context;
  context.output_directory = directory.string();
  context.world = world;
  context.run = run;
  output->configure(*params, context);
  output->activate();
  return output;
}

/// The metrics of a run of one agent that reached its goal without a collision.
inline RunMetrics succeeded() {
  RunMetrics metrics;
  metrics.success = true;
  AgentMetrics agent;
  agent.name = "cf1";
  agent.reached_goal = agent.success = true;
  metrics.agents.push_back(agent);
  return metrics;
}

/// One agent `cf1` of radius 0.05 going from `start` to `goal`.
inline RunInfo one_agent_run(const Vec3& start, const Vec3& goal = Vec3::Zero()) {
  RunInfo info;
  info.step = 0.01;
  AgentDescription agent;
  agent.name = "cf1";
  agent.radius = 0.05;
  agent.start = start;
  agent.goal = goal;
  info.agents.push_back(agent);
  return info;
}

/// Drives `output` through a run in which agent 0 commits `plan` at its start time, with steps of
/// 0.01 s up to `end`, then ends it with `metrics` (default: a run that succeeded).
inline void fly(CrazyswarmOutput& output, const Vec3& start, const Trajectory& plan, double end,
                RunMetrics metrics = succeeded()) {
  output.begin_run(one_agent_run(start, plan.position(plan.end_time())));
  bool committed = false;
  for (long k = 0; static_cast<double>(k) * 0.01 <= end + 1e-9; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    if (!committed && t >= plan.start_time() - 1e-9) {
      PlanRecord record;
      record.time = t;
      record.agent = 0;
      record.status = PlanStatus::exact;
      record.committed = true;
      record.commit_time = t;
      record.trajectory = plan;
      output.on_plan(record);
      committed = true;
    }
    StepRecord step;
    step.time = t;
    output.on_step(step);
  }
  output.end_run(metrics);
}

}  // namespace foresight::crazyswarm::testing
