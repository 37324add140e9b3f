#include "rmader_planner.hpp"

#include <stdexcept>

#include "foresight/errors.hpp"

namespace foresight::mader {

ParamSchema RmaderPlanner::parameters() const { return rmader_parameters().schema(); }

void RmaderPlanner::configure(const Params& params, const PluginContext& context) {
  try {
    options_ = rmader_options(params);
    replanner_.emplace(options_.mader, context.seed);
  } catch (const std::invalid_argument& error) {
    throw ConfigurationError(std::string("rmader: ") + error.what());
  }
  store_ = TrajectoryStore();
  duration_.emplace(options_.delay_check, options_.adaptive);
}

void RmaderPlanner::cleanup() {
  replanner_.reset();
  duration_.reset();
  store_ = TrajectoryStore();
}

void RmaderPlanner::store_all(const std::vector<SharedTrajectory>& messages) {
  for (const SharedTrajectory& message : messages)
    if (store_.add(message)) duration_->observe(message.received_time - message.sent_time);
}

PlanResult RmaderPlanner::plan(const PlanningProblem& problem, const Deadline& deadline) {
  Replanner& replanner = replanner_.in("plan()");
  store_all(problem.others);
  validations_ = 0;
  const double delay_check = duration_->seconds();
  PlanResult result =
      replanner.plan(problem, deadline, ReplanRequest{&store_.entries(), delay_check});
  if (has_solution(result.status)) result.delay_check = {delay_check, options_.rechecks};
  return result;
}

Validation RmaderPlanner::validate(const PlanningProblem& problem, const Trajectory& candidate,
                                   const std::vector<SharedTrajectory>& arrived) {
  Replanner& replanner = replanner_.in("validate()");
  store_all(arrived);
  const bool publication = validations_++ == 0;
  if (publication && !options_.check) return {};
  const std::string conflict =
      replanner.conflict(problem, candidate, store_.entries(), CheckedTrajectories::all);
  if (conflict.empty()) return {};
  return {false, conflict + (publication ? " (check at publication)" : " (delay check)")};
}

}  // namespace foresight::mader
