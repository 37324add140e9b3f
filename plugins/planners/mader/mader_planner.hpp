// MaderPlanner (plugin `mader`): MADER's planner as a Foresight planner plugin.
//
// plan() is one replan (core/replan/replanner.hpp). validate() is MADER's check/recheck over the
// host's two-phase commit: the candidate it is given is refused when it conflicts with a committed
// trajectory that another agent published while this one was planning. MADER keeps no state from
// plan() to validate().
#pragma once

#include "foresight/configured.hpp"
#include "foresight/planner.hpp"
#include "replan/replanner.hpp"

namespace foresight::mader {

class MaderPlanner final : public Planner {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override;
  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override;
  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) override;

 private:
  Configured<Replanner> replanner_{"mader"};
};

}  // namespace foresight::mader
