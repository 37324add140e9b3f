#include "runtime/pipeline.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "config/value_ranges.hpp"
#include "loader/boundary.hpp"
#include "runtime/seeds.hpp"
#include "world/forest.hpp"
#include "world/layout.hpp"

namespace foresight {
namespace {

class SpdlogLogger final : public Logger {
 public:
  explicit SpdlogLogger(std::string who) : who_(std::move(who)) {}
  void log(LogLevel level, const std::string& message) override {
    spdlog::log(to_spdlog(level), "{}: {}", who_, message);
  }

 private:
  static spdlog::level::level_enum to_spdlog(LogLevel level) {
    switch (level) {
      case LogLevel::debug:
        return spdlog::level::debug;
      case LogLevel::info:
        return spdlog::level::info;
      case LogLevel::warning:
        return spdlog::level::warn;
      case LogLevel::error:
        return spdlog::level::err;
    }
    return spdlog::level::info;
  }
  std::string who_;
};

/// "mader (planner), rmader (planner)".
std::string plugin_list(const std::vector<PluginInfo>& plugins) {
  std::string list;
  for (const PluginInfo& info : plugins)
    list += (list.empty() ? "" : ", ") + info.name + " (" + to_string(info.kind) + ")";
  return list;
}

SourceLocation key_location(const SourceLocation& where, const std::string& key) {
  SourceLocation location = where;
  location.key = where.key.empty() ? key : where.key + "." + key;
  return location;
}

/// Creates and configures plugin instances, collecting every problem instead of stopping.
class Builder {
 public:
  Builder(const PipelineSpec& spec, PluginRegistry& registry, const Pipeline& pipeline)
      : spec_(spec), registry_(registry), pipeline_(pipeline) {}

  template <typename Interface>
  Instance<Interface> make(const PluginInstanceSpec& instance, const std::string& owner,
                           const std::string& role) {
    Instance<Interface> made;
    made.who = std::string(to_string(Interface::kKind)) + " '" + instance.instance + "' (" +
               instance.plugin + ")" + owner;
    const bool report =
        reported_.insert(std::string(to_string(Interface::kKind)) + "/" + instance.instance).second;
    auto fail = [&](const SourceLocation& where, const std::string& message) {
      if (report) problems_.push_back({where, message});
      return Instance<Interface>{};
    };
    if (!instance.library.empty()) {
      std::vector<PluginInfo> offered;
      try {
        offered = registry_.load_library(instance.library);
      } catch (const LoadError& error) {
        return fail(key_location(instance.where, "library"), error.what());
      }
      if (std::none_of(offered.begin(), offered.end(),
                       [&](const PluginInfo& info) { return info.name == instance.plugin; }))
        return fail(key_location(instance.where, "library"),
                    "the library " + instance.library + " holds no plugin '" + instance.plugin +
                        "'; it holds " + plugin_list(offered) +
                        " (name one of them as plugin, or leave library out to search the "
                        "plugin path)");
    }
    try {
      made.plugin = registry_.create_as<Interface>(instance.plugin);
    } catch (const std::runtime_error& error) {
      return fail(instance.plugin_where, error.what());
    }
    Params params;
    try {
      const ParamSchema schema =
          call_plugin(made.who, "parameters()", [&] { return made.plugin->parameters(); });
      params = params_for(instance, schema);
    } catch (const ConfigError& error) {
      if (report)
        problems_.insert(problems_.end(), error.diagnostics().begin(), error.diagnostics().end());
      return Instance<Interface>{};
    } catch (const PluginError& error) {
      return fail(instance.where, error.what());
    }
    made.logger = std::make_shared<SpdlogLogger>(made.who);
    PluginContext context;
    context.instance_name = instance.instance;
    context.seed = derive_seed(pipeline_.seed, role);
    context.world = pipeline_.world.get();
    context.logger = made.logger.get();
    context.base_directory = spec_.directory;
    context.output_directory = pipeline_.output_directory;
    context.run = run_bounds(spec_);
    try {
      call_plugin(made.who, "configure()", [&] { made.plugin->configure(params, context); });
    } catch (const PluginError& error) {
      return fail(instance.where, error.what());
    }
    return made;
  }

  void add_problem(Diagnostic diagnostic) { problems_.push_back(std::move(diagnostic)); }
  const std::vector<Diagnostic>& problems() const { return problems_; }

 private:
  const PipelineSpec& spec_;
  PluginRegistry& registry_;
  const Pipeline& pipeline_;
  std::vector<Diagnostic> problems_;
  std::set<std::string> reported_;  // each instance's problems once, however many agents use it
};

const PluginInstanceSpec& instance_named(const std::vector<PluginInstanceSpec>& instances,
                                         const std::string& name) {
  for (const PluginInstanceSpec& instance : instances)
    if (instance.instance == name) return instance;
  // load_pipeline() has checked every reference, so this is a programming error.
  throw std::logic_error("pipeline: undefined instance '" + name + "'");
}

template <typename Interface, typename Operation>
void for_each_instance(Pipeline& pipeline, const char* operation, Operation&& apply) {
  auto call = [&](auto& instance) {
    if (instance.plugin) call_plugin(instance.who, operation, [&] { apply(*instance.plugin); });
  };
  call(pipeline.sensing);
  for (AgentPlugins& agent : pipeline.agents) {
    call(agent.predictor);
    call(agent.planner);
  }
  for (Instance<Output>& output : pipeline.outputs) call(output);
}

/// Samples of the validation's world check (docs/config-reference.md, "Limits"): per obstacle at
/// most kWorldCheckSamples, and kWorldCheckBudget over all the obstacles checked.
constexpr std::int64_t kWorldCheckSamples = 10001;
constexpr std::int64_t kWorldCheckBudget = 1'000'000;

/// The times the world is checked at: the step grid over [0, max_duration + the longest
/// lookahead] (the span over which the run and its metrics evaluate it), or evenly spaced
/// samples of it when the grid has more than `samples` points.
std::vector<double> world_check_times(const PipelineSpec& spec, std::int64_t samples) {
  const double lookahead =
      *std::max_element(spec.metrics.lookaheads.begin(), spec.metrics.lookaheads.end());
  const double end = spec.clock.max_duration + lookahead;
  const auto grid_points = static_cast<std::int64_t>(std::ceil(end / spec.clock.step - 1e-9)) + 1;
  std::vector<double> times;
  if (grid_points <= samples) {
    for (std::int64_t k = 0; k < grid_points; ++k)
      times.push_back(static_cast<double>(k) * spec.clock.step);
    return times;
  }
  for (std::int64_t k = 0; k < samples; ++k)
    times.push_back(end * static_cast<double>(k) / static_cast<double>(samples - 1));
  return times;
}

/// Obstacles whose motion may leave its domain: a formula or a sampled spline. The paper's four
/// motions are finite at every time of a run, with the ranges their keys allow.
std::vector<std::size_t> motions_to_check(const std::vector<ObstacleSpec>& obstacles) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].kind == MotionKind::expression || obstacles[i].kind == MotionKind::samples)
      indices.push_back(i);
  return indices;
}

std::optional<Diagnostic> world_span_problem(const PipelineSpec& spec, const World& world,
                                             const std::vector<ObstacleSpec>& obstacles) {
  const std::vector<std::size_t> indices = motions_to_check(obstacles);
  if (indices.empty()) return std::nullopt;
  const std::int64_t samples = std::clamp<std::int64_t>(
      kWorldCheckBudget / static_cast<std::int64_t>(indices.size()), 2, kWorldCheckSamples);
  // The coordinates the pipeline file may write (kMaxCoordinate): a motion beyond them has numbers
  // the metrics cannot square (a forecast error of 1e300 m is an RMSE of inf).
  std::optional<WorldFailure> failure =
      first_failure_at(world, indices, world_check_times(spec, samples), detail::kMaxCoordinate);
  if (!failure) return std::nullopt;
  // Only an expression has a key per axis; a samples motion is reported at its obstacle.
  if (obstacles[failure->index].kind != MotionKind::expression) failure->axis = -1;
  return Diagnostic{obstacle_location(spec, failure->index, failure->axis),
                    describe_world_failure(*failure)};
}

}  // namespace

SourceLocation obstacle_location(const PipelineSpec& spec, std::size_t index, int axis) {
  if (!spec.world) return {};
  const WorldSpec& world = *spec.world;
  const std::size_t from_layout =
      world.layout ? static_cast<std::size_t>(world.layout->layout.count) : 0;
  if (index < from_layout) return world.layout_where;
  const std::size_t listed = index - from_layout;
  if (listed >= world.obstacles_where.size()) return world.where;
  if (axis >= 0 && axis < 3 && listed < world.expressions_where.size())
    return world.expressions_where[listed][static_cast<std::size_t>(axis)];
  return world.obstacles_where[listed];
}

std::string describe_world_failure(const WorldFailure& failure) {
  return fmt::format("the world cannot be evaluated at t = {:.6g} s of the run (obstacle {}): {}",
                     failure.time, failure.id, failure.message);
}

std::vector<ObstacleSpec> world_obstacles(const PipelineSpec& spec, std::uint64_t seed) {
  std::vector<ObstacleSpec> obstacles;
  if (!spec.world) return obstacles;
  if (const auto& placement = spec.world->layout) {
    auto agent = spec.agents.begin();
    if (!placement->agent.empty())
      agent = std::find_if(spec.agents.begin(), spec.agents.end(),
                           [&](const AgentSpec& a) { return a.name == placement->agent; });
    obstacles = crossing_layout(placement->layout, agent->start, agent->goal, 0.0,
                                derive_seed(seed, "world"), derive_seed(seed, "world/offsets"));
  }
  obstacles.insert(obstacles.end(), spec.world->obstacles.begin(), spec.world->obstacles.end());
  for (ObstacleSpec& obstacle : obstacles)
    if (!obstacle.parameters.empty())
      draw_parameters(obstacle, derive_seed(seed, "world/obstacle/" + std::to_string(obstacle.id)));
  return obstacles;
}

std::vector<AxisAlignedBox> world_static_boxes(const PipelineSpec& spec, std::uint64_t seed) {
  if (!spec.world) return {};
  std::vector<AxisAlignedBox> boxes = spec.world->static_boxes;
  if (spec.world->forest) {
    std::vector<Vec3> keep_free;
    for (const AgentSpec& agent : spec.agents) {
      keep_free.push_back(agent.start);
      keep_free.push_back(agent.goal);
    }
    const std::vector<AxisAlignedBox> trees =
        forest_trees(*spec.world->forest, keep_free, derive_seed(seed, "world/forest"));
    boxes.insert(boxes.end(), trees.begin(), trees.end());
  }
  return boxes;
}

Pipeline build_pipeline(const PipelineSpec& spec, PluginRegistry& registry,
                        const RunOptions& options) {
  Pipeline pipeline;
  pipeline.spec = spec;
  pipeline.seed = options.seed.value_or(spec.seed);
  pipeline.output_directory = options.output_directory;
  Builder builder(spec, registry, pipeline);
  if (spec.world) {
    try {
      const std::vector<ObstacleSpec> obstacles = world_obstacles(spec, pipeline.seed);
      pipeline.world = std::make_unique<World>(build_world(obstacles, spec.directory));
      if (auto problem = world_span_problem(spec, *pipeline.world, obstacles))
        builder.add_problem(std::move(*problem));
      pipeline.static_boxes = world_static_boxes(spec, pipeline.seed);
    } catch (const std::invalid_argument& error) {
      // Plugins that measure or forecast the world would only say it is missing.
      throw ConfigError({{spec.world->where, error.what()}});
    }
  }
  pipeline.sensing = builder.make<Sensing>(spec.sensing, "", "sensing");
  for (std::size_t i = 0; i < spec.agents.size(); ++i) {
    const AgentSpec& agent = spec.agents[i];
    const std::string owner = " of agent " + agent.name;
    AgentPlugins plugins;
    plugins.predictor = builder.make<Predictor>(instance_named(spec.predictors, agent.predictor),
                                                owner, "predictor/" + std::to_string(i));
    plugins.planner = builder.make<Planner>(instance_named(spec.planners, agent.planner), owner,
                                            "planner/" + std::to_string(i));
    pipeline.agents.push_back(std::move(plugins));
  }
  for (const PluginInstanceSpec& output : spec.outputs)
    pipeline.outputs.push_back(builder.make<Output>(output, "", "output/" + output.instance));
  if (!builder.problems().empty()) throw ConfigError(builder.problems());
  return pipeline;
}

void Pipeline::activate() {
  for_each_instance<Plugin>(*this, "activate()", [](Plugin& plugin) { plugin.activate(); });
}

void Pipeline::deactivate() {
  for_each_instance<Plugin>(*this, "deactivate()", [](Plugin& plugin) { plugin.deactivate(); });
}

void Pipeline::cleanup() {
  for_each_instance<Plugin>(*this, "cleanup()", [](Plugin& plugin) { plugin.cleanup(); });
}

}  // namespace foresight
