#include "bench/bench_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/bench_error.hpp"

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

/// 64-bit FNV-1a, continued over `text`.
std::uint64_t fnv1a(std::uint64_t hash, const std::string& text) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

bool BenchAxes::operator==(const BenchAxes& other) const {
  return algorithms == other.algorithms && motions == other.motions &&
         speeds.size() == other.speeds.size() &&
         std::equal(speeds.begin(), speeds.end(), other.speeds.begin(), same_speed) &&
         noises == other.noises && first_seed == other.first_seed &&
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
  return run;
}

std::uint64_t canonical_index(const BenchAxes& axes, const BenchRun& run) {
  std::uint64_t index = run.motion;
  index = index * axes.noises.size() + run.noise;
  index = index * axes.speeds.size() + run.speed;
  index = index * axes.seed_count + (run.seed - axes.first_seed);
  return index * axes.algorithms.size() + run.algorithm;
}

BenchRun locate_run(const BenchAxes& axes, const std::string& algorithm, const std::string& motion,
                    double speed, const std::string& noise, std::uint64_t seed) {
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
  if (seed < axes.first_seed || seed - axes.first_seed >= axes.seed_count)
    throw BenchError(fmt::format("run {} / seed {}: the seed is outside the bench's seeds {}..{}",
                                 algorithm, seed, axes.first_seed,
                                 axes.first_seed + axes.seed_count - 1));
  run.seed = seed;
  run.index = canonical_index(axes, run);
  return run;
}

std::string describe_run(const BenchAxes& axes, const BenchRun& run) {
  return fmt::format("{} / {} / {} m/s / {} / seed {}", axes.algorithms[run.algorithm],
                     axes.motions[run.motion], axes.speeds[run.speed], axes.noises[run.noise],
                     run.seed);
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
  std::uint64_t hash = fnv1a(0xcbf29ce484222325ULL, spec_.text);
  std::set<std::string> hashed;
  for (const BenchAlgorithm& algorithm : spec_.algorithms) {
    pipelines_.push_back(load_pipeline(algorithm.pipeline));
    const PipelineSpec& pipeline = pipelines_.back();
    if (hashed.insert(algorithm.pipeline).second)
      hash = fnv1a(fnv1a(hash, algorithm.pipeline), file_text(algorithm.pipeline));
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
  for (MotionKind motion : spec_.motions) axes_.motions.emplace_back(motion_kind_name(motion));
  axes_.speeds = spec_.speeds;
  std::set<std::string> own_motions;
  std::set<double> own_speeds;
  for (const PipelineSpec& pipeline : pipelines_) {
    const bool has_layout = pipeline.world && pipeline.world->layout;
    own_motions.insert(has_layout ? motion_kind_name(pipeline.world->layout->layout.motion)
                                  : kConfigured);
    own_speeds.insert(has_layout ? pipeline.world->layout->layout.speed : std::nan(""));
  }
  if (axes_.motions.empty())
    axes_.motions.push_back(own_motions.size() == 1 ? *own_motions.begin() : kConfigured);
  if (axes_.speeds.empty())
    axes_.speeds.push_back(own_speeds.size() == 1 ? *own_speeds.begin() : std::nan(""));
  for (const BenchNoise& noise : spec_.noises) axes_.noises.push_back(noise.name);
  if (axes_.noises.empty()) axes_.noises.emplace_back(kConfigured);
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
  PipelineSpec pipeline = pipelines_.at(run.algorithm);
  const BenchAlgorithm& algorithm = spec_.algorithms.at(run.algorithm);
  pipeline.seed = run.seed;
  for (AgentSpec& agent : pipeline.agents) {
    if (!algorithm.predictor.empty()) agent.predictor = algorithm.predictor;
    if (!algorithm.planner.empty()) agent.planner = algorithm.planner;
  }
  if (pipeline.world && pipeline.world->layout) {
    CrossingLayoutSpec& layout = pipeline.world->layout->layout;
    if (!spec_.motions.empty()) layout.motion = spec_.motions.at(run.motion);
    if (!spec_.speeds.empty()) layout.speed = spec_.speeds.at(run.speed);
  }
  if (!spec_.noises.empty())
    for (const auto& [key, value] : spec_.noises.at(run.noise).sensing)
      pipeline.sensing.params[key] = value;
  return pipeline;
}

std::string run_output_directory(const BenchAxes& axes, const BenchRun& run,
                                 const std::string& output_root) {
  std::string path = fmt::format("{}/logs/{}/{}/{}ms/{}/seed-{}", output_root,
                                 axes.algorithms[run.algorithm], axes.motions[run.motion],
                                 axes.speeds[run.speed], axes.noises[run.noise], run.seed);
  std::replace(path.begin(), path.end(), ' ', '_');
  return path;
}

std::string BenchPlan::output_directory(const BenchRun& run, const std::string& output_root) const {
  return run_output_directory(axes_, run, output_root);
}

}  // namespace foresight
