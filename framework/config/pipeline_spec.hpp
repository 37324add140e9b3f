// PipelineSpec: a pipeline YAML file, parsed and checked for structure, before any plugin loads.
//
// load_pipeline() checks every key it knows (unknown keys are errors naming the closest known
// one), types, ranges, required keys and cross-references (an agent's predictor must name a
// defined instance). Plugin parameters cannot be checked until the plugin's schema is known, so
// they are kept raw, with their locations, and converted by params_for() once it is.
// docs/config-reference.md documents every key.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "foresight/geometry.hpp"
#include "foresight/kinematic_limits.hpp"
#include "foresight/params.hpp"
#include "foresight/run_bounds.hpp"
#include "world/forest.hpp"
#include "world/layout.hpp"
#include "world/obstacle_spec.hpp"

namespace foresight {

/// A plugin parameter as written: a scalar (one item) or a list of scalars.
struct RawParam {
  bool is_list = false;
  std::vector<std::string> items;
  SourceLocation where;
};

struct PluginInstanceSpec {
  std::string instance;  ///< the YAML name of this instance
  std::string plugin;    ///< the plugin name (lower_snake)
  std::string library;   ///< optional explicit library path (resolved against the file's directory)
  std::map<std::string, RawParam> params;
  SourceLocation where;         ///< of the instance's mapping
  SourceLocation plugin_where;  ///< of its `plugin:` value
};

struct ClockSpec {
  enum class Mode { sim, realtime };
  Mode mode = Mode::sim;
  double step = 0.01;          ///< s
  double max_duration = 60.0;  ///< s
};

struct PlanningSpec {
  enum class Latency { fixed, measured };
  /// When each agent first replans: all at t = 0 (aligned), or agent i of N at i/N of its
  /// replan_period (staggered), as agents whose replans are not synchronised.
  enum class Phase { aligned, staggered };
  Latency latency = Latency::fixed;
  double fixed_latency = 0.05;  ///< s charged per replan in fixed mode
  double budget = 0.5;          ///< s of wall time given to plan() as its deadline
  /// Whether `budget` applies to a run on the simulated clock with fixed latency too; by default
  /// plan() gets no wall-clock deadline there, so the run's result does not depend on the machine.
  bool budget_in_sim = false;
  Phase replan_phase = Phase::aligned;
  /// With limits: once an agent passes its goal test, its flight is ended at the goal, at rest,
  /// within these limits, and the run goes on until every agent rests there
  /// (runtime/final_approach.hpp). Without: the run ends at the goal test, as the paper's.
  std::optional<KinematicLimits> final_approach;  ///< per-axis limits only
};

struct LayoutPlacement {
  CrossingLayoutSpec layout;
  std::string agent;  ///< whose route the obstacles cross (default: the first agent)
  /// The layout's motion by name: one of the paper's four, or a motion of world.motions.
  std::string motion = "sinusoid";
  /// The layout's own lateral_offset key, which a named motion's lateral offset replaces.
  Draw own_lateral_offset = Draw::fixed(0.0);
};

/// A motion of world.motions: one of the paper's four or a path (expression, samples), flown by
/// the layout, by obstacle groups and by a bench's motion sweep under its name.
struct NamedMotion {
  std::string name;
  /// Its kind; for a path its file or formulas, parameters, definitions, path.speed_window and
  /// path.path_time (the own time put on a layout's encounter).
  ObstacleSpec motion;
  std::optional<Draw> lateral_offset;  ///< for a layout: replaces the layout's own
  SourceLocation where;
};

/// world.bounds: where the agents' spheres must stay (a floor, and optionally a box); the run's
/// referee counts every exit (metrics/run_metrics_recorder.hpp).
struct BoundsSpec {
  std::optional<double> floor = 0.0;  ///< m, the z the spheres must stay above; none: no floor
  std::optional<Vec3> min;            ///< the box, both or neither
  std::optional<Vec3> max;
  SourceLocation where;
};

struct WorldSpec {
  std::optional<LayoutPlacement> layout;
  std::vector<ObstacleSpec> obstacles;  ///< world.obstacles, then every obstacle of world.groups
  std::vector<AxisAlignedBox> static_boxes;
  std::vector<NamedMotion> motions;
  std::optional<ForestSpec> forest;  ///< drawn per run seed (world_static_boxes() in runtime)
  BoundsSpec bounds;
  SourceLocation where;
  SourceLocation layout_where;                  ///< of `layout`, when there is one
  std::vector<SourceLocation> obstacles_where;  ///< of each of `obstacles`, in order
  /// Of each of `obstacles`' x, y and z (expression motions), in order; where the obstacle is for
  /// the others.
  std::vector<std::array<SourceLocation, 3>> expressions_where;
};

/// Gives world.layout the motion `name`: one of the paper's four, or a motion of world.motions
/// (its kind, path and lateral offset). Throws std::invalid_argument naming the motions there are
/// when there is no such motion; the world must have a layout.
void set_layout_motion(WorldSpec& world, const std::string& name);

struct CommSpec {
  double delay = 0.0;
  double delay_jitter = 0.0;
  double drop_rate = 0.0;
  /// s, each agent's clock minus the run's, in the order of `agents`; empty: all 0
  /// (comm/comm_bus.hpp says what they shift).
  std::vector<double> clock_offsets;
  SourceLocation clock_offsets_at;
  /// m, how far a broadcast reaches; none: every agent (comm/comm_bus.hpp).
  std::optional<double> range;
};

struct AgentSpec {
  std::string name;
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double radius = 0.15;
  double perception_range = 10.0;
  double grace_period = 1.0;
  double goal_tolerance = 0.15;
  double replan_period = 0.1;
  std::string predictor;  ///< instance name in `predictors`
  std::string planner;    ///< instance name in `planners`
  SourceLocation where;
};

struct MetricsSpec {
  std::vector<double> lookaheads{0.5, 1.0, 2.0};
};

/// Where the values behind the derived limits are written, to place a refusal at its cause.
struct LimitsPlaces {
  SourceLocation max_duration;  ///< clock.max_duration (the clock's place when it is not given)
  SourceLocation agents;
  bool clock_read = true;  ///< false when step or max_duration was refused (reported already)
};

struct PipelineSpec {
  std::string path;       ///< the file as given
  std::string directory;  ///< its directory: relative paths in it resolve against this
  std::uint64_t seed = 1;
  std::vector<std::string> plugin_paths;  ///< resolved to absolute paths
  ClockSpec clock;
  PlanningSpec planning;
  std::optional<WorldSpec> world;
  PluginInstanceSpec sensing;
  std::vector<PluginInstanceSpec> predictors;  ///< in file order
  std::vector<PluginInstanceSpec> planners;
  std::vector<PluginInstanceSpec> outputs;
  CommSpec comm;
  std::vector<AgentSpec> agents;
  MetricsSpec metrics;
  RunLimits limits;  ///< `limits:`, the bounds on the work of the run (foresight/run_bounds.hpp)
  LimitsPlaces limits_places;
};

/// The step instants after t = 0 of a run with `clock`: ceil(max_duration / step), as the run loop
/// counts them, as a double (inf or beyond 2^63 for a clock nobody checked).
double step_count(const ClockSpec& clock);

/// step_count() as an integer. Throws std::invalid_argument when it is not a finite number of at
/// most 2^53 (load_pipeline() refuses such a clock long before, against limits.max_steps).
std::int64_t run_step_count(const ClockSpec& clock);

/// The obstacles of the world: the layout's and the listed ones.
std::int64_t world_obstacle_count(const PipelineSpec& spec);

/// The run's bounds as plugins are told them (PluginContext::run).
RunBounds run_bounds(const PipelineSpec& spec);

/// Parses and checks `path`; throws ConfigError listing every problem found.
PipelineSpec load_pipeline(const std::string& path);

/// The same, from text (for tests); `name` stands in for the file name in diagnostics.
PipelineSpec parse_pipeline(const std::string& yaml_text, const std::string& name,
                            const std::string& directory);

/// Converts an instance's raw parameters with the plugin's schema (types, ranges, unknown names
/// with suggestions, required ones, defaults); throws ConfigError with every problem's location.
Params params_for(const PluginInstanceSpec& instance, const ParamSchema& schema);

}  // namespace foresight
