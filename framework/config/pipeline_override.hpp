// Pipeline overrides: keys of a pipeline file set to other values before the file is read, which
// is how a bench sweeps any key (`sweep: {planners.mader.planning_radius: [5, 10]}`,
// docs/benchmarks.md). The override is applied to the YAML itself, so the value is checked by the
// pipeline's own rules (its type, its range, an instance's plugin schema) as if it were written
// in the file.
//
// A key is a dotted path from the top of the file: `planning.fixed_latency`,
// `predictors.pof.accel_noise_density`, `sensing.sigma`, `world.layout.count`,
// `world.groups[0].speed`, `agents[2].radius`. Every step but the last must exist in the file
// (the last is added or replaced); a step through a list without an index applies the rest to
// every element, so `agents.perception_range` sets every agent's (and `agents.count` sets the
// count of an agent generator).
#pragma once

#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"

namespace foresight {

struct PipelineOverride {
  std::string key;       ///< the dotted path
  RawParam value;        ///< a scalar or a list of scalars, as written
  SourceLocation where;  ///< where the override is written (a bench file), for its errors
};

/// The value as written: 8, [5, 5, 5].
std::string override_value_text(const RawParam& value);

/// "planners.mader.v_max = [5, 5, 5]", for messages.
std::string describe_override(const PipelineOverride& override_setting);

/// Why `key` is not a dotted path of names and [index] steps, or empty.
std::string override_key_problem(const std::string& key);

/// Loads `path` with `overrides` applied, in order (see the file comment). Throws ConfigError:
/// the file's own problems as load_pipeline() reports them; and, at each override's `where`, a
/// path that leads nowhere (naming the keys there are) or a value the pipeline refuses (with the
/// pipeline's message).
PipelineSpec load_pipeline(const std::string& path, const std::vector<PipelineOverride>& overrides);

}  // namespace foresight
