// DirectPlanner (plugin `direct`): a minimum-jerk flight straight to the goal that ignores every
// obstacle and every other agent. It is the floor of each benchmark: what a planner achieves with
// no avoidance at all.
//
// plan() starts from the committed trajectory at problem.earliest_start (position, velocity and
// acceleration there, so the candidate is C2-continuous where the host splices it) and flies the
// quintic of the SDK's foresight/minimum_jerk.hpp to rest at the goal, over the shortest duration
// within v_max and a_max. It costs a few dozen peak evaluations of a quintic: about 6 us from
// hover, 50 us in flight (direct_planner_benchmark). The candidate keeps the committed yaw at the
// start; direct does not plan yaw.
//
// Each replan takes the shortest duration from where the flight is. Past the speed-limited
// middle of a long flight that is shorter than what the first plan left: the replan may brake
// harder, up to a_max, so a flight replanned often arrives sooner than one planned once.
#pragma once

#include "foresight/minimum_jerk.hpp"
#include "foresight/param_binding.hpp"
#include "foresight/planner.hpp"

namespace foresight {

/// The parameters v_max and a_max, bound to KinematicLimits, with the paper's 10 m/s and 20 m/s^2
/// as their defaults (the SDK's KinematicLimits itself has no limit).
ParamBinding<KinematicLimits> direct_parameters();

class DirectPlanner final : public Planner {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override;

  const KinematicLimits& limits() const { return limits_; }

 private:
  KinematicLimits limits_;
};

}  // namespace foresight
