#include "mader_planner.hpp"

#include <stdexcept>

#include "foresight/errors.hpp"

namespace foresight::mader {

ParamSchema MaderPlanner::parameters() const { return mader_parameters().schema(); }

void MaderPlanner::configure(const Params& params, const PluginContext& context) {
  try {
    replanner_.emplace(mader_options(params), context.seed);
  } catch (const std::invalid_argument& error) {
    throw ConfigurationError(std::string("mader: ") + error.what());
  }
}

void MaderPlanner::cleanup() { replanner_.reset(); }

PlanResult MaderPlanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  return replanner_.in("plan()").plan(problem, deadline);
}

Validation MaderPlanner::validate(const PlanningProblem& problem, const Trajectory& candidate,
                                  const std::vector<SharedTrajectory>& arrived) {
  const std::string conflict = replanner_.in("validate()").conflict(problem, candidate, arrived);
  return {conflict.empty(), conflict.empty() ? conflict : conflict + " received while planning"};
}

}  // namespace foresight::mader
