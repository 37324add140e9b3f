// The pipeline's `agents` written as a generator instead of a list: N agents swapping on a circle
// or a sphere (world/formation.hpp), every one with the same settings, so that the agent count is
// one key a bench can sweep (`sweep: {agents.count: [4, 8, 16, 32]}`).
//
//   agents: {swap: sphere, count: 16, formation_radius: 10, center: [0, 0, 11],
//            name: uav, predictor: pof, planner: mader, radius: 0.15}
//
// Agent i is named `name` followed by i (uav0, uav1, ...). Internal to foresight_config;
// docs/config-reference.md documents the keys.
#pragma once

#include <vector>

#include "config/pipeline_spec.hpp"
#include "config/yaml_reader.hpp"

namespace foresight::detail {

inline constexpr std::int64_t kMaxGeneratedAgents = 1000;

/// The agents the generator mapping `field` describes, each with `where` at the mapping;
/// `predictor_at` and `planner_at` receive the places of those keys.
std::vector<AgentSpec> read_agent_generator(Diagnostics& diagnostics, const Field& field,
                                            SourceLocation* predictor_at,
                                            SourceLocation* planner_at);

}  // namespace foresight::detail
