// The run log's JSON files: summary.json, everything RunMetrics holds that is a function of the
// config and the seed, and timing.json, the compute latency of plan() (wall and thread CPU time).
//
// summary.json opens with the seed, whether the run completed and, if not, why. The two files are
// separate because the run log must be byte-identical for one config and seed, and
// compute_latency is not: it is this machine's time inside plan(). Keys are in a fixed order
// (nlohmann::ordered_json) and numbers are written as the shortest text that reads back to the
// same double. JSON has no NaN or infinity: a value that is not finite (a navigation duration of
// an agent that never arrived, the separation from obstacles in a run without any) is written as
// null.
#pragma once

#include <nlohmann/json.hpp>

#include "foresight/run_metrics.hpp"

namespace foresight::detail {

/// `failure` empty: a run that reached its end ("completed": true, "failure": null); otherwise
/// why it stopped early ("completed": false), with the metrics up to then.
nlohmann::ordered_json summary_json(const RunMetrics& metrics, const std::string& failure = {});
nlohmann::ordered_json timing_json(const RunMetrics& metrics);

}  // namespace foresight::detail
