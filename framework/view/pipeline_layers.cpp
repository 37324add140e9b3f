#include "view/pipeline_layers.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

/// A planner parameter given as three numbers, or nullopt.
std::optional<Vec3> vector_param(const PluginInstanceSpec& instance, const std::string& name) {
  const auto found = instance.params.find(name);
  if (found == instance.params.end() || found->second.items.size() != 3) return std::nullopt;
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    try {
      v(i) = std::stod(found->second.items[static_cast<std::size_t>(i)]);
    } catch (const std::logic_error&) {
      return std::nullopt;
    }
  }
  return v;
}

std::optional<AxisAlignedBox> workspace_of(const PipelineSpec& spec, const std::string& planner) {
  for (const PluginInstanceSpec& instance : spec.planners) {
    if (instance.instance != planner) continue;
    const std::optional<Vec3> low = vector_param(instance, "workspace_min");
    const std::optional<Vec3> high = vector_param(instance, "workspace_max");
    if (!low || !high) return std::nullopt;
    return AxisAlignedBox{(*low + *high) / 2.0, (*high - *low) / 2.0};
  }
  return std::nullopt;
}

}  // namespace

std::string locate_pipeline_file(const std::string& logged, const std::string& run_directory) {
  namespace fs = std::filesystem;
  std::error_code ignored;  // a path that cannot be looked at is a path where the file is not
  if (logged.empty() || fs::is_regular_file(logged, ignored) || fs::path(logged).is_absolute())
    return logged;
  const fs::path run = fs::absolute(run_directory, ignored).lexically_normal();
  for (fs::path up = run; up.has_relative_path(); up = up.parent_path())
    if (fs::is_regular_file(up / logged, ignored)) return (up / logged).string();
  return logged;
}

PipelineLayers pipeline_layers(const RecordedRun& run, const std::string& config_path) {
  PipelineLayers layers;
  if (config_path.empty()) {
    layers.note = "the run log names no pipeline file";
    return layers;
  }
  if (!std::filesystem::is_regular_file(config_path)) {
    layers.note = "the pipeline file " + config_path +
                  " is not there (give it with --config): no perception spheres, static boxes or "
                  "arena";
    return layers;
  }
  try {
    const PipelineSpec spec = load_pipeline(config_path);
    for (const AgentSpec& agent : spec.agents)
      layers.perception_ranges[agent.name] = agent.perception_range;
    for (const RecordedAgent& agent : run.agents) {
      const std::optional<AxisAlignedBox> arena = workspace_of(spec, agent.planner);
      const bool known =
          std::any_of(layers.arenas.begin(), layers.arenas.end(), [&](const auto& b) {
            return arena && b.center == arena->center && b.half_extent == arena->half_extent;
          });
      if (arena && !known) layers.arenas.push_back(*arena);
    }
    if (spec.world) layers.static_boxes = spec.world->static_boxes;
  } catch (const std::exception& error) {
    layers.note = "the pipeline file " + config_path + " cannot be read now: " + error.what();
  }
  return layers;
}

}  // namespace foresight
