// Pipeline: a pipeline file made real for one run: the simulated world, and every plugin instance
// loaded, its parameters validated against its schema, and configured.
//
// Each agent gets its own predictor and planner objects, even when agents name the same instance
// in the YAML (the instance is a named configuration; agents plan in a decentralised way). The
// sensing source and the outputs are shared by the run.
//
// build_pipeline() reports every problem it finds as one ConfigError with file and line: unknown
// plugins (with the closest name), parameters that do not fit the schema, world specs that cannot
// be built, a world that cannot be evaluated over the run's span, and plugins that refuse their
// configuration. Plugins are told the run's bounds and limits (PluginContext::run).
//
// The world check: the paper's four motions are finite at every time with the ranges their keys
// allow, so only expression and samples motions are evaluated, on the step grid over
// [0, max_duration + the longest lookahead] (the times the run and its metrics evaluate the world),
// or on evenly spaced samples of it: at most 10001 per obstacle and 10^6 over all of them (about
// 0.4 us a point, half a second at most). A value that is not finite, or a position beyond the
// coordinates the pipeline file may write (+-1e6 m), is refused. A failure between the samples, or
// outside that
// span (sim_mocap's start_time before 0, the oracle's horizon), is reported when the run meets it,
// naming the same key (run_loop.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"
#include "foresight/output.hpp"
#include "foresight/planner.hpp"
#include "foresight/predictor.hpp"
#include "foresight/sensing.hpp"
#include "loader/plugin_registry.hpp"
#include "world/world.hpp"

namespace foresight {

struct RunOptions {
  std::optional<std::uint64_t> seed;  ///< overrides the file's seed
  std::string output_directory;       ///< where outputs write this run's files
};

/// A configured plugin object with the names to report it by. The logger it was given lives as
/// long as the object.
template <typename Interface>
struct Instance {
  std::string who;  ///< e.g. "predictor 'pof' (kf_cv) of agent uav0"
  std::shared_ptr<Logger> logger;
  std::shared_ptr<Interface> plugin;
};

struct AgentPlugins {
  Instance<Predictor> predictor;
  Instance<Planner> planner;
};

struct Pipeline {
  PipelineSpec spec;
  std::uint64_t seed = 0;
  std::string output_directory;
  std::unique_ptr<World> world;  ///< null when the file has no world section
  /// The world's static boxes for this run: world.static_boxes and the forest drawn for the seed.
  std::vector<AxisAlignedBox> static_boxes;
  Instance<Sensing> sensing;
  std::vector<AgentPlugins> agents;  ///< in the order of spec.agents
  std::vector<Instance<Output>> outputs;

  /// nav2 lifecycle over every instance; failures are PluginError naming the instance.
  void activate();
  void deactivate();
  void cleanup();
};

/// Loads, validates and configures everything `spec` names. Explicit `library:` paths are loaded
/// into `registry` first. Throws ConfigError (every problem, with locations).
Pipeline build_pipeline(const PipelineSpec& spec, PluginRegistry& registry,
                        const RunOptions& options);

/// The obstacle specs of the world section for the given run seed: the seeded layout's, the
/// file's and the groups', each with its drawn parameters drawn (from the seed and its id).
std::vector<ObstacleSpec> world_obstacles(const PipelineSpec& spec, std::uint64_t seed);

/// The static boxes of the world section for the given run seed: world.static_boxes, then the
/// forest's trees, drawn clear of every agent's start and goal.
std::vector<AxisAlignedBox> world_static_boxes(const PipelineSpec& spec, std::uint64_t seed);

/// Where the world's obstacle `index` is written: world.layout for the layout's, the obstacle's
/// mapping for a listed one or a group's, or its `x`, `y` or `z` when `axis` (0, 1, 2) names an
/// expression's.
SourceLocation obstacle_location(const PipelineSpec& spec, std::size_t index, int axis);

/// "the world cannot be evaluated at t = ... s of the run (obstacle ID): why".
std::string describe_world_failure(const WorldFailure& failure);

}  // namespace foresight
