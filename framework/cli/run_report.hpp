// The human-readable report of one run that `foresight run` prints: the paper's metrics per agent,
// replan latency, forecast accuracy against truth, and the tracking counts.
#pragma once

#include <string>

#include "foresight/run_metrics.hpp"

namespace foresight {

std::string format_run_report(const RunMetrics& metrics, const std::string& config_path);

}  // namespace foresight
