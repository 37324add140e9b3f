// The SDK's planner conformance suite must be able to fail: each deliberately broken planner below
// must draw a failure that names what is wrong, and the correct one must draw none.
#include "foresight/testing/planner_conformance.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "foresight/minimum_jerk.hpp"

namespace foresight {
namespace {

enum class PlannerFlaw {
  none,
  ends_moving,          ///< its candidates stop short of their end: they end moving
  throws,               ///< plan() throws
  starts_now,           ///< starts at `now`, before earliest_start
  ignores_velocity,     ///< starts at rest wherever the committed trajectory is
  too_fast,             ///< flies faster than the limit it declares
  judges_last_planned,  ///< validate() checks the last candidate planned, not the one given
  refuses_own,          ///< validate() rejects every candidate
  remembers_cycles,     ///< a counter that survives cleanup() changes its plans
  no_input_checks,      ///< plans for a NaN goal as for any other goal
  silent_failure,       ///< fails in free space without saying why
  shares_scratch,       ///< keeps what it plans for in a scratch shared by every instance
};

KinematicLimits limits_of(PlannerFlaw flaw) {
  KinematicLimits limits;
  limits.max_speed = flaw == PlannerFlaw::too_fast ? 4.0 : 3.0;
  limits.max_acceleration = 3.0;
  return limits;
}

/// A minimum-jerk flight to the goal from earliest_start; validate() refuses a candidate that
/// passes within both radii of an agent that arrived.
class FlawedPlanner final : public Planner {
 public:
  explicit FlawedPlanner(PlannerFlaw flaw) : flaw_(flaw) {}
  ParamSchema parameters() const override {
    ParamSchema schema;
    schema.add(ParamSpec::real("v_max", 3.0, "the declared speed limit").greater_than(0.0));
    return schema;
  }
  void configure(const Params&, const PluginContext&) override {
    if (flaw_ != PlannerFlaw::remembers_cycles) cycle_offset_ = 0.0;
  }
  void cleanup() override { cycle_offset_ += 0.1; }

  /// A start delay of 0.01 s per body in the problem, passed through a scratch all instances
  /// share: alone, always the problem's own; with instances planning at once, another's.
  static double scratch_delay(const PlanningProblem& problem) {
    static std::atomic<std::size_t> shared_scratch{0};
    shared_scratch = problem.obstacles.size() + problem.others.size();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return 0.01 * static_cast<double>(shared_scratch.load());
  }

  PlanResult plan(const PlanningProblem& problem, const Deadline&) override {
    if (flaw_ == PlannerFlaw::throws) throw std::runtime_error("the planner broke");
    PlanResult result;
    const bool malformed = !problem.goal.allFinite() || !std::isfinite(problem.earliest_start);
    if (problem.committed.empty() || (malformed && flaw_ != PlannerFlaw::no_input_checks)) {
      result.status = PlanStatus::invalid_input;
      result.message = "a malformed problem";
      return result;
    }
    if (flaw_ == PlannerFlaw::silent_failure) return result;  // infeasible, no message
    const double start = (flaw_ == PlannerFlaw::starts_now ? problem.now : problem.earliest_start) +
                         (flaw_ == PlannerFlaw::remembers_cycles ? cycle_offset_ : 0.0) +
                         (flaw_ == PlannerFlaw::shares_scratch ? scratch_delay(problem) : 0.0);
    TrajectoryPoint from = problem.committed.at(start);
    if (flaw_ == PlannerFlaw::ignores_velocity) from.velocity = from.acceleration = Vec3::Zero();
    const std::optional<Trajectory> flight = flight_to_rest(from, problem.goal, limits_of(flaw_));
    if (!flight) {
      result.message = "no flight within the limits";
      return result;
    }
    result.status = PlanStatus::exact;
    result.trajectory = *flight;
    if (flaw_ == PlannerFlaw::ends_moving) {
      TrajectoryPiece cut = flight->pieces().front();
      cut.duration *= 0.5;
      result.trajectory = Trajectory({cut});
    }
    last_ = result.trajectory;
    return result;
  }

  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) override {
    if (flaw_ == PlannerFlaw::refuses_own) return {false, "never"};
    const Trajectory& judged = flaw_ == PlannerFlaw::judges_last_planned ? last_ : candidate;
    for (const SharedTrajectory& other : arrived)
      for (double t = judged.start_time(); t <= judged.end_time(); t += 0.05)
        if ((judged.position(t) - other.trajectory.position(t)).norm() <
            problem.radius + other.radius)
          return {false, "too close to agent " + std::to_string(other.agent)};
    return {};
  }

 private:
  PlannerFlaw flaw_;
  double cycle_offset_ = 0.0;
  Trajectory last_;
};

/// The messages of the failures the conformance suite reports for `flaw`.
std::string failures_of_planner(PlannerFlaw flaw) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    FlawedPlanner planner(flaw);
    testing::PlannerConformanceOptions options;
    options.another_instance = [flaw] { return std::make_unique<FlawedPlanner>(flaw); };
    options.limits.max_speed = 3.0;
    options.limits.max_acceleration = 3.0;
    testing::expect_planner_conforms(planner, options);
  }
  std::string messages;
  for (int i = 0; i < results.size(); ++i)
    messages += std::string(results.GetTestPartResult(i).message()) + "\n";
  return messages;
}

TEST(PlannerConformance, PassesACorrectPlanner) {
  EXPECT_EQ(failures_of_planner(PlannerFlaw::none), "");
}

TEST(PlannerConformance, CatchesEachKindOfBrokenPlanner) {
  const struct {
    PlannerFlaw flaw;
    const char* expected;
  } cases[] = {
      {PlannerFlaw::ends_moving,
       "free space: the host would refuse the candidate: does not end at rest"},
      {PlannerFlaw::throws, "free space: plan() threw: the planner broke"},
      {PlannerFlaw::starts_now, "the host would refuse the candidate: late"},
      {PlannerFlaw::ignores_velocity,
       "the flight, replan 2: the host would refuse the candidate: discontinuous: velocity at the "
       "candidate's start jumps"},
      {PlannerFlaw::too_fast, "the speed peaks at 4 m/s, above its limit 3 m/s"},
      {PlannerFlaw::judges_last_planned,
       "validate() gave another verdict on the same candidate after another plan()"},
      {PlannerFlaw::refuses_own, "validate() refused the candidate plan() just returned"},
      {PlannerFlaw::remembers_cycles, "plan() gave another candidate after configure()"},
      {PlannerFlaw::no_input_checks,
       "a problem with a NaN goal: plan() returned infeasible, expected invalid_input"},
      {PlannerFlaw::silent_failure, "free space: plan() returned infeasible without a message"},
      {PlannerFlaw::shares_scratch, "does the planner share state between instances?"},
  };
  for (const auto& c : cases) {
    const std::string failures = failures_of_planner(c.flaw);
    EXPECT_NE(failures.find(c.expected), std::string::npos)
        << "flaw " << static_cast<int>(c.flaw) << " should report \"" << c.expected
        << "\"; reported:\n"
        << failures;
  }
}

}  // namespace
}  // namespace foresight
