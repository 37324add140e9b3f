#include "bench/bench_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/bench_error.hpp"
#include "config/pipeline_override.hpp"
#include "runtime/fnv1a.hpp"

namespace foresight {
namespace {

constexpr const char* kConfigured = "configured";

bool same_speed(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same_label(double a, double b) { return same_speed(a, b); }
bool same_label(const std::string& a, const std::string& b) { return a == b; }

std::vector<std::string> instance_names(const std::vector<PluginInstanceSpec>& instances) {
  std::vector<std::string> names;
  for (const PluginInstanceSpec& instance : instances) names.push_back(instance.instance);
  return names;
}

std::string list_or_none(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

void check_instance(std::vector<Diagnostic>& problems, const BenchAlgorithm& algorithm,
                    const std::string& kind, const std::string& instance,
                    const std::vector<PluginInstanceSpec>& defined) {
  if (instance.empty()) return;
  const std::vector<std::string> names = instance_names(defined);
  if (std::find(names.begin(), names.end(), instance) == names.end())
    problems.push_back(
        {algorithm.where,
         fmt::format("algorithm '{}': {} '{}' is not an instance of {} (its {}s: {})",
                     algorithm.name, kind, instance, algorithm.pipeline, kind,
                     list_or_none(names))});
}

std::string file_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// Every combination of the sweeps' values, the first key outermost: the overrides of each point.
std::vector<std::vector<PipelineOverride>> sweep_points(const std::vector<BenchSweep>& sweeps) {
  std::vector<std::vector<PipelineOverride>> points{{}};
  for (const BenchSweep& sweep : sweeps) {
    std::vector<std::vector<PipelineOverride>> next;
    for (const std::vector<PipelineOverride>& point : points)
      for (const RawParam& value : sweep.values) {
        std::vector<PipelineOverride> extended = point;
        extended.push_back({sweep.key, value, sweep.where});
        next.push_back(std::move(extended));
      }
    points = std::move(next);
  }
  return points;
}

void add_unique(std::vector<Diagnostic>& problems, std::vector<Diagnostic> found) {
  for (Diagnostic& problem : found)
    if (std::none_of(problems.begin(), problems.end(), [&](const Diagnostic& known) {
          return known.message == problem.message && known.where.line == problem.where.line;
        }))
      problems.push_back(std::move(problem));
}

/// The motions `pipeline`'s layout can fly: the paper's four and its world.motions.
std::vector<std::string> motion_names(const PipelineSpec& pipeline) {
  std::vector<std::string> names = {"straight", "sinusoid", "vertical_wave", "trefoil"};
  for (const NamedMotion& motion : pipeline.world->motions) names.push_back(motion.name);
  return names;
}

bool knows_motion(const PipelineSpec& pipeline, const std::string& name) {
  const std::vector<std::string> names = motion_names(pipeline);
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

bool BenchAxes::operator==(const BenchAxes& other) const {
  return algorithms == other.algorithms && motions == other.motions &&
         speeds.size() == other.speeds.size() &&
         std::equal(speeds.begin(), speeds.end(), other.speeds.begin(), same_speed) &&
         noises == other.noises && sweep_keys == other.sweep_keys &&
         sweep_points == other.sweep_points && first_seed == other.first_seed &&
         seed_count == other.seed_count && pairs == other.pairs && lookaheads == other.lookaheads;
}

BenchRun bench_run_at(const BenchAxes& axes, std::uint64_t index) {
  BenchRun run;
  run.index = index;
  std::uint64_t rest = index;
  const auto take = [&rest](std::size_t size) {
    const std::uint64_t value = rest % size;
    rest /= size;
    return static_cast<std::size_t>(value);
  };
  run.algorithm = take(axes.algorithms.size());
  run.seed = axes.first_seed + take(static_cast<std::size_t>(axes.seed_count));
  run.speed = take(axes.speeds.size());
  run.noise = take(axes.noises.size());
  run.motion = take(axes.motions.size());
  run.sweep = take(axes.sweep_points.size());
  return run;
}

std::string sweep_label(const std::vector<std::string>& keys,
                        const std::vector<std::string>& values) {
  std::string label;
  for (std::size_t k = 0; k < keys.size() && k < values.size(); ++k)
    label += (k ? ", " : "") + keys[k] + "=" + values[k];
  return label;
}

std::uint64_t canonical_index(const BenchAxes& axes, const BenchRun& run) {
  std::uint64_t index = run.sweep;
  index = index * axes.motions.size() + run.motion;
  index = index * axes.noises.size() + run.noise;
  index = index * axes.speeds.size() + run.speed;
  index = index * axes.seed_count + (run.seed - axes.first_seed);
  return index * axes.algorithms.size() + run.algorithm;
}

BenchRun locate_run(const BenchAxes& axes, const std::string& algorithm, const std::string& motion,
                    double speed, const std::string& noise, std::uint64_t seed,
                    const std::vector<std::string>& sweep) {
  const auto position = [&](const auto& values, const auto& value, const char* axis) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (same_label(values[i], value)) return i;
    throw BenchError(fmt::format("run {} / {} / {} m/s / {} / seed {}: its {} is not in the bench",
                                 algorithm, motion, speed, noise, seed, axis));
  };
  BenchRun run;
  run.algorithm = position(axes.algorithms, algorithm, "algorithm");
  run.motion = position(axes.motions, motion, "motion");
  run.speed = position(axes.speeds, speed, "speed");
  run.noise = position(axes.noises, noise, "noise");
  const auto point = std::find(axes.sweep_points.begin(), axes.sweep_points.end(), sweep);
  if (point == axes.sweep_points.end())
    throw BenchError(
        fmt::format("run {} / {} / {} m/s / {} / seed {}: its sweep point ({}) is not "
                    "in the bench",
                    algorithm, motion, speed, noise, seed, sweep_label(axes.sweep_keys, sweep)));
  run.sweep = static_cast<std::size_t>(point - axes.sweep_points.begin());
  if (seed < axes.first_seed || seed - axes.first_seed >= axes.seed_count)
    throw BenchError(fmt::format("run {} / seed {}: the seed is outside the bench's seeds {}..{}",
                                 algorithm, seed, axes.first_seed,
                                 axes.first_seed + axes.seed_count - 1));
  run.seed = seed;
  run.index = canonical_index(axes, run);
  return run;
}

std::string describe_run(const BenchAxes& axes, const BenchRun& run) {
  const std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[run.sweep]);
  return fmt::format("{} / {} / {} m/s / {} / seed {}{}", axes.algorithms[run.algorithm],
                     axes.motions[run.motion], axes.speeds[run.speed], axes.noises[run.noise],
                     run.seed, point.empty() ? "" : " / " + point);
}

Shard parse_shard(const std::string& text) {
  const auto fail = [&text]() -> Shard {
    throw std::invalid_argument("--shard takes k/N with 1 <= k <= N (e.g. 2/4), got \"" + text +
                                "\"");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return fail();
  try {
    std::size_t used_k = 0;
    std::size_t used_n = 0;
    const std::string k_text = text.substr(0, slash);
    const std::string n_text = text.substr(slash + 1);
    if (k_text.empty() || n_text.empty() || k_text[0] == '-' || n_text[0] == '-') return fail();
    const unsigned long long k = std::stoull(k_text, &used_k);
    const unsigned long long n = std::stoull(n_text, &used_n);
    if (used_k != k_text.size() || used_n != n_text.size() || k < 1 || k > n) return fail();
    return Shard{k, n};
  } catch (const std::logic_error&) {
    return fail();
  }
}

BenchPlan::BenchPlan(BenchSpec spec) : spec_(std::move(spec)) {
  std::vector<Diagnostic> problems;
  std::uint64_t hash = fnv1a(kFnv1aOffset, spec_.text);
  std::set<std::string> hashed;
  const std::vector<std::vector<PipelineOverride>> points = sweep_points(spec_.sweeps);
  for (const BenchAlgorithm& algorithm : spec_.algorithms) {
    std::vector<PipelineSpec>& per_point = pipelines_.emplace_back();
    for (const std::vector<PipelineOverride>& point : points) {
      try {
        per_point.push_back(load_pipeline(algorithm.pipeline, point));
      } catch (const ConfigError& error) {
        if (point.empty()) throw;  // the pipeline file itself
        add_unique(problems, error.diagnostics());
      }
    }
    if (hashed.insert(algorithm.pipeline).second)
      hash = fnv1a(fnv1a(hash, algorithm.pipeline), file_text(algorithm.pipeline));
    if (per_point.size() != points.size()) continue;
    const PipelineSpec& pipeline = per_point.front();
    check_instance(problems, algorithm, "predictor", algorithm.predictor, pipeline.predictors);
    check_instance(problems, algorithm, "planner", algorithm.planner, pipeline.planners);
    const bool has_layout = pipeline.world && pipeline.world->layout;
    if (!has_layout && !spec_.motions.empty())
      problems.push_back(
          {spec_.motions_where,
           fmt::format("algorithm '{}': its pipeline {} has no world.layout whose motion "
                       "the bench could set",
                       algorithm.name, algorithm.pipeline)});
    if (!has_layout && !spec_.speeds.empty())
      problems.push_back(
          {spec_.speeds_where,
           fmt::format("algorithm '{}': its pipeline {} has no world.layout whose speed "
                       "the bench could set",
                       algorithm.name, algorithm.pipeline)});
    if (has_layout)
      for (const std::string& motion : spec_.motions)
        if (!knows_motion(pipeline, motion))
          add_unique(problems, {{spec_.motions_where,
                                 fmt::format("motion '{}' is neither one of the paper's four nor "
                                             "in the world.motions of {} (algorithm '{}'){}; it "
                                             "knows: {}",
                                             motion, algorithm.pipeline, algorithm.name,
                                             did_you_mean(motion, motion_names(pipeline)),
                                             list_or_none(motion_names(pipeline)))}});
    for (double lookahead : pipeline.metrics.lookaheads)
      if (std::find(axes_.lookaheads.begin(), axes_.lookaheads.end(), lookahead) ==
          axes_.lookaheads.end())
        axes_.lookaheads.push_back(lookahead);
  }
  if (!problems.empty()) throw ConfigError(problems);
  std::sort(axes_.lookaheads.begin(), axes_.lookaheads.end());
  fingerprint_ = fmt::format("{:016x}", hash);

  for (const BenchAlgorithm& algorithm : spec_.algorithms)
    axes_.algorithms.push_back(algorithm.name);
  axes_.motions = spec_.motions;
  axes_.speeds = spec_.speeds;
  std::set<std::string> own_motions;
  std::set<double> own_speeds;
  for (const std::vector<PipelineSpec>& per_point : pipelines_) {
    const PipelineSpec& pipeline = per_point.front();
    const bool has_layout = pipeline.world && pipeline.world->layout;
    own_motions.insert(has_layout ? pipeline.world->layout->motion : kConfigured);
    own_speeds.insert(has_layout ? pipeline.world->layout->layout.speed : std::nan(""));
  }
  if (axes_.motions.empty())
    axes_.motions.push_back(own_motions.size() == 1 ? *own_motions.begin() : kConfigured);
  if (axes_.speeds.empty())
    axes_.speeds.push_back(own_speeds.size() == 1 ? *own_speeds.begin() : std::nan(""));
  for (const BenchNoise& noise : spec_.noises) axes_.noises.push_back(noise.name);
  if (axes_.noises.empty()) axes_.noises.emplace_back(kConfigured);
  for (const BenchSweep& sweep : spec_.sweeps) axes_.sweep_keys.push_back(sweep.key);
  axes_.sweep_points.clear();
  for (const std::vector<PipelineOverride>& point : points) {
    std::vector<std::string> values;
    for (const PipelineOverride& each : point) values.push_back(override_value_text(each.value));
    axes_.sweep_points.push_back(std::move(values));
  }
  axes_.first_seed = spec_.first_seed;
  axes_.seed_count = spec_.seed_count;
  for (const BenchPair& pair : spec_.pairs) axes_.pairs.emplace_back(pair.a, pair.b);
}

std::vector<BenchRun> BenchPlan::runs(const Shard& shard) const {
  std::vector<BenchRun> selected;
  for (std::uint64_t index = 0; index < axes_.run_count(); ++index)
    if (shard.contains(index)) selected.push_back(bench_run_at(axes_, index));
  return selected;
}

PipelineSpec BenchPlan::pipeline_for(const BenchRun& run) const {
  PipelineSpec pipeline = pipelines_.at(run.algorithm).at(run.sweep);
  const BenchAlgorithm& algorithm = spec_.algorithms.at(run.algorithm);
  pipeline.seed = run.seed;
  for (AgentSpec& agent : pipeline.agents) {
    if (!algorithm.predictor.empty()) agent.predictor = algorithm.predictor;
    if (!algorithm.planner.empty()) agent.planner = algorithm.planner;
  }
  if (pipeline.world && pipeline.world->layout) {
    // Every motion name was checked against every pipeline when the plan was made.
    if (!spec_.motions.empty()) set_layout_motion(*pipeline.world, spec_.motions.at(run.motion));
    if (!spec_.speeds.empty()) pipeline.world->layout->layout.speed = spec_.speeds.at(run.speed);
  }
  if (!spec_.noises.empty())
    for (const auto& [key, value] : spec_.noises.at(run.noise).sensing)
      pipeline.sensing.params[key] = value;
  return pipeline;
}

std::string run_output_directory(const BenchAxes& axes, const BenchRun& run,
                                 const std::string& output_root) {
  std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[run.sweep]);
  std::replace(point.begin(), point.end(), '/', '_');
  std::string path =
      fmt::format("{}/logs/{}/{}/{}ms/{}/{}seed-{}", output_root, axes.algorithms[run.algorithm],
                  axes.motions[run.motion], axes.speeds[run.speed], axes.noises[run.noise],
                  point.empty() ? "" : point + "/", run.seed);
  std::replace(path.begin(), path.end(), ' ', '_');
  return path;
}

std::string BenchPlan::output_directory(const BenchRun& run, const std::string& output_root) const {
  return run_output_directory(axes_, run, output_root);
}

}  // namespace foresight
