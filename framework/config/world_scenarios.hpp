// The scenario keys of the pipeline's `world` section, beyond single obstacles and the paper's
// layout: draws (a number given or drawn per seed), the paths' keys (named parameters and
// definitions, speed windows), named motions (world.motions), obstacle groups (world.groups),
// the forest (world.forest) and the referee's bounds (world.bounds). Internal to foresight_config;
// world_section.cpp reads the section through these, docs/config-reference.md documents the keys.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "config/value_ranges.hpp"
#include "config/yaml_reader.hpp"

namespace foresight::detail {

/// What a drawn quantity must satisfy besides being finite: > 0 (a size; a normal draw is then
/// refused, as it can be anything), and at most this in magnitude.
struct DrawRule {
  std::string unit;
  bool positive = false;
  double largest = kMaxCoordinate;
};

/// `key` as a number (`2.5`) or a draw (`{uniform: [1, 3]}`, `{normal: [mean, sd]}`,
/// `{choice: [a, b, ...]}`), stored in `out` when present and allowed.
void read_draw(MapReader& mapping, const std::string& key, const DrawRule& rule, Draw& out);

/// The keys of a path (expression: x, y, z, parameters, definitions; samples: file; both:
/// speed_window) into `path`, whose kind is set, and where each expression is written into
/// `expressions_at` when given. The keys of the other kind are the caller's to refuse.
void read_path_keys(MapReader& mapping, const std::string& directory, ObstacleSpec& path,
                    std::array<SourceLocation, 3>* expressions_at = nullptr);

/// Keys read_path_keys() reads, and which kinds they are for.
const std::vector<std::string>& expression_keys();
const std::vector<std::string>& samples_keys();
const std::vector<std::string>& path_keys();

/// world.motions: a mapping of name -> {motion: KIND, the kind's path keys, encounter_time,
/// lateral_offset}.
std::vector<NamedMotion> read_named_motions(Diagnostics& diagnostics, const Field& field,
                                            const std::string& directory);

/// world.groups: a list of {motion: NAME (a named path), count, first_id, size, speed}; each
/// becomes `count` obstacles, each drawing its own parameters. `at` receives, per obstacle, the
/// place of its group (for the repeated-id check).
std::vector<ObstacleSpec> read_groups(Diagnostics& diagnostics, const Field& field,
                                      const std::vector<NamedMotion>& motions,
                                      std::vector<SourceLocation>* at);

/// world.forest: {count, x: [low, high], y: [low, high], ground, width, height, keep_clear}.
ForestSpec read_forest(Diagnostics& diagnostics, const Field& field);

/// world.bounds: {floor, min, max}.
BoundsSpec read_bounds(Diagnostics& diagnostics, const Field& field);

/// Reports `agent` when its sphere does not start or end inside the world's bounds (touching a
/// bound is leaving it, so every run of it would fail). For an agent whose start and goal were
/// read: a refused one would be reported again at its default.
void check_agent_in_bounds(Diagnostics& diagnostics, const PipelineSpec& spec,
                           const AgentSpec& agent);

}  // namespace foresight::detail
