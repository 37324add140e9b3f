#include "ego_planner.hpp"

#include <stdexcept>

#include "core/ego_options.hpp"

namespace foresight {

ParamSchema EgoPlanner::parameters() const { return ego::ego_parameters().schema(); }

void EgoPlanner::configure(const Params& params, const PluginContext& context) {
  (void)context;
  replanner_.emplace(ego::ego_options(params));
}

void EgoPlanner::cleanup() { replanner_.reset(); }

PlanResult EgoPlanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  if (!replanner_) throw std::logic_error("ego: plan() before configure()");
  return replanner_->plan(problem, deadline);
}

Validation EgoPlanner::validate(const PlanningProblem& problem, const Trajectory& candidate,
                                const std::vector<SharedTrajectory>& arrived) {
  if (!replanner_) throw std::logic_error("ego: validate() before configure()");
  return replanner_->validate(problem, candidate, arrived);
}

}  // namespace foresight
