#include "config/pipeline_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "config/agent_generator.hpp"
#include "config/instance_section.hpp"
#include "config/limits_section.hpp"
#include "config/value_ranges.hpp"
#include "config/world_scenarios.hpp"
#include "config/world_section.hpp"
#include "config/yaml_reader.hpp"

namespace foresight {
namespace {

using detail::Diagnostics;
using detail::Field;
using detail::integer_rule;
using detail::MapReader;
using detail::real_list_rule;
using detail::real_rule;
using detail::text_rule;
using detail::vec3_rule;

const std::vector<std::string> kTopLevelKeys = {
    "seed",     "plugin_paths", "clock", "planning", "world",   "sensing", "predictors",
    "planners", "outputs",      "comm",  "agents",   "metrics", "limits"};

ParamSpec time_rule() { return real_rule("s").at_least(0.0).at_most(detail::kMaxTime); }
ParamSpec positive_time_rule() {
  return real_rule("s").greater_than(0.0).at_most(detail::kMaxTime);
}
ParamSpec positive_length_rule() {
  return real_rule("m").greater_than(0.0).at_most(detail::kMaxLength);
}

std::vector<std::string> names_of(const std::vector<PluginInstanceSpec>& instances) {
  std::vector<std::string> names;
  for (const PluginInstanceSpec& instance : instances) names.push_back(instance.instance);
  return names;
}

std::vector<std::string> read_plugin_paths(Diagnostics& diagnostics, const Field& field,
                                           const std::string& directory) {
  std::vector<std::string> paths;
  for (const Field& item :
       detail::sequence_items(diagnostics, field, "directories", detail::kMaxPluginPaths)) {
    if (!item.node.IsScalar() || item.node.Scalar().empty()) {
      diagnostics.add(item.where, "expected a directory (a non-empty string), got " +
                                      detail::describe(item.node));
      continue;
    }
    if (item.node.Scalar().size() > detail::kMaxPathLength) {
      diagnostics.add(item.where, "expected a directory of at most " +
                                      std::to_string(detail::kMaxPathLength) + " characters, got " +
                                      std::to_string(item.node.Scalar().size()));
      continue;
    }
    paths.push_back(detail::resolve_path(directory, item.node.Scalar()));
  }
  return paths;
}

ClockSpec read_clock(Diagnostics& diagnostics, const Field& field, LimitsPlaces& places) {
  MapReader mapping(diagnostics, field, {"mode", "step", "max_duration"});
  places.max_duration = mapping.field("max_duration").where;
  ClockSpec clock;
  mapping.read_choice("mode", {"sim", "realtime"}, clock.mode);
  const bool step_read =
      !mapping.has("step") ||
      mapping.read("step", real_rule("s").at_least(detail::kMinStep).at_most(1.0), clock.step);
  const bool duration_read = !mapping.has("max_duration") ||
                             mapping.read("max_duration", positive_time_rule(), clock.max_duration);
  places.clock_read = step_read && duration_read;
  return clock;
}

KinematicLimits read_final_approach(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field, {"v_max", "a_max", "j_max"});
  KinematicLimits limits;
  mapping.required("v_max", "[x, y, z] in m/s, each > 0");
  mapping.required("a_max", "[x, y, z] in m/s^2, each > 0");
  mapping.required("j_max", "[x, y, z] in m/s^3, each > 0");
  mapping.read("v_max", vec3_rule("m/s").greater_than(0.0), limits.max_axis_velocity);
  mapping.read("a_max", vec3_rule("m/s^2").greater_than(0.0), limits.max_axis_acceleration);
  mapping.read("j_max", vec3_rule("m/s^3").greater_than(0.0), limits.max_axis_jerk);
  return limits;
}

PlanningSpec read_planning(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(
      diagnostics, field,
      {"latency", "fixed_latency", "budget", "budget_in_sim", "replan_phase", "final_approach"});
  PlanningSpec planning;
  mapping.read_choice("latency", {"fixed", "measured"}, planning.latency);
  mapping.read("fixed_latency", time_rule(), planning.fixed_latency);
  mapping.read("budget", real_rule("s").greater_than(0.0), planning.budget);
  mapping.read_choice("budget_in_sim", {"false", "true"}, planning.budget_in_sim);
  mapping.read_choice("replan_phase", {"aligned", "staggered"}, planning.replan_phase);
  if (mapping.has("final_approach"))
    planning.final_approach = read_final_approach(diagnostics, mapping.field("final_approach"));
  return planning;
}

CommSpec read_comm(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field,
                    {"delay", "delay_jitter", "drop_rate", "clock_offsets", "range"});
  CommSpec comm;
  mapping.read("delay", time_rule(), comm.delay);
  mapping.read("delay_jitter", time_rule(), comm.delay_jitter);
  mapping.read("drop_rate", real_rule().at_least(0.0).at_most(1.0), comm.drop_rate);
  mapping.read("clock_offsets",
               real_list_rule("s").at_least(-detail::kMaxTime).at_most(detail::kMaxTime),
               comm.clock_offsets);
  comm.clock_offsets_at = mapping.field("clock_offsets").where;
  double range = 0.0;
  if (mapping.read("range", positive_length_rule(), range)) comm.range = range;
  return comm;
}

MetricsSpec read_metrics(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field, {"lookaheads"});
  MetricsSpec metrics;
  // Counted before the elements are read: a long list costs its reading, and the list rule's own
  // bound (kMaxListItems) is not this one.
  const Field lookaheads = mapping.field("lookaheads");
  if (lookaheads.present && lookaheads.node.IsSequence() &&
      lookaheads.node.size() > detail::kMaxLookaheads) {
    diagnostics.add(lookaheads.where, "expected at most " + std::to_string(detail::kMaxLookaheads) +
                                          " lookaheads, got " +
                                          std::to_string(lookaheads.node.size()));
    return metrics;
  }
  mapping.read("lookaheads", real_list_rule("s").greater_than(0.0).at_most(detail::kMaxTime),
               metrics.lookaheads);
  if (metrics.lookaheads.empty())
    diagnostics.add(mapping.field("lookaheads").where,
                    "expected at least one lookahead (s, each > 0), got []");
  return metrics;
}

/// An agent as read, with the places its names are written (for the cross-reference checks).
struct ReadAgent {
  AgentSpec spec;
  SourceLocation name_at, predictor_at, planner_at;
  bool route_read = false;  ///< start and goal were both given and allowed
};

void read_agent_name(MapReader& mapping, AgentSpec& agent) {
  mapping.required("name", "a unique identifier, e.g. uav0");
  std::string name;
  mapping.read("name", text_rule(), name);
  if (name.empty()) return;
  if (!detail::is_identifier(name)) {
    mapping.diagnostics().add(
        mapping.field("name").where,
        "agent names are " + detail::identifier_rule() + ", got " + detail::excerpt(name));
    return;
  }
  agent.name = name;
}

ReadAgent read_agent(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field,
                    {"name", "start", "goal", "radius", "perception_range", "grace_period",
                     "goal_tolerance", "replan_period", "predictor", "planner"});
  ReadAgent read;
  AgentSpec& agent = read.spec;
  agent.where = field.where;
  if (!mapping.is_mapping()) return read;
  read_agent_name(mapping, agent);
  mapping.required("start", "[x, y, z] in m");
  mapping.required("goal", "[x, y, z] in m");
  mapping.required("predictor", "the name of an instance in `predictors`");
  mapping.required("planner", "the name of an instance in `planners`");
  const bool start_read = mapping.read("start", detail::point_rule(), agent.start);
  const bool goal_read = mapping.read("goal", detail::point_rule(), agent.goal);
  read.route_read = start_read && goal_read;
  mapping.read("radius", positive_length_rule(), agent.radius);
  mapping.read("perception_range", positive_length_rule(), agent.perception_range);
  mapping.read("grace_period", time_rule(), agent.grace_period);
  mapping.read("goal_tolerance", positive_length_rule(), agent.goal_tolerance);
  mapping.read("replan_period", positive_time_rule(), agent.replan_period);
  mapping.read("predictor", text_rule(), agent.predictor);
  mapping.read("planner", text_rule(), agent.planner);
  read.name_at = mapping.field("name").where;
  read.predictor_at = mapping.field("predictor").where;
  read.planner_at = mapping.field("planner").where;
  return read;
}

std::vector<ReadAgent> read_agents(Diagnostics& diagnostics, MapReader& top) {
  const Field field = top.required(
      "agents", "a list of agent mappings, at least one, or a generator {swap: circle, ...}");
  std::vector<ReadAgent> agents;
  if (field.present && field.node.IsMap()) {
    SourceLocation predictor_at, planner_at;
    for (AgentSpec& agent :
         detail::read_agent_generator(diagnostics, field, &predictor_at, &planner_at))
      agents.push_back(ReadAgent{std::move(agent), field.where, predictor_at, planner_at, true});
    return agents;
  }
  for (const Field& item :
       detail::sequence_items(diagnostics, field, "agent mappings", detail::kMaxAgents))
    agents.push_back(read_agent(diagnostics, item));
  if (field.present && field.node.IsSequence() && agents.empty())
    diagnostics.add(field.where, "expected at least one agent, got an empty list");
  return agents;
}

/// Reports a name that is not one of the `kind` instances defined in `section`.
void check_instance_reference(Diagnostics& diagnostics, const std::string& name,
                              const SourceLocation& where, const std::string& kind,
                              const std::string& section,
                              const std::vector<PluginInstanceSpec>& defined) {
  if (name.empty()) return;
  const std::vector<std::string> names = names_of(defined);
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  if (names.empty()) {
    diagnostics.add(where, "'" + name + "' is not a defined " + kind + " instance: no `" + section +
                               "` are defined (add e.g. `" + section + ": {" + name +
                               ": {plugin: NAME}}`)");
    return;
  }
  diagnostics.add(where, "'" + name + "' is not a defined " + kind + " instance" +
                             did_you_mean(name, names) + "; defined in `" + section +
                             "`: " + detail::join_names(names));
}

void check_agents(Diagnostics& diagnostics, const std::vector<ReadAgent>& agents,
                  const PipelineSpec& spec) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const ReadAgent& agent = agents[i];
    check_instance_reference(diagnostics, agent.spec.predictor, agent.predictor_at, "predictor",
                             "predictors", spec.predictors);
    check_instance_reference(diagnostics, agent.spec.planner, agent.planner_at, "planner",
                             "planners", spec.planners);
    if (agent.spec.name.empty()) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (agents[j].spec.name != agent.spec.name) continue;
      diagnostics.add(agent.name_at, "duplicate agent name '" + agent.spec.name +
                                         "' (first given at line " +
                                         std::to_string(agents[j].name_at.line) + ")");
      break;
    }
  }
}

/// comm.clock_offsets, when given, holds one offset per agent.
void check_clock_offsets(Diagnostics& diagnostics, const PipelineSpec& spec) {
  const std::size_t given = spec.comm.clock_offsets.size();
  if (given == 0 || given == spec.agents.size()) return;
  diagnostics.add(spec.comm.clock_offsets_at,
                  "expected one clock offset (s) per agent, in the order of agents (" +
                      std::to_string(spec.agents.size()) + "), got " + std::to_string(given));
}

/// world.layout.agent must name an agent; it defaults to the first one. Its route must have a
/// length (an agent whose start or goal was refused has been reported already).
void place_layout(Diagnostics& diagnostics, const detail::WorldSection& world,
                  const std::vector<ReadAgent>& agents, PipelineSpec& spec) {
  if (!spec.world || !spec.world->layout) return;
  std::string& agent = spec.world->layout->agent;
  std::vector<std::string> names;
  for (const AgentSpec& each : spec.agents)
    if (!each.name.empty() && std::find(names.begin(), names.end(), each.name) == names.end())
      names.push_back(each.name);
  if (agent.empty()) {
    if (!names.empty()) agent = names.front();
  } else if (std::find(names.begin(), names.end(), agent) == names.end()) {
    diagnostics.add(world.layout_agent_at, "'" + agent + "' names no agent" +
                                               did_you_mean(agent, names) +
                                               "; agents: " + detail::join_names(names));
    return;
  }
  for (const ReadAgent& each : agents) {
    if (each.spec.name != agent) continue;
    if (each.route_read && each.spec.start == each.spec.goal)
      diagnostics.add(each.spec.where, "world.layout places obstacles across the route of agent '" +
                                           agent + "', whose start and goal are the same point");
    return;
  }
}

/// The document's top level, or a report of why there is none.
std::optional<YAML::Node> load_document(Diagnostics& diagnostics, const std::string& yaml_text) {
  const std::optional<YAML::Node> parsed =
      detail::parse_single_document(diagnostics, yaml_text, "pipeline file");
  if (!parsed) return std::nullopt;
  const YAML::Node& document = *parsed;
  if (document.IsNull()) {
    diagnostics.add(SourceLocation{diagnostics.file(), 0, 0, ""},
                    "the file is empty; a pipeline needs at least `sensing` and `agents`");
    return std::nullopt;
  }
  if (!document.IsMap()) {
    diagnostics.add(diagnostics.at(document.Mark(), ""),
                    "the top level must be a mapping of keys (" +
                        detail::join_names(kTopLevelKeys) + "), got " + detail::describe(document));
    return std::nullopt;
  }
  return document;
}

void read_sections(Diagnostics& diagnostics, MapReader& top, PipelineSpec& spec) {
  const std::string& directory = spec.directory;
  std::int64_t seed = static_cast<std::int64_t>(spec.seed);
  top.read("seed", integer_rule().at_least(0), seed);
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.plugin_paths = read_plugin_paths(diagnostics, top.field("plugin_paths"), directory);
  spec.clock = read_clock(diagnostics, top.field("clock"), spec.limits_places);
  spec.planning = read_planning(diagnostics, top.field("planning"));
  detail::WorldSection world;
  if (top.has("world")) {
    world = detail::read_world(diagnostics, top.field("world"), directory);
    spec.world = world.spec;
  }
  const Field sensing = top.required("sensing", "a plugin instance, e.g. {plugin: sim_mocap}");
  if (sensing.present)
    spec.sensing = detail::read_instance(diagnostics, "sensing", sensing, directory);
  spec.predictors = detail::read_instances(diagnostics, top.field("predictors"), directory);
  spec.planners = detail::read_instances(diagnostics, top.field("planners"), directory);
  spec.outputs = detail::read_instances(diagnostics, top.field("outputs"), directory);
  spec.comm = read_comm(diagnostics, top.field("comm"));
  const std::vector<ReadAgent> agents = read_agents(diagnostics, top);
  for (const ReadAgent& agent : agents) spec.agents.push_back(agent.spec);
  spec.limits_places.agents = top.field("agents").where;
  spec.metrics = read_metrics(diagnostics, top.field("metrics"));
  spec.limits = detail::read_limits(diagnostics, top.field("limits"));
  check_agents(diagnostics, agents, spec);
  check_clock_offsets(diagnostics, spec);
  place_layout(diagnostics, world, agents, spec);
  for (const ReadAgent& agent : agents)
    if (agent.route_read) detail::check_agent_in_bounds(diagnostics, spec, agent.spec);
  detail::check_run_size(diagnostics, spec);
}

}  // namespace

double step_count(const ClockSpec& clock) {
  // The tolerance keeps a duration that is a whole number of steps (60 / 0.01) from gaining one.
  return std::ceil(clock.max_duration / clock.step - 1e-9);
}

std::int64_t run_step_count(const ClockSpec& clock) {
  const double steps = step_count(clock);
  if (!(steps >= 0.0 && steps <= 0x1p53))
    throw std::invalid_argument("a run of " + format_value(clock.max_duration) + " s in steps of " +
                                format_value(clock.step) + " s has no representable step count");
  return static_cast<std::int64_t>(steps);
}

std::int64_t world_obstacle_count(const PipelineSpec& spec) {
  if (!spec.world) return 0;
  const std::int64_t listed = static_cast<std::int64_t>(spec.world->obstacles.size());
  return spec.world->layout ? listed + spec.world->layout->layout.count : listed;
}

RunBounds run_bounds(const PipelineSpec& spec) {
  RunBounds bounds;
  bounds.step = spec.clock.step;
  bounds.duration = spec.clock.max_duration;
  bounds.steps = run_step_count(spec.clock);
  bounds.agents = static_cast<std::int64_t>(spec.agents.size());
  bounds.limits = spec.limits;
  return bounds;
}

PipelineSpec parse_pipeline(const std::string& yaml_text, const std::string& name,
                            const std::string& directory) {
  Diagnostics diagnostics(name);
  PipelineSpec spec;
  spec.path = name;
  spec.directory = detail::absolute_directory(directory);
  if (const auto document = load_document(diagnostics, yaml_text)) {
    MapReader top(diagnostics, Field{*document, diagnostics.at(document->Mark(), ""), true},
                  kTopLevelKeys);
    read_sections(diagnostics, top, spec);
  }
  diagnostics.throw_if_any();
  return spec;
}

PipelineSpec load_pipeline(const std::string& path) {
  const std::string text = detail::read_config_file(path, "pipeline file");
  return parse_pipeline(text, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace foresight
