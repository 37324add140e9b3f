// The run loop's delay-check protocol (planner.hpp, DelayCheck) with fake planners: a candidate is
// published not committed, validated at each delay-check instant while the agent flies its old
// trajectory, committed only at the end, and discarded when a validation at any instant rejects.
//
// The timeline of every test: step 0.01 s, a fixed planning latency of 0.05 s, one replan each at
// t = 0, a comm delay of 0.03 s. The candidate is ready (and published) at 0.05; a delay check of
// 0.1 s with 5 rechecks validates again at 0.07, 0.09, 0.11, 0.13 and 0.15 and commits at 0.15.
#include "runtime/run_loop.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "runtime/pipeline.hpp"

namespace foresight {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kLatency = 0.05;
constexpr double kCommDelay = 0.03;
constexpr double kDelayCheck = 0.1;
constexpr int kRechecks = 5;
constexpr double kTolerance = 1e-9;

/// 1 m along x over 1 s, rest to rest: x(s) = 10 s^3 - 15 s^4 + 6 s^5 (zero velocity and
/// acceleration at both ends), from `from` at `start`, then rest.
Trajectory rest_to_rest_metre(double start, const Vec3& from) {
  TrajectoryPiece move;
  move.start_time = start;
  move.duration = 1.0;
  move.position.col(0) = from;
  move.position(0, 3) = 10.0;
  move.position(0, 4) = -15.0;
  move.position(0, 5) = 6.0;
  TrajectoryPiece rest;
  rest.start_time = start + 1.0;
  rest.position.col(0) = from + Vec3::UnitX();
  return Trajectory({move, rest});
}

/// Plans the metre above, starting `start_delay` after the host's earliest start, asks for the
/// given delay check and records what each validate() saw. With `reject_candidates`, a validation
/// rejects as soon as another agent's uncommitted candidate has arrived (a conflict, for the test).
class ScriptedPlanner final : public Planner {
 public:
  ScriptedPlanner(DelayCheck check, double start_delay, bool reject_candidates)
      : check_(check), start_delay_(start_delay), reject_candidates_(reject_candidates) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  PlanResult plan(const PlanningProblem& problem, const Deadline&) override {
    PlanResult result;
    result.status = PlanStatus::exact;
    result.trajectory =
        rest_to_rest_metre(problem.earliest_start + start_delay_, problem.state.position);
    result.delay_check = check_;
    return result;
  }
  Validation validate(const PlanningProblem&, const Trajectory&,
                      const std::vector<SharedTrajectory>& arrived) override {
    arrived_per_call.push_back(arrived.size());
    last_arrived = arrived;
    for (const SharedTrajectory& message : arrived)
      if (reject_candidates_ && !message.committed)
        return {false, "a candidate of agent " + std::to_string(message.agent)};
    return {};
  }
  std::vector<std::size_t> arrived_per_call;
  std::vector<SharedTrajectory> last_arrived;

 private:
  DelayCheck check_;
  double start_delay_;
  bool reject_candidates_;
};

class NoSensing final : public Sensing {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void poll(double, std::vector<Measurement>&) override {}
};

class NoPredictor final : public Predictor {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  std::unique_ptr<TrackFilter> create_filter(const Measurement&) override { return nullptr; }
};

/// Keeps every plan record, and where each agent is at every step.
class Recorder final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void on_plan(const PlanRecord& plan) override { plans.push_back(plan); }
  void on_step(const StepRecord& step) override {
    steps.push_back(step);
    if (stop_at_step > 0 && steps.size() == stop_at_step && stop != nullptr) *stop = SIGINT;
  }
  void abort_run(const RunMetrics& metrics, const std::string& reason) override {
    aborted_after = metrics.duration;
    abort_reason = reason;
  }
  const StepRecord& step_at(double t) const {
    for (const StepRecord& step : steps)
      if (std::abs(step.time - t) < 1e-6) return step;
    throw std::out_of_range("no step at t = " + std::to_string(t));
  }
  std::vector<PlanRecord> plans;
  std::vector<StepRecord> steps;
  std::atomic<int>* stop = nullptr;  ///< set to SIGINT after stop_at_step steps, as a handler would
  std::size_t stop_at_step = 0;
  double aborted_after = -1.0;
  std::string abort_reason;
};

const std::string kTwoAgents =
    "clock: {mode: sim, step: 0.01, max_duration: 1.5}\n"
    "planning: {latency: fixed, fixed_latency: 0.05, budget: 1.0}\n"
    "sensing: {plugin: none}\n"
    "predictors: {none: {plugin: none}}\n"
    "planners: {scripted: {plugin: scripted}}\n"
    "comm: {delay: 0.03}\n"
    "agents:\n"
    "  - {name: uav0, start: [0, 0, 1], goal: [50, 0, 1], replan_period: 10, predictor: none, "
    "planner: scripted}\n"
    "  - {name: uav1, start: [0, 5, 1], goal: [50, 5, 1], replan_period: 10, predictor: none, "
    "planner: scripted}\n";

struct ScriptedRun {
  std::vector<std::shared_ptr<ScriptedPlanner>> planners;
  std::shared_ptr<Recorder> recorder = std::make_shared<Recorder>();
  RunMetrics metrics;
};

Pipeline pipeline_with(const std::vector<std::shared_ptr<ScriptedPlanner>>& planners,
                       const std::shared_ptr<Recorder>& recorder,
                       const std::string& yaml = kTwoAgents) {
  Pipeline pipeline;
  pipeline.spec = parse_pipeline(yaml, "two_agents.yaml", ".");
  pipeline.seed = 1;
  pipeline.sensing = {"sensing", nullptr, std::make_shared<NoSensing>()};
  for (std::size_t i = 0; i < planners.size(); ++i)
    pipeline.agents.push_back({{"predictor", nullptr, std::make_shared<NoPredictor>()},
                               {"planner", nullptr, planners[i]}});
  pipeline.outputs.push_back({"recorder", nullptr, recorder});
  return pipeline;
}

ScriptedRun run_with(const std::vector<std::shared_ptr<ScriptedPlanner>>& planners,
                     const std::string& yaml = kTwoAgents) {
  ScriptedRun run;
  run.planners = planners;
  Pipeline pipeline = pipeline_with(planners, run.recorder, yaml);
  run.metrics = run_pipeline(pipeline);
  return run;
}

const PlanRecord& plan_of(const ScriptedRun& run, AgentIndex agent) {
  for (const PlanRecord& plan : run.recorder->plans)
    if (plan.agent == agent) return plan;
  throw std::out_of_range("no plan of agent " + std::to_string(agent));
}

const DelayCheck kCheck{kDelayCheck, kRechecks};

TEST(RunLoopDelayCheck, TheCandidateIsCommittedAndFlownOnlyAfterTheCheck) {
  const auto planner = std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, false);
  const ScriptedRun run =
      run_with({planner, std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, false)});
  const PlanRecord& plan = plan_of(run, 0);
  EXPECT_TRUE(plan.committed) << plan.reason;
  EXPECT_NEAR(plan.commit_time, kLatency + kDelayCheck, kTolerance);
  // Validated at publication, then at each of the 5 instants. The other agent's start message
  // (t = 0) arrived at 0.03, while planning; its candidate (published at 0.05) at 0.08.
  EXPECT_THAT(planner->arrived_per_call, ElementsAre(1u, 1u, 2u, 2u, 2u, 2u));
  // Until the commit the agent holds its start; then it flies the metre from 0.15 on:
  // x(0.5) = 10/8 - 15/16 + 6/32 = 0.5.
  EXPECT_EQ(run.recorder->step_at(0.14).agents[0].position, Vec3(0, 0, 1));
  EXPECT_NEAR(run.recorder->step_at(0.65).agents[0].position.x(), 0.5, 1e-9);
  EXPECT_EQ(run.metrics.agents[0].commits, 1);
}

/// Six agents replanning every 0.1 s, staggered, each plan with a delay check: plans of several
/// agents are in flight at every instant.
const std::string kSixStaggeredAgents = [] {
  std::string yaml =
      "clock: {mode: sim, step: 0.01, max_duration: 1.5}\n"
      "planning: {latency: fixed, fixed_latency: 0.05, budget: 1.0, replan_phase: staggered}\n"
      "sensing: {plugin: none}\n"
      "predictors: {none: {plugin: none}}\n"
      "planners: {scripted: {plugin: scripted}}\n"
      "comm: {delay: 0.03}\n"
      "agents:\n";
  for (int i = 0; i < 6; ++i)
    yaml += "  - {name: uav" + std::to_string(i) + ", start: [0, " + std::to_string(2 * i) +
            ", 1], goal: [50, " + std::to_string(2 * i) +
            ", 1], replan_period: 0.1, predictor: none, planner: scripted}\n";
  return yaml;
}();

TEST(RunLoopThreads, EveryAgentSeesAndDoesTheSameWhateverTheThreadCount) {
  const auto run_on = [](int threads) {
    ScriptedRun run;
    for (int i = 0; i < 6; ++i)
      run.planners.push_back(std::make_shared<ScriptedPlanner>(DelayCheck{0.02, 2}, 0.02, i == 3));
    Pipeline pipeline = pipeline_with(run.planners, run.recorder, kSixStaggeredAgents);
    RunControls controls;
    controls.threads = threads;
    run.metrics = run_pipeline(pipeline, controls);
    return run;
  };
  const ScriptedRun one = run_on(1);
  ASSERT_GT(one.recorder->plans.size(), 50U);
  for (const int threads : {2, 4}) {
    const ScriptedRun many = run_on(threads);
    ASSERT_EQ(many.recorder->plans.size(), one.recorder->plans.size()) << threads << " threads";
    for (std::size_t k = 0; k < one.recorder->plans.size(); ++k) {
      const PlanRecord& a = one.recorder->plans[k];
      const PlanRecord& b = many.recorder->plans[k];
      EXPECT_EQ(b.agent, a.agent) << "plan record " << k << ", " << threads << " threads";
      EXPECT_EQ(b.time, a.time) << "plan record " << k;
      EXPECT_EQ(b.commit_time, a.commit_time) << "plan record " << k;
      EXPECT_EQ(b.committed, a.committed) << "plan record " << k;
      EXPECT_EQ(b.reason, a.reason) << "plan record " << k;
    }
    for (std::size_t i = 0; i < one.planners.size(); ++i)
      EXPECT_EQ(many.planners[i]->arrived_per_call, one.planners[i]->arrived_per_call)
          << "agent " << i << ", " << threads << " threads";
    ASSERT_EQ(many.recorder->steps.size(), one.recorder->steps.size());
    for (std::size_t k = 0; k < one.recorder->steps.size(); ++k)
      for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(many.recorder->steps[k].agents[i].position,
                  one.recorder->steps[k].agents[i].position);
  }
}

/// Its first plan flies the metre above, taking `first_plan_seconds` of wall time; each later one
/// keeps the committed trajectory from the earliest start on (so that it is always accepted).
class SlowFirstPlanner final : public Planner {
 public:
  explicit SlowFirstPlanner(double first_plan_seconds) : first_plan_seconds_(first_plan_seconds) {}
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  PlanResult plan(const PlanningProblem& problem, const Deadline&) override {
    PlanResult result;
    result.status = PlanStatus::exact;
    if (plans_++ > 0) {
      result.trajectory = problem.committed.after(problem.earliest_start);
      return result;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(first_plan_seconds_));
    result.trajectory = rest_to_rest_metre(problem.earliest_start, problem.state.position);
    return result;
  }

 private:
  double first_plan_seconds_;
  int plans_ = 0;
};

/// Keeps every plan record, and how late each step reached the outputs on the wall clock: its wall
/// time minus the run's start plus the step's time.
class WallClockRecorder final : public Output {
 public:
  ParamSchema parameters() const override { return {}; }
  void configure(const Params&, const PluginContext&) override {}
  void begin_run(const RunInfo&) override { start_ = std::chrono::steady_clock::now(); }
  void on_plan(const PlanRecord& plan) override { plans.push_back(plan); }
  void on_step(const StepRecord& step) override {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    lateness.push_back(wall - step.time);
  }
  std::vector<PlanRecord> plans;
  std::vector<double> lateness;

 private:
  std::chrono::steady_clock::time_point start_;
};

// On the real-time clock with measured latency, one agent's plan that takes 1 s must neither stall
// the loop (the outputs' stream) nor the other agent's replans: the loop takes each plan back at
// the first step after it returns. The bound on how late a step reaches the outputs, 0.5 s, is
// half the slow plan: a loop that waited for it would be 1 s late, one that does not is late by
// far less even on a loaded machine (the live-loop tests measure it).
TEST(RunLoopThreads, OnTheRealTimeClockASlowPlanHoldsUpNeitherTheLoopNorTheOtherAgents) {
  const std::string yaml =
      "clock: {mode: realtime, step: 0.01, max_duration: 1.6}\n"
      "planning: {latency: measured, budget: 5.0}\n"
      "sensing: {plugin: none}\n"
      "predictors: {none: {plugin: none}}\n"
      "planners: {slow: {plugin: slow}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 1], goal: [50, 0, 1], replan_period: 10, predictor: none, "
      "planner: slow}\n"
      "  - {name: uav1, start: [0, 5, 1], goal: [50, 5, 1], replan_period: 0.1, predictor: none, "
      "planner: slow}\n";
  Pipeline pipeline;
  pipeline.spec = parse_pipeline(yaml, "slow_plan.yaml", ".");
  pipeline.seed = 1;
  pipeline.sensing = {"sensing", nullptr, std::make_shared<NoSensing>()};
  for (const double first_plan : {1.0, 0.0})
    pipeline.agents.push_back(
        {{"predictor", nullptr, std::make_shared<NoPredictor>()},
         {"planner", nullptr, std::make_shared<SlowFirstPlanner>(first_plan)}});
  const auto recorder = std::make_shared<WallClockRecorder>();
  pipeline.outputs.push_back({"recorder", nullptr, recorder});
  RunControls controls;
  controls.threads = 3;  // the loop's and two workers: the slow plan holds one
  run_pipeline(pipeline, controls);

  ASSERT_GT(recorder->lateness.size(), 100U);
  EXPECT_LT(*std::max_element(recorder->lateness.begin(), recorder->lateness.end()), 0.5)
      << "the loop waited for the slow plan";
  double slow_commit = -1.0;
  int quick_commits_meanwhile = 0;
  for (const PlanRecord& plan : recorder->plans)
    if (plan.agent == 0) slow_commit = plan.commit_time;
  ASSERT_GE(slow_commit, 1.0) << "the slow plan is settled after it returns";
  for (const PlanRecord& plan : recorder->plans)
    if (plan.agent == 1 && plan.committed && plan.commit_time < slow_commit)
      ++quick_commits_meanwhile;
  EXPECT_GE(quick_commits_meanwhile, 5) << "uav1 kept replanning every 0.1 s meanwhile";
}

TEST(RunLoopThreads, AThreadCountOutsideItsRangeStopsTheRunNamingIt) {
  Pipeline pipeline = pipeline_with({std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false),
                                     std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false)},
                                    std::make_shared<Recorder>());
  RunControls controls;
  controls.threads = 0;
  try {
    run_pipeline(pipeline, controls);
    ADD_FAILURE() << "0 threads accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("planning threads must be 1 to 256, got 0"));
  }
}

TEST(RunLoopDelayCheck, AConflictArrivingDuringTheCheckDiscardsTheCandidate) {
  const auto accepting = std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, false);
  const auto rejecting = std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, true);
  const ScriptedRun run = run_with({accepting, rejecting});
  // uav0's candidate reaches uav1 at 0.08: uav1's checks at 0.05 and 0.07 pass, the one at 0.09
  // rejects, and no later one is made.
  EXPECT_THAT(rejecting->arrived_per_call, ElementsAre(1u, 1u, 2u));
  const PlanRecord& refused = plan_of(run, 1);
  EXPECT_FALSE(refused.committed);
  EXPECT_THAT(refused.reason,
              HasSubstr("rejected by the planner's validation: a candidate of agent 0"));
  EXPECT_EQ(run.recorder->step_at(1.0).agents[1].position, Vec3(0, 5, 1))
      << "uav1 moved on a discarded candidate";
  EXPECT_EQ(run.metrics.agents[1].commits, 0);
  EXPECT_TRUE(plan_of(run, 0).committed);
  // uav1's discarded candidate is not retracted: uav0 hears nothing more from it.
  EXPECT_THAT(accepting->arrived_per_call, ElementsAre(1u, 1u, 2u, 2u, 2u, 2u));
}

TEST(RunLoopDelayCheck, ACandidateStartingBeforeTheCheckEndsIsRefusedAsLate) {
  // Starts at the earliest start (0.05), as if there were no delay check: it cannot be committed
  // at 0.15.
  const auto hasty = std::make_shared<ScriptedPlanner>(kCheck, 0.0, false);
  const ScriptedRun run =
      run_with({hasty, std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, false)});
  const PlanRecord& plan = plan_of(run, 0);
  EXPECT_FALSE(plan.committed);
  EXPECT_THAT(plan.reason, HasSubstr("late: the candidate starts at t = 0.0500 s, before it could "
                                     "be committed at t = 0.1500 s"));
}

TEST(RunLoopDelayCheck, WithoutACheckTheCandidateIsCommittedAtOnce) {
  const auto planner = std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false);
  const ScriptedRun run =
      run_with({planner, std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false)});
  EXPECT_THAT(planner->arrived_per_call, ElementsAre(1u));
  EXPECT_TRUE(plan_of(run, 0).committed);
  EXPECT_NEAR(plan_of(run, 0).commit_time, kLatency, kTolerance);
}

TEST(RunLoopClockOffsets, MessagesAreStampedInTheSendersAndTheReceiversClocks) {
  // uav0's clock is 0.5 s ahead, uav1's 0.2 s behind. uav0's start message (sent at run time 0,
  // arriving at 0.03) reaches uav1 stamped sent 0.5, received 0.03 - 0.2 = -0.17.
  std::string yaml = kTwoAgents;
  const std::string comm = "comm: {delay: 0.03}\n";
  yaml.replace(yaml.find(comm), comm.size(), "comm: {delay: 0.03, clock_offsets: [0.5, -0.2]}\n");
  const auto receiver = std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false);
  run_with({std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false), receiver}, yaml);
  ASSERT_EQ(receiver->last_arrived.size(), 1u);
  EXPECT_NEAR(receiver->last_arrived[0].sent_time, 0.5, kTolerance);
  EXPECT_NEAR(receiver->last_arrived[0].received_time, -0.17, kTolerance);
}

TEST(RunLoopDelayCheck, AnInvalidCheckIsRefusedNamingWhatIsAllowed) {
  const auto planner =
      std::make_shared<ScriptedPlanner>(DelayCheck{kDelayCheck, 0}, kDelayCheck, false);
  const ScriptedRun run =
      run_with({planner, std::make_shared<ScriptedPlanner>(kCheck, kDelayCheck, false)});
  EXPECT_TRUE(planner->arrived_per_call.empty())
      << "an invalid candidate is neither published nor validated";
  EXPECT_THAT(plan_of(run, 0).reason, HasSubstr("at least one recheck when it is > 0"));
}

/// The time of each plan() call of `agent`.
std::vector<double> plan_times(const ScriptedRun& run, AgentIndex agent) {
  std::vector<double> times;
  for (const PlanRecord& plan : run.recorder->plans)
    if (plan.agent == agent) times.push_back(plan.time);
  return times;
}

TEST(RunLoopReplanPhase, StaggeredAgentsFirstReplanAtTheirShareOfThePeriod) {
  // Two agents replanning every 0.6 s for 1.4 s: aligned, both plan at 0, 0.6 and 1.2;
  // staggered, uav1 plans half a period later, at 0.3 and 0.9.
  std::string yaml = kTwoAgents;
  yaml.replace(yaml.find("max_duration: 1.5"), 17, "max_duration: 1.4");
  for (std::size_t at = yaml.find("replan_period: 10"); at != std::string::npos;
       at = yaml.find("replan_period: 10"))
    yaml.replace(at, 17, "replan_period: 0.6");
  const auto times_with = [&yaml](const std::string& phase) {
    std::string text = yaml;
    const std::string planning = "planning: {latency: fixed, fixed_latency: 0.05, budget: 1.0}\n";
    text.replace(text.find(planning), planning.size(),
                 "planning: {latency: fixed, fixed_latency: 0.05, budget: 1.0, replan_phase: " +
                     phase + "}\n");
    const ScriptedRun run = run_with({std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false),
                                      std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false)},
                                     text);
    return std::vector<std::vector<double>>{plan_times(run, 0), plan_times(run, 1)};
  };
  const auto near = [](double expected) { return ::testing::DoubleNear(expected, kTolerance); };
  const auto aligned = times_with("aligned");
  EXPECT_THAT(aligned[0], ElementsAre(near(0.0), near(0.6), near(1.2)));
  EXPECT_THAT(aligned[1], ElementsAre(near(0.0), near(0.6), near(1.2)));
  const auto staggered = times_with("staggered");
  EXPECT_THAT(staggered[0], ElementsAre(near(0.0), near(0.6), near(1.2)));
  EXPECT_THAT(staggered[1], ElementsAre(near(0.3), near(0.9)));
}

TEST(RunLoopStop, AStopRequestEndsTheRunAtTheNextStepAndTheOutputsAreToldWhy) {
  std::atomic<int> stop{0};
  const auto recorder = std::make_shared<Recorder>();
  recorder->stop = &stop;
  recorder->stop_at_step = 51;  // set while the step at t = 0.5 s is emitted
  Pipeline pipeline = pipeline_with({std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false),
                                     std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false)},
                                    recorder);
  RunControls controls;
  controls.stop_signal = &stop;
  try {
    run_pipeline(pipeline, controls);
    FAIL() << "the run went on after the stop request";
  } catch (const RunInterrupted& interrupted) {
    EXPECT_THAT(interrupted.what(), HasSubstr("stopped by signal 2"));
    EXPECT_THAT(interrupted.what(), HasSubstr("at t = 0.510 s"));
  }
  EXPECT_EQ(recorder->steps.size(), 51u);
  EXPECT_NEAR(recorder->aborted_after, 0.51, kTolerance);
  EXPECT_THAT(recorder->abort_reason, HasSubstr("stopped by signal 2"));
}

TEST(RunLoopTally, ReasonsThatDifferOnlyInTheirNumbersAreOne) {
  ReplanTally tally;
  tally.add("");
  tally.add("does not end at rest: speed 1.5 m/s");
  tally.add("does not end at rest: speed 1.25e-3 m/s");
  tally.add("late: the candidate starts at t = 0.0500 s");
  tally.add("no solution (timeout): search stopped");
  tally.add("rejected by the planner's validation: a candidate of agent 2");
  tally.add("does not end at rest: speed -4 m/s");
  EXPECT_EQ(tally.replans, 7);
  EXPECT_EQ(tally.not_committed, 6);
  ASSERT_EQ(tally.reasons.size(), ReplanTally::kReasonsKept);
  EXPECT_EQ(tally.reasons[0].example, "does not end at rest: speed 1.5 m/s");
  EXPECT_EQ(tally.reasons[0].count, 3);
  EXPECT_EQ(tally.reasons[1].count, 1);
  EXPECT_EQ(tally.reasons[2].example, "no solution (timeout): search stopped");
  EXPECT_EQ(tally.other, 1);
}

TEST(RunLoopTally, EveryRefusalOfARunIsCounted) {
  // A check of zero rechecks is refused at publication, every time.
  std::vector<ReplanTally> tallies;
  RunControls controls;
  controls.tallies = &tallies;
  const auto recorder = std::make_shared<Recorder>();
  Pipeline pipeline = pipeline_with(
      {std::make_shared<ScriptedPlanner>(DelayCheck{kDelayCheck, 0}, kDelayCheck, false),
       std::make_shared<ScriptedPlanner>(DelayCheck{}, 0.0, false)},
      recorder);
  run_pipeline(pipeline, controls);
  ASSERT_EQ(tallies.size(), 2u);
  EXPECT_EQ(tallies[0].replans, 1);
  EXPECT_EQ(tallies[0].not_committed, 1);
  ASSERT_EQ(tallies[0].reasons.size(), 1u);
  EXPECT_THAT(tallies[0].reasons[0].example, HasSubstr("invalid delay check"));
  EXPECT_EQ(tallies[1].not_committed, 0);
}

}  // namespace
}  // namespace foresight
