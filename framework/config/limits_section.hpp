// The `limits` section of the pipeline YAML, and the checks of what a run would cost against it.
//
//   limits: {max_steps: 10000000, max_pair_steps: 1000000000, max_measurements: 10000000,
//            max_forecast_samples: 10000, max_output_bytes: 1000000000}
//
// The host checks here what the pipeline file alone decides: the run's step count
// (ceil(max_duration / step)) and the contact pairs its metrics scan (steps x agents x (obstacles
// + agents - 1)). The other limits reach the plugins through PluginContext::run, whose
// configure() checks what their own parameters cost (foresight/run_bounds.hpp). Internal to
// foresight_config; docs/config-reference.md documents the keys.
#pragma once

#include "config/pipeline_spec.hpp"
#include "config/yaml_reader.hpp"

namespace foresight::detail {

/// `limits`: each a whole number >= 1; a key left out keeps RunLimits' default.
RunLimits read_limits(Diagnostics& diagnostics, const Field& field);

/// Reports a run whose step count or contact pairs exceed spec.limits, naming the limit, at the
/// keys that cause them.
void check_run_size(Diagnostics& diagnostics, const PipelineSpec& spec);

}  // namespace foresight::detail
