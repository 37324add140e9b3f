// RMADER (and MADER) under communication delays, seeded whole-pipeline runs.
//   - two agents crossing at right angles with a 0.1 s delay: MADER's check misses the conflict
//     and they collide (without the delay MADER is safe); RMADER's delay check discards the
//     candidates that cross and they arrive without touching (rmader_planner_test.cpp derives
//     the geometry);
//   - 8 agents swapping on a 10 m circle with a 0.1 s delay: no commit of RMADER's conflicts with
//     a trajectory the agent had stored, checked on every commit by sampling the distance between
//     the committed candidate and every stored trajectory over the candidate's span.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "foresight/output.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"
#include "scenario_suite.hpp"

namespace foresight {
namespace {

constexpr double kRadius = 0.15;

std::string header(double delay, const std::string& planners) {
  return "clock: {mode: sim, step: 0.01, max_duration: 30}\n"
         "planning: {latency: fixed, fixed_latency: 0.05, budget: 60}\n"
         "world: {obstacles: []}\n"
         "sensing: {plugin: sim_mocap}\n"
         "predictors:\n  none: {plugin: hold_last}\n"
         "comm: {delay: " +
         std::to_string(delay) +
         "}\n"
         "planners:\n" +
         planners + "agents:\n";
}

std::string agent(int index, const Vec3& start, const Vec3& goal, const std::string& planner) {
  const auto list = [](const Vec3& v) {
    return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " +
           std::to_string(v.z()) + "]";
  };
  return "  - {name: uav" + std::to_string(index) + ", start: " + list(start) +
         ", goal: " + list(goal) + ", radius: 0.15, predictor: none, planner: " + planner + "}\n";
}

/// The crossing of rmader_planner_test.cpp: (-3, 0, 1) -> (3, 0, 1) and (0, -3, 1) -> (0, 3, 1),
/// each goal inside the planning sphere.
std::string crossing_pipeline(const std::string& planner, double delay) {
  const std::string shared =
      "v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], planning_radius: 10, factor_alloc: 2.5, "
      "factor_alloc_close: 2.5";
  return header(delay, "  mader: {plugin: mader, " + shared + "}\n  rmader: {plugin: rmader, " +
                           shared + ", delay_check: " + std::to_string(delay + 0.075) + "}\n") +
         agent(0, Vec3(-3, 0, 1), Vec3(3, 0, 1), planner) +
         agent(1, Vec3(0, -3, 1), Vec3(0, 3, 1), planner);
}

std::string circle_swap_pipeline(int agents, double delay) {
  std::string text =
      header(delay,
             "  rmader: {plugin: rmader, v_max: [2.5, 2.5, 2.5], a_max: [30, 30, 9.6], "
             "j_max: [30, 30, 30], delay_check: " +
                 std::to_string(delay + 0.075) + "}\n");
  for (int i = 0; i < agents; ++i) {
    const double angle = 2.0 * M_PI * i / agents;
    const Vec3 start(10.0 * std::cos(angle), 10.0 * std::sin(angle), 1.0);
    text += agent(i, start, Vec3(-start.x(), -start.y(), 1.0), "rmader");
  }
  return text;
}

/// Forwards to a loaded planner and remembers, per sender, every message the agent was given.
class ListeningPlanner final : public Planner {
 public:
  explicit ListeningPlanner(std::shared_ptr<Planner> inner) : inner_(std::move(inner)) {}
  ParamSchema parameters() const override { return inner_->parameters(); }
  void configure(const Params& params, const PluginContext& context) override {
    inner_->configure(params, context);
  }
  void activate() override { inner_->activate(); }
  void deactivate() override { inner_->deactivate(); }
  void cleanup() override { inner_->cleanup(); }
  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override {
    listen(problem.others);
    return inner_->plan(problem, deadline);
  }
  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) override {
    listen(arrived);
    return inner_->validate(problem, candidate, arrived);
  }

  /// What RMADER's storing rules keep of what was heard: per sender, the latest committed
  /// trajectory and every candidate sent at or after it.
  std::vector<SharedTrajectory> stored() const {
    std::vector<SharedTrajectory> kept;
    for (const auto& [sender, messages] : heard_) {
      double committed_at = -1e300;
      for (const SharedTrajectory& m : messages)
        if (m.committed) committed_at = std::max(committed_at, m.sent_time);
      for (const SharedTrajectory& m : messages)
        if ((m.committed && m.sent_time == committed_at) ||
            (!m.committed && m.sent_time >= committed_at))
          kept.push_back(m);
    }
    return kept;
  }

 private:
  void listen(const std::vector<SharedTrajectory>& messages) {
    for (const SharedTrajectory& m : messages) heard_[m.agent].push_back(m);
  }
  std::shared_ptr<Planner> inner_;
  std::map<AgentIndex, std::vector<SharedTrajectory>> heard_;
};

/// On every commit, the closest approach (over the candidate's span, every 5 ms) of the committed
/// candidate to every trajectory its agent had stored, less the two radii.
class CommitAuditor final : public Output {
 public:
  explicit CommitAuditor(std::vector<std::shared_ptr<ListeningPlanner>> planners)
      : planners_(std::move(planners)) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override {
    if (!plan.committed) {
      if (plan.reason.find("(delay check)") != std::string::npos) ++discarded_by_delay_check;
      return;
    }
    ++commits;
    const Trajectory& own = plan.trajectory;
    for (const SharedTrajectory& other : planners_[static_cast<std::size_t>(plan.agent)]->stored())
      for (double t = own.start_time(); t <= own.end_time(); t += 0.005)
        worst_margin =
            std::min(worst_margin, (own.position(t) - other.trajectory.position(t)).norm() -
                                       kRadius - other.radius);
  }
  int commits = 0;
  int discarded_by_delay_check = 0;
  double worst_margin = 1e300;

 private:
  std::vector<std::shared_ptr<ListeningPlanner>> planners_;
};

struct Outcome {
  RunMetrics metrics;
  std::shared_ptr<CommitAuditor> auditor;
  int agent_collisions() const {
    int collisions = 0;
    for (const AgentMetrics& a : metrics.agents) collisions += a.agent_collisions;
    return collisions;
  }
};

class RmaderScenarios : public scenario_testing::ScenarioSuite {
 protected:
  static Outcome run(const std::string& yaml, std::uint64_t seed) {
    const PipelineSpec spec = parse_pipeline(yaml, "scenario.yaml", FORESIGHT_SOURCE_DIR);
    RunOptions options;
    options.seed = seed;
    Pipeline pipeline = build_pipeline(spec, registry(), options);
    std::vector<std::shared_ptr<ListeningPlanner>> listeners;
    for (AgentPlugins& plugins : pipeline.agents) {
      listeners.push_back(std::make_shared<ListeningPlanner>(plugins.planner.plugin));
      plugins.planner.plugin = listeners.back();
    }
    Outcome outcome;
    outcome.auditor = std::make_shared<CommitAuditor>(listeners);
    pipeline.outputs.push_back({"commit auditor", nullptr, outcome.auditor});
    outcome.metrics = run_pipeline(pipeline);
    return outcome;
  }
};

TEST_F(RmaderScenarios, ADelayedCommitMakesMadersCrossingAgentsCollide) {
  const Outcome delayed = run(crossing_pipeline("mader", 0.1), 1);
  EXPECT_GT(delayed.agent_collisions(), 0)
      << "min separation " << delayed.metrics.agents[0].min_agent_separation;
  const Outcome prompt = run(crossing_pipeline("mader", 0.0), 1);
  EXPECT_EQ(prompt.agent_collisions(), 0)
      << "without the delay, MADER's check sees the other's commit";
  EXPECT_TRUE(prompt.metrics.success);
}

TEST_F(RmaderScenarios, RmadersDelayCheckCatchesTheCrossingAndBothArrive) {
  const Outcome outcome = run(crossing_pipeline("rmader", 0.1), 1);
  EXPECT_EQ(outcome.agent_collisions(), 0);
  EXPECT_TRUE(outcome.metrics.success);
  EXPECT_GE(outcome.auditor->discarded_by_delay_check, 2)
      << "both first candidates cross the other's";
  EXPECT_GE(outcome.auditor->worst_margin, -1e-6);
}

TEST_F(RmaderScenarios, NoCommitConflictsWithAStoredTrajectoryInADelayedCircleSwap) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Outcome outcome = run(circle_swap_pipeline(8, 0.1), seed);
    EXPECT_GT(outcome.auditor->commits, 8) << "seed " << seed;
    EXPECT_GE(outcome.auditor->worst_margin, -1e-6)
        << "seed " << seed << ": a commit came this close (m) to a stored trajectory";
    EXPECT_EQ(outcome.agent_collisions(), 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace foresight
