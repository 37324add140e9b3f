// EgoPlanner (plugin `ego`): a gradient-based local planner in the manner of EGO-Planner and
// EGO-Swarm. Each replan optimises a uniform cubic B-spline over a planning horizon with L-BFGS,
// its end pulled to a local target on the way to the goal; obstacles enter as time-indexed
// clearance penalties against their forecasts (grown by the forecast covariance, as POF does) and
// other agents against their shared trajectories, the way EGO-Planner-v2 treats predicted
// obstacles. core/ego_replanner.hpp describes one replan.
#pragma once

#include "core/ego_replanner.hpp"
#include "foresight/configured.hpp"
#include "foresight/planner.hpp"

namespace foresight {

class EgoPlanner final : public Planner {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override;
  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override;
  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) override;

 private:
  Configured<ego::EgoReplanner> replanner_{"ego"};
};

}  // namespace foresight
