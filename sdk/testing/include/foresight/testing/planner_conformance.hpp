// Planner conformance: the contract of planner.hpp checked on a planner plugin, for plugin authors
// to run from their own GoogleTest suites.
//
//   TEST(MyPlanner, Conforms) {
//     my::MyPlanner planner;
//     foresight::testing::PlannerConformanceOptions options;
//     options.limits.max_speed = 5.0;  // what the planner's configuration promises
//     foresight::testing::expect_planner_conforms(planner, options);
//   }
//
// It poses the problems of planning_problems.hpp: free space, an obstacle crossing the path,
// another agent crossing it, and a flight replanned every replan_period from the trajectory it
// committed (toward a goal that moves halfway). Each group of checks runs on a planner fresh from
// configure() (configure, activate, the checks, deactivate, cleanup), so that what a stateful
// planner learned from one problem does not carry into the next, and the whole set runs twice. For
// every result it checks that
//   - plan() returns a status and does not throw; a failure says why in its message;
//   - a solution passes the host's own commit check (commit_check.hpp: starts no earlier than
//     earliest_start and its delay check, continues the committed trajectory, continuous, ends at
//     rest), asks for a valid delay check, and keeps the limits the options declare;
//   - validate() accepts the candidate plan() just returned when nothing new has arrived (at the
//     publication instant and at each delay-check instant), and when only an agent 100 m away has;
//   - validate() judges the candidate it is given: its verdicts on a candidate with an agent
//     hovering on its path are the same before and after another plan();
//   - the same configuration, seed and problem give the same candidate in both rounds;
//   - given `another_instance`, instances planning at once on their own threads give the
//     candidates one instance gives alone (plugin.hpp, "Threads");
// that free space and every replan of the flight have a solution; that an expired deadline gives a
// status (timeout, or a solution that keeps the contract); and that malformed problems (a goal
// that is not finite, no committed trajectory, an earliest_start that is not finite) give
// invalid_input, while problems with a malformed part a planner may ignore (a negative radius, a
// forecast without grid points or with a NaN mean, another agent without a trajectory) give a
// status and no broken solution. Failures go through GoogleTest and name the problem concerned.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "foresight/commit_check.hpp"
#include "foresight/deadline.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/params.hpp"
#include "foresight/planner.hpp"
#include "foresight/testing/planning_problems.hpp"
#include "foresight/testing/plugin_checks.hpp"

namespace foresight::testing {

struct PlannerConformanceOptions {
  /// Parameter values given to the plugin; resolve() fills in the defaults of the rest.
  std::map<std::string, ParamValue> params;
  /// Handed to configure(); a logger is supplied when it has none.
  PluginContext context;
  /// The limits the planner's configuration promises; every candidate is checked against them
  /// (infinite ones are not checked).
  KinematicLimits limits;
  double limit_tolerance = 1e-6;  ///< relative slack on the limits
  /// The problems: the agent flies from start to goal; the host charges `latency` for a plan.
  Vec3 start = Vec3(0.0, 0.0, 1.0);
  Vec3 goal = Vec3(10.0, 0.0, 1.0);
  double radius = 0.2;
  double latency = 0.1;
  int flight_replans = 4;
  double replan_period = 0.5;
  /// Wall-clock budget of each plan(); the candidates must not depend on it (determinism).
  double budget = 10.0;
  /// Makes another unconfigured instance of the planner under test. Given, the suite also checks
  /// plugin.hpp's "Threads" contract: kInstancesAtOnce instances, configured alike, each on its
  /// own thread and each taking the problems in its own order, plan them at the same time, and
  /// each must give the candidates one instance gives alone. A planner that keeps state outside
  /// its instance (a static scratch buffer, say) fails it.
  std::function<std::unique_ptr<Planner>()> another_instance;
};

namespace detail::planner_conformance {

struct Scenario {
  std::string name;
  PlanningProblem problem;
};

/// The result of one call into the planner: what it returned, or what it threw.
struct Call {
  PlanResult result;
  std::string thrown;  ///< empty when plan() returned
};

inline Call plan(Planner& planner, const PlanningProblem& problem, const Deadline& deadline) {
  Call call;
  try {
    call.result = planner.plan(problem, deadline);
  } catch (const std::exception& e) {
    call.thrown = e.what();
  } catch (...) {
    call.thrown = "an exception that is not a std::exception";
  }
  return call;
}

/// validate() at the publication instant and at each delay-check instant, as the host calls it;
/// the verdicts, or nullopt (with a failure) when it threw.
inline std::optional<std::vector<Validation>> validations(
    Planner& planner, const std::string& name, const PlanningProblem& problem,
    const PlanResult& result, const std::vector<SharedTrajectory>& arrived) {
  const int calls = 1 + (result.delay_check.duration > 0.0 ? result.delay_check.rechecks : 0);
  std::vector<Validation> verdicts;
  for (int i = 0; i < calls; ++i) {
    try {
      verdicts.push_back(planner.validate(problem, result.trajectory, arrived));
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": validate() threw: " << e.what();
      return std::nullopt;
    }
    if (!verdicts.back().accepted) break;  // the host discards the candidate at once
  }
  return verdicts;
}

inline std::string describe(const std::vector<Validation>& verdicts) {
  std::string text;
  for (const Validation& v : verdicts)
    text += (text.empty() ? "" : ", ") +
            (v.accepted ? std::string("accepted") : "rejected (" + v.reason + ")");
  return text;
}

inline bool same_verdicts(const std::vector<Validation>& a, const std::vector<Validation>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].accepted != b[i].accepted) return false;
  return true;
}

inline bool identical(const Trajectory& a, const Trajectory& b) {
  if (a.pieces().size() != b.pieces().size()) return false;
  for (std::size_t i = 0; i < a.pieces().size(); ++i) {
    const TrajectoryPiece& p = a.pieces()[i];
    const TrajectoryPiece& q = b.pieces()[i];
    if (p.start_time != q.start_time || p.duration != q.duration || p.position != q.position ||
        p.yaw != q.yaw)
      return false;
  }
  return true;
}

/// Every check of one result (see the file comment); `require_solution` for problems any planner
/// must solve. True when the result is a solution the host would commit.
inline bool expect_valid_result(Planner& planner, const std::string& name,
                                const PlanningProblem& problem, const Call& call,
                                const PlannerConformanceOptions& options, bool require_solution) {
  if (!call.thrown.empty()) {
    ADD_FAILURE() << name << ": plan() threw: " << call.thrown
                  << " (a planner returns a status: infeasible, timeout or invalid_input with a "
                     "message; the host records an exception as a crash)";
    return false;
  }
  const PlanResult& result = call.result;
  if (result.status == PlanStatus::crash) {
    ADD_FAILURE() << name
                  << ": plan() returned `crash`, the host's status for a planner that threw";
    return false;
  }
  if (!has_solution(result.status)) {
    EXPECT_FALSE(result.message.empty()) << name << ": plan() returned " << to_string(result.status)
                                         << " without a message saying why";
    if (require_solution)
      ADD_FAILURE() << name << ": plan() found no solution (" << to_string(result.status) << ": "
                    << result.message << ")";
    return false;
  }
  if (result.trajectory.empty()) {
    ADD_FAILURE() << name << ": plan() returned " << to_string(result.status)
                  << " with an empty trajectory";
    return false;
  }
  const DelayCheck& check = result.delay_check;
  if (!(std::isfinite(check.duration) && check.duration >= 0.0) ||
      (check.duration > 0.0 && check.rechecks < 1)) {
    ADD_FAILURE() << name << ": the plan asks for an invalid delay check (duration "
                  << check.duration << " s, " << check.rechecks
                  << " rechecks; allowed: a finite duration >= 0, and at least one recheck when "
                     "it is > 0)";
    return false;
  }
  const std::string refusal =
      commit_refusal(problem.committed, result.trajectory, earliest_commit(problem, result));
  if (!refusal.empty()) {
    ADD_FAILURE() << name << ": the host would refuse the candidate: " << refusal;
    return false;
  }
  const std::string excess =
      limit_violation(result.trajectory, options.limits, options.limit_tolerance);
  EXPECT_EQ(excess, "") << name << ": the candidate breaks the limits the planner declares";
  const std::optional<std::vector<Validation>> verdicts =
      validations(planner, name, problem, result, {});
  if (!verdicts) return false;
  if (!verdicts->back().accepted) {
    ADD_FAILURE() << name
                  << ": validate() refused the candidate plan() just returned, with nothing new "
                     "arrived: "
                  << describe(*verdicts);
    return false;
  }
  return excess.empty();
}

inline std::vector<Scenario> scenarios(const PlannerConformanceOptions& o) {
  const PlanningProblem free_space = problem_from_rest(o.start, o.goal, 0.0, o.latency, o.radius);
  const Vec3 middle = 0.5 * (o.start + o.goal);
  const Vec3 across = (o.goal - o.start).cross(Vec3::UnitZ()).normalized();
  std::vector<Scenario> list{{"free space", free_space}};
  Scenario crossing{"a crossing obstacle", free_space};
  // Crosses the straight path at its middle 3 s from now, at 2 m/s.
  crossing.problem.obstacles.push_back(
      moving_obstacle(1, middle - 6.0 * across, 2.0 * across, free_space.now));
  list.push_back(crossing);
  Scenario agent{"another agent", free_space};
  // Crosses the straight path three quarters of the way along, 3 s from now, at 2 m/s.
  const Vec3 crossing_point = o.start + 0.75 * (o.goal - o.start);
  agent.problem.others.push_back(other_agent(
      1, crossing_point - 6.0 * across, crossing_point + 6.0 * across, free_space.now, o.radius));
  list.push_back(agent);
  return list;
}

/// The malformed problems: what is wrong, the edit, and whether invalid_input is required.
struct Malformation {
  const char* what;
  std::function<void(PlanningProblem&)> edit;
  bool must_be_invalid_input;
};

inline std::vector<Malformation> malformations() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  return {
      {"a NaN goal", [=](PlanningProblem& p) { p.goal.y() = nan; }, true},
      {"an infinite goal", [=](PlanningProblem& p) { p.goal.x() = inf; }, true},
      {"no committed trajectory", [](PlanningProblem& p) { p.committed = Trajectory(); }, true},
      {"a NaN earliest_start", [=](PlanningProblem& p) { p.earliest_start = nan; }, true},
      {"a negative radius", [](PlanningProblem& p) { p.radius = -1.0; }, false},
      {"a forecast without grid points",
       [](PlanningProblem& p) {
         p.obstacles.push_back(moving_obstacle(9, p.goal, Vec3::Zero(), p.now));
         p.obstacles.back().means.clear();
         p.obstacles.back().covariances.clear();
       },
       false},
      {"a forecast with a NaN mean",
       [=](PlanningProblem& p) {
         p.obstacles.push_back(moving_obstacle(9, p.goal, Vec3::Zero(), p.now));
         p.obstacles.back().means[3].z() = nan;
       },
       false},
      {"another agent without a trajectory",
       [](PlanningProblem& p) {
         p.others.push_back(hovering_agent(9, p.goal, p.now));
         p.others.back().trajectory = Trajectory();
       },
       false},
  };
}

/// The flight: replans every replan_period from what was committed, the goal moving halfway.
inline std::vector<Trajectory> fly(Planner& planner, const PlannerConformanceOptions& o) {
  std::vector<Trajectory> candidates;
  Trajectory committed = Trajectory::hold(0.0, o.start);
  const Vec3 moved_goal = o.goal + 3.0 * (o.goal - o.start).cross(Vec3::UnitZ()).normalized();
  for (int i = 0; i < o.flight_replans; ++i) {
    const double now = i * o.replan_period;
    const std::string name = "the flight, replan " + std::to_string(i + 1);
    const Vec3 goal = 2 * i < o.flight_replans ? o.goal : moved_goal;
    const PlanningProblem problem = problem_on(committed, goal, now, o.latency, o.radius);
    const Call call = plan(planner, problem, Deadline::in_seconds(o.budget));
    if (!expect_valid_result(planner, name, problem, call, o, true)) return candidates;
    const Trajectory& candidate = call.result.trajectory;
    committed = committed.without_past(now).spliced(candidate.start_time(), candidate);
    candidates.push_back(candidate);
  }
  return candidates;
}

/// validate() must judge the candidate it is given, not the last one planned.
inline void expect_validation_of_the_given_candidate(Planner& planner,
                                                     const PlannerConformanceOptions& o) {
  const PlanningProblem first = problem_from_rest(o.start, o.goal, 0.0, o.latency, o.radius);
  const Call call = plan(planner, first, Deadline::in_seconds(o.budget));
  if (!call.thrown.empty() || !has_solution(call.result.status)) return;  // reported elsewhere
  const Trajectory& candidate = call.result.trajectory;
  const double middle = 0.5 * (candidate.start_time() + candidate.end_time());
  const Vec3 away = 100.0 * (o.goal - o.start).cross(Vec3::UnitZ()).normalized();

  const std::string far_name = "free space, validated with an agent 100 m away";
  const auto far = validations(planner, far_name, first, call.result,
                               {hovering_agent(2, candidate.position(middle) + away, first.now)});
  if (!far) return;
  EXPECT_TRUE(far->back().accepted)
      << far_name << ": validate() refused the candidate: " << describe(*far);

  // Both series of verdicts follow a plan(), as the host's do: once of the same problem again,
  // once of a problem 20 m away. Only the candidate judged stays the same.
  const std::vector<SharedTrajectory> blocker{
      hovering_agent(1, candidate.position(middle), first.now, 2.0 * o.radius)};
  const std::string name = "free space, validated with an agent hovering on the candidate's path";
  if (!plan(planner, first, Deadline::in_seconds(o.budget)).thrown.empty()) return;
  const auto before = validations(planner, name, first, call.result, blocker);
  const PlanningProblem elsewhere =
      problem_from_rest(o.start + 0.2 * away, o.goal + 0.2 * away, 0.0, o.latency, o.radius);
  if (!plan(planner, elsewhere, Deadline::in_seconds(o.budget)).thrown.empty()) return;
  const auto after = validations(planner, name, first, call.result, blocker);
  if (!before || !after) return;
  EXPECT_TRUE(same_verdicts(*before, *after))
      << name << ": validate() gave another verdict on the same candidate after another plan() "
      << "(before: " << describe(*before) << "; after: " << describe(*after)
      << "); it must judge the candidate it is given, not the one planned last";
}

/// The problems with a malformed part, and an expired deadline.
inline void expect_statuses_for_malformed_problems(Planner& planner,
                                                   const PlannerConformanceOptions& o) {
  const PlanningProblem free_space = scenarios(o).front().problem;
  const Call expired = plan(planner, free_space, Deadline::in_seconds(0.0));
  expect_valid_result(planner, "free space with an expired deadline", free_space, expired, o,
                      false);
  for (const Malformation& m : malformations()) {
    PlanningProblem problem = free_space;
    m.edit(problem);
    const std::string name = std::string("a problem with ") + m.what;
    const Call call = plan(planner, problem, Deadline::in_seconds(o.budget));
    if (m.must_be_invalid_input && call.thrown.empty() &&
        call.result.status != PlanStatus::invalid_input) {
      ADD_FAILURE() << name << ": plan() returned " << to_string(call.result.status)
                    << ", expected invalid_input";
      continue;
    }
    if (!problem.committed.empty()) {
      expect_valid_result(planner, name, problem, call, o, false);
    } else if (!call.thrown.empty()) {
      ADD_FAILURE() << name << ": plan() threw: " << call.thrown;
    }
  }
}

/// The sessions of checks, each run on a planner fresh from configure() so that what a stateful
/// planner learned in one (RMADER's store of other agents) does not carry into the next. Each
/// returns the candidates it saw, for the determinism check.
inline std::vector<std::function<std::vector<std::optional<Trajectory>>(Planner&)>> sessions(
    const PlannerConformanceOptions& o) {
  using Candidates = std::vector<std::optional<Trajectory>>;
  std::vector<std::function<Candidates(Planner&)>> list;
  for (const Scenario& s : scenarios(o))
    list.push_back([s, o](Planner& planner) {
      const Call call = plan(planner, s.problem, Deadline::in_seconds(o.budget));
      const bool valid =
          expect_valid_result(planner, s.name, s.problem, call, o, s.name == "free space");
      return Candidates{valid ? std::optional<Trajectory>(call.result.trajectory) : std::nullopt};
    });
  list.push_back([o](Planner& planner) {
    Candidates candidates;
    for (const Trajectory& candidate : fly(planner, o)) candidates.push_back(candidate);
    return candidates;
  });
  list.push_back([o](Planner& planner) {
    expect_statuses_for_malformed_problems(planner, o);
    return Candidates{};
  });
  list.push_back([o](Planner& planner) {
    expect_validation_of_the_given_candidate(planner, o);
    return Candidates{};
  });
  return list;
}

/// What one instance made of the scenarios: each one's candidate (none without a solution), in
/// the scenarios' order, or what went wrong.
struct ScenarioPlans {
  std::vector<std::optional<Trajectory>> candidates;
  std::string failure;
};

/// `planner` configured with `params` plans every scenario, starting at scenario `first` and
/// wrapping round.
inline ScenarioPlans plan_every_scenario(Planner& planner, const Params& params,
                                         const PlannerConformanceOptions& o, std::size_t first) {
  const std::vector<Scenario> list = scenarios(o);
  ScenarioPlans plans;
  plans.candidates.resize(list.size());
  try {
    planner.configure(params, o.context);
  } catch (const std::exception& e) {
    plans.failure = std::string("configure() threw: ") + e.what();
    return plans;
  }
  planner.activate();
  for (std::size_t k = 0; k < list.size() && plans.failure.empty(); ++k) {
    const Scenario& s = list[(first + k) % list.size()];
    const Call call = plan(planner, s.problem, Deadline::in_seconds(o.budget));
    if (!call.thrown.empty()) plans.failure = s.name + ": plan() threw: " + call.thrown;
    if (has_solution(call.result.status))
      plans.candidates[(first + k) % list.size()] = call.result.trajectory;
  }
  planner.deactivate();
  planner.cleanup();
  return plans;
}

/// The check `another_instance` asks for (PlannerConformanceOptions).
inline void expect_instances_plan_at_once(const Params& params,
                                          const PlannerConformanceOptions& o) {
  const auto seen = alone_then_at_once<Planner>(o.another_instance, [&](Planner& planner, int i) {
    return plan_every_scenario(planner, params, o, static_cast<std::size_t>(i));
  });
  if (!seen || !seen->alone.failure.empty()) return;  // the other checks report a failure alone
  const std::vector<Scenario> list = scenarios(o);
  for (int i = 0; i < kInstancesAtOnce; ++i) {
    const ScenarioPlans& plans = seen->together[static_cast<std::size_t>(i)];
    EXPECT_EQ(plans.failure, "") << "instance " << i + 1 << " of " << kInstancesAtOnce
                                 << " planning at once";
    for (std::size_t k = 0; plans.failure.empty() && k < list.size(); ++k) {
      const std::optional<Trajectory>& a = seen->alone.candidates[k];
      const std::optional<Trajectory>& b = plans.candidates[k];
      EXPECT_TRUE(a.has_value() == b.has_value() && (!a || identical(*a, *b)))
          << list[k].name << ": instance " << i + 1 << " of " << kInstancesAtOnce
          << ", planning at the same time as the others (plugin.hpp, \"Threads\"), gave another "
             "candidate than one instance alone: does the planner share state between instances?";
    }
  }
}

}  // namespace detail::planner_conformance

/// Runs every check on `planner` (a freshly constructed, unconfigured instance).
inline void expect_planner_conforms(Planner& planner, PlannerConformanceOptions options = {}) {
  namespace check = detail::planner_conformance;
  EXPECT_EQ(planner.kind(), PluginKind::planner);
  const std::optional<Params> params = conformance_params(planner, options.params);
  if (!params) return;
  SilentLogger logger;
  if (options.context.logger == nullptr) options.context.logger = &logger;
  std::vector<std::optional<Trajectory>> first_round;
  for (int round = 1; round <= 2; ++round) {
    std::vector<std::optional<Trajectory>> candidates;
    const auto sessions = check::sessions(options);
    for (std::size_t i = 0; i < sessions.size(); ++i) {
      SCOPED_TRACE("round " + std::to_string(round) + ", session " + std::to_string(i + 1) +
                   " (configure, activate, plan and validate, deactivate, cleanup)");
      try {
        planner.configure(*params, options.context);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "configure() threw: " << e.what();
        return;
      }
      planner.activate();
      for (std::optional<Trajectory>& candidate : sessions[i](planner))
        candidates.push_back(std::move(candidate));
      planner.deactivate();
      planner.cleanup();
    }
    if (round == 1) first_round = candidates;
    for (std::size_t i = 0; round == 2 && i < candidates.size() && i < first_round.size(); ++i)
      EXPECT_TRUE(candidates[i].has_value() == first_round[i].has_value() &&
                  (!candidates[i] || check::identical(*candidates[i], *first_round[i])))
          << "problem " << i + 1
          << ": plan() gave another candidate after configure() with the same parameters and "
             "seed; plans must be a function of the configuration, the seed and the problem";
  }
  if (options.another_instance) check::expect_instances_plan_at_once(*params, options);
}

}  // namespace foresight::testing
