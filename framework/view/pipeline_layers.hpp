// The replay's layers that come from the run's pipeline file rather than from its log: each
// agent's perception range (the sphere within which it sees obstacles), the world's static boxes,
// and the arena, the workspace box a planner instance was given (`workspace_min` and
// `workspace_max`, as mader and rmader take them).
//
// The run log names the pipeline file as the run was given it (run_info.json's `config`), relative
// to the directory the run was started in; foresight view looks for it there and under each
// directory above the run's (so that configs/default.yaml is found for a run written to
// out/default/seed-1 of the same checkout), or reads the file the user names. The file may have
// moved or changed since the run: the layers are then missing (the note says why), never a reason
// to refuse the replay.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "foresight/geometry.hpp"
#include "view/recorded_run.hpp"

namespace foresight {

struct PipelineLayers {
  std::map<std::string, double> perception_ranges;  ///< by agent name
  std::vector<AxisAlignedBox> static_boxes;
  std::vector<AxisAlignedBox> arenas;  ///< the distinct workspaces of the agents' planners
  std::string note;                    ///< why some or all are missing; empty when none is
};

/// Where the pipeline file `logged` (as a run log names it) of the run in `run_directory` is now:
/// `logged` itself when it exists (absolute, or relative to the working directory), else the
/// first ancestor of the run directory under which it exists, else `logged` unchanged.
std::string locate_pipeline_file(const std::string& logged, const std::string& run_directory);

/// The layers of `run` from the pipeline at `config_path`: the perception range of each of the
/// run's agents, and the workspace of the planner instance each flew with (a bench may have
/// swapped the file's instances). Never throws: a file that cannot be read or parsed gives empty
/// layers and a note naming the file and the problem.
PipelineLayers pipeline_layers(const RecordedRun& run, const std::string& config_path);

}  // namespace foresight
