#include "ego_planner.hpp"

#include "core/ego_options.hpp"

namespace foresight {

ParamSchema EgoPlanner::parameters() const { return ego::ego_parameters().schema(); }

void EgoPlanner::configure(const Params& params, const PluginContext& context) {
  (void)context;
  replanner_.emplace(ego::ego_options(params));
}

void EgoPlanner::cleanup() { replanner_.reset(); }

PlanResult EgoPlanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  return replanner_.in("plan()").plan(problem, deadline);
}

Validation EgoPlanner::validate(const PlanningProblem& problem, const Trajectory& candidate,
                                const std::vector<SharedTrajectory>& arrived) {
  return replanner_.in("validate()").validate(problem, candidate, arrived);
}

}  // namespace foresight
