// The run log's JSON files: summary.json, everything RunMetrics holds that is a function of the
// config and the seed, and timing.json, the compute latency of plan() (wall and thread CPU time).
//
// They are separate because the run log must be byte-identical for one config and seed, and
// compute_latency is not: it is this machine's time inside plan(). Keys are in a fixed order
// (nlohmann::ordered_json) and numbers are written as the shortest text that reads back to the
// same double. JSON has no NaN or infinity: a value that is not finite (a navigation duration of
// an agent that never arrived, the separation from obstacles in a run without any) is written as
// null.
#pragma once

#include <nlohmann/json.hpp>

#include "foresight/run_metrics.hpp"

namespace foresight::detail {

nlohmann::ordered_json summary_json(const RunMetrics& metrics);
nlohmann::ordered_json timing_json(const RunMetrics& metrics);

}  // namespace foresight::detail
