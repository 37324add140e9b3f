// RmaderPlanner (plugin `rmader`): RMADER's planner ("Robust MADER: Decentralized Multiagent
// Trajectory Planner Robust to Communication Delay in Dynamic Environments") on MADER's core.
//
//   plan():     the received trajectories join the store (replan/trajectory_store.hpp); one MADER
//               replan that avoids every stored trajectory, committed or not, and starts late
//               enough for the delay check (its start A is factor_alpha times the latency plus
//               delta_DC ahead, never before earliest_start + delta_DC); the plan asks the host for
//               a delay check of delta_DC with delay_check_rechecks validations.
//   validate(): the arrivals join the store; at the publication instant the candidate is checked
//               against every stored trajectory only with `check` (MADER's check); at every
//               delay-check instant it is checked against every stored trajectory, and any
//               conflict discards it (the agent keeps flying its committed trajectory).
// The host publishes the candidate as not committed when it is ready and as committed after the
// delay check (planner.hpp): RMADER's two-step publication.
#pragma once

#include <optional>

#include "foresight/configured.hpp"
#include "foresight/planner.hpp"
#include "replan/delay_check_duration.hpp"
#include "replan/replanner.hpp"
#include "replan/rmader_options.hpp"
#include "replan/trajectory_store.hpp"

namespace foresight::mader {

class RmaderPlanner final : public Planner {
 public:
  ParamSchema parameters() const override;
  void configure(const Params& params, const PluginContext& context) override;
  void cleanup() override;
  PlanResult plan(const PlanningProblem& problem, const Deadline& deadline) override;
  Validation validate(const PlanningProblem& problem, const Trajectory& candidate,
                      const std::vector<SharedTrajectory>& arrived) override;

  /// What this agent knows of the others (for tests and logs).
  const TrajectoryStore& store() const { return store_; }
  /// delta_DC the next plan will ask for.
  double delay_check() const { return duration_ ? duration_->seconds() : 0.0; }

 private:
  void store_all(const std::vector<SharedTrajectory>& messages);

  RmaderOptions options_;
  Configured<Replanner> replanner_{"rmader"};
  TrajectoryStore store_;
  std::optional<DelayCheckDuration> duration_;
  int validations_ = 0;  ///< since the last plan(): 0 is the publication instant
};

}  // namespace foresight::mader
