// Plugin instances in the pipeline YAML (nav2-style named instances):
//
//   predictors:
//     pof: {plugin: kf_cv, accel_noise_density: 2.0}
//
// Each instance mapping has `plugin` (required, lower_snake), an optional `library` (an explicit
// shared-library path) and any other keys as the plugin's raw parameters: a scalar or a list of
// scalars, kept with their places until params_for() converts them by the plugin's schema.
// Internal to foresight_config.
#pragma once

#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "config/yaml_reader.hpp"

namespace foresight::detail {

/// [A-Za-z_][A-Za-z0-9_-]*, at most kMaxNameLength characters: instance and agent names.
bool is_identifier(const std::string& name);
/// What is_identifier() allows, for messages: "identifiers ([A-Za-z_]..., at most 64 characters)".
std::string identifier_rule();
/// [a-z][a-z0-9_]*, at most kMaxNameLength characters: plugin names.
bool is_lower_snake(const std::string& name);

/// The instance mapping `field`, named `instance`; `directory` resolves `library`.
PluginInstanceSpec read_instance(Diagnostics& diagnostics, const std::string& instance,
                                 const Field& field, const std::string& directory);

/// A mapping of instance name -> instance mapping (predictors, planners, outputs), in file order.
std::vector<PluginInstanceSpec> read_instances(Diagnostics& diagnostics, const Field& field,
                                               const std::string& directory);

}  // namespace foresight::detail
