// The run log's run_info.json: what the run was, for tools that read the log back (foresight
// view): the seed, the pipeline file as the host named it, the step, every agent's name, radius,
// start, goal and instances, and every obstacle the first step's truth listed, with its box
// half-extent (none outside simulation).
//
// It is written at end_run with summary.json. Like summary.json it is a function of the config and
// the seed (keys in a fixed order, numbers as the shortest text that reads back to the same
// double).
#pragma once

#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "foresight/output.hpp"

namespace foresight::detail {

/// An obstacle as the first step's truth listed it: its id and box half-extent.
using ObstacleSize = std::pair<ObstacleId, Vec3>;

nlohmann::ordered_json run_info_json(const RunInfo& info,
                                     const std::vector<ObstacleSize>& obstacles);

}  // namespace foresight::detail
