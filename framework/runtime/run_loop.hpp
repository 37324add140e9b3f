// The run loop: one run of a pipeline, from activate() to cleanup().
//
// Run time advances in fixed steps (clock.step). At each step time t, in this order:
//   1. sensing: the source's measurements taken up to t;
//   2. comm: each agent receives the trajectories that have reached it by t;
//   3. perception and tracking: each agent's perception gate and track manager (Algorithm 1);
//   4. commits due at t: the second phase of the two-phase commit (publish the candidate as not
//      committed, validate, check, splice, broadcast committed) for plans whose latency has
//      elapsed, one agent after the other, each seeing the commits broadcast before it in the
//      same instant. A plan with a delay check (planner.hpp, DelayCheck) is published and
//      validated then, validated again at each of its instants while the agent flies its
//      committed trajectory (no replan meanwhile), and spliced, checked and broadcast committed
//      only after the last; a rejection at any instant discards it (without retracting it:
//      receivers keep it until the agent's next commit, as in RMADER);
//   5. replans due at t (for agents with no plan pending): forecasts from every track, plan(), and
//   the commit scheduled at
//      t + latency (rounded up to a step), where latency is fixed or the measured compute time;
//      with planning.final_approach, an agent that has passed its goal test and has no plan
//      pending gets instead its final approach to the goal, at rest (runtime/final_approach.hpp);
//   6. outputs: the step's truth and measurements;
//   7. metrics over [t, t + step].
// The run ends when every agent has reached its goal (with planning.final_approach: and rests at
// it) or at max_duration (timed out if an agent had not reached its goal). Vehicles
// track their committed trajectory exactly (simulation).
#pragma once

#include <stdexcept>

#include "foresight/run_metrics.hpp"
#include "runtime/pipeline.hpp"

namespace foresight {

/// The run could not go on for a reason outside any plugin, e.g. an obstacle's expression path
/// leaving its domain (sqrt of a negative number) at some time of the run.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `pipeline` once. Plugin failures during the run propagate as PluginError, and a failing
/// world as RunError (after the pipeline has been deactivated and cleaned up); a planner that
/// throws inside plan() is a failed replan (status crash), not a failed run.
RunMetrics run_pipeline(Pipeline& pipeline);

}  // namespace foresight
