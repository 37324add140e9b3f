// Test-only: what the seeded scenario suites share. A suite builds a pipeline from YAML text,
// runs it on seeds 1..N with a LimitWatcher output on every commit, and tallies the outcomes.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "foresight/output.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight::scenario_testing {

/// Per-axis limits a committed trajectory must keep; an infinite limit is not checked.
struct KinematicLimits {
  Vec3 velocity = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 acceleration = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 jerk = Vec3::Constant(std::numeric_limits<double>::infinity());
};

/// Samples every committed trajectory every 5 ms and records the worst excess over the limits,
/// relative to the largest limit of that derivative (<= ~1e-6 means within the limits).
class LimitWatcher final : public Output {
 public:
  explicit LimitWatcher(const KinematicLimits& limits) : limits_(limits) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override {
    if (!plan.committed) return;
    const Trajectory& t = plan.trajectory;
    for (double time = t.start_time(); time <= t.end_time(); time += 0.005) {
      const TrajectoryPoint p = t.at(time);
      worst_ =
          std::max({worst_, excess(p.velocity, limits_.velocity),
                    excess(p.acceleration, limits_.acceleration), excess(p.jerk, limits_.jerk)});
    }
  }
  double worst() const { return worst_; }

 private:
  static double excess(const Vec3& value, const Vec3& limit) {
    if (!limit.allFinite()) return -1.0;
    return (value.cwiseAbs() - limit).maxCoeff() / limit.maxCoeff();
  }
  KinematicLimits limits_;
  double worst_ = -1.0;
};

/// How many of a suite's `runs` seeds are run. All of them, except under AddressSanitizer, where
/// only the first kSanitizedSeeds are: that pass is there to find memory errors and undefined
/// behaviour on the same code paths, it runs each seed 10-20 times slower, and the success bars
/// are checked on every seed by the normal pass of the same test command.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSanitizedSeeds = 4;
constexpr int seeds_to_run(int runs) { return std::min(runs, kSanitizedSeeds); }
#else
constexpr int seeds_to_run(int runs) { return runs; }
#endif

struct Tally {
  int runs = 0;
  int successes = 0;
  int collisions = 0;  ///< obstacle and agent collisions over every run and agent
  double worst_limit_excess = -1.0;
  std::vector<std::uint64_t> failed_seeds;

  int failures() const { return runs - successes; }

  /// "3, 7, 12", or "none": for failure messages.
  std::string failed() const {
    std::string text;
    for (const auto seed : failed_seeds) text += (text.empty() ? "" : ", ") + std::to_string(seed);
    return text.empty() ? "none" : text;
  }
};

/// A fixture whose plugin registry is scanned once per suite.
class ScenarioSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<PluginRegistry>();
    registry_->scan(plugin_search_path({}));
  }
  static void TearDownTestSuite() { registry_.reset(); }

  /// The suite's plugins, for suites that build their own pipelines.
  static PluginRegistry& registry() { return *registry_; }

  /// Runs `yaml` on seeds 1..seeds_to_run(runs).
  static Tally run_seeds(const std::string& yaml, int runs, const KinematicLimits& limits) {
    const PipelineSpec spec = parse_pipeline(yaml, "scenario.yaml", FORESIGHT_SOURCE_DIR);
    Tally tally;
    tally.runs = seeds_to_run(runs);
    for (int seed = 1; seed <= tally.runs; ++seed) {
      RunOptions options;
      options.seed = static_cast<std::uint64_t>(seed);
      Pipeline pipeline = build_pipeline(spec, *registry_, options);
      auto watcher = std::make_shared<LimitWatcher>(limits);
      pipeline.outputs.push_back({"limit watcher", nullptr, watcher});
      const RunMetrics metrics = run_pipeline(pipeline);
      if (metrics.success)
        ++tally.successes;
      else
        tally.failed_seeds.push_back(options.seed.value());
      for (const AgentMetrics& agent : metrics.agents)
        tally.collisions += agent.obstacle_collisions + agent.agent_collisions;
      tally.worst_limit_excess = std::max(tally.worst_limit_excess, watcher->worst());
    }
    return tally;
  }

 private:
  static inline std::unique_ptr<PluginRegistry> registry_;
};

}  // namespace foresight::scenario_testing
