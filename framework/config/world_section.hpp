// The `world` section of the pipeline YAML: the paper's crossing layout (CrossingLayoutSpec),
// explicit obstacles (ObstacleSpec) and static boxes. Checked here for what the world module
// needs: keys that apply to the chosen motion (a `file` on a straight-line obstacle is an error,
// not silently ignored), the fields each motion requires, unique obstacle ids (layout ids
// included). Internal to foresight_config; docs/config-reference.md documents the keys.
#pragma once

#include <string>

#include "config/pipeline_spec.hpp"
#include "config/yaml_reader.hpp"

namespace foresight::detail {

struct WorldSection {
  WorldSpec spec;
  SourceLocation layout_agent_at;  ///< where world.layout.agent is written, when it is
};

/// The `world` mapping; `directory` resolves samples files. Agents are checked by the caller.
WorldSection read_world(Diagnostics& diagnostics, const Field& field, const std::string& directory);

}  // namespace foresight::detail
