// The human-readable report of one run that `foresight run` prints: the paper's metrics per agent,
// replan latency, forecast accuracy against truth, and the tracking counts; then, per agent whose
// replans did not all commit, the first few distinct reasons with their counts (the host's commit
// refusals, failed plans, plugin exceptions), so that a broken planner is visible without a run
// log.
#pragma once

#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "foresight/run_metrics.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {

std::string format_run_report(const RunMetrics& metrics, const std::string& config_path);

/// "  replans of uav0 not committed: 400 of 400\n    400 x no solution (crash): ...\n"; empty
/// when every replan committed.
std::string format_replan_problems(const PipelineSpec& spec,
                                   const std::vector<ReplanTally>& tallies);

}  // namespace foresight
