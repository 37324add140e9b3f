#include "bench/bench_runner.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "bench/bench_directory.hpp"
#include "bench/bench_error.hpp"
#include "bench/process_pool.hpp"
#include "bench/progress.hpp"
#include "loader/crash_guard.hpp"
#include "runtime/fnv1a.hpp"
#include "runtime/output_folder.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

/// CPU time (user and system) this process has used so far, every thread of it.
double process_cpu_seconds() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

namespace fs = std::filesystem;

using RunKey = std::tuple<std::string, std::string, double, std::string, std::uint64_t,
                          std::vector<std::string>>;

RunKey key_of(const RunRecord& record) {
  return {record.algorithm, record.motion, record.speed, record.noise, record.seed, record.sweep};
}

RunRecord record_skeleton(const BenchAxes& axes, const BenchRun& run) {
  RunRecord record;
  record.algorithm = axes.algorithms[run.algorithm];
  record.motion = axes.motions[run.motion];
  record.speed = axes.speeds[run.speed];
  record.noise = axes.noises[run.noise];
  record.seed = run.seed;
  record.sweep = axes.sweep_points[run.sweep];
  return record;
}

PipelineSpec pipeline_of(const BenchPlan& plan, const BenchRun& run, bool keep_log) {
  PipelineSpec pipeline = plan.pipeline_for(run);
  return keep_log ? with_kept_log(std::move(pipeline), plan.spec().path) : pipeline;
}

/// Builds each distinct pipeline of the bench once, so that configuration problems surface
/// before the first run, each under the combination it belongs to. Its outputs write into a
/// scratch folder, removed after.
void preflight(const BenchPlan& plan, PluginRegistry& registry, bool keep_logs) {
  const BenchAxes& axes = plan.axes();
  std::vector<Diagnostic> problems;
  for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)
    for (std::size_t a = 0; a < axes.algorithms.size(); ++a)
      for (std::size_t m = 0; m < axes.motions.size(); ++m)
        for (std::size_t s = 0; s < axes.speeds.size(); ++s)
          for (std::size_t n = 0; n < axes.noises.size(); ++n) {
            const BenchRun run{0, a, m, s, n, axes.first_seed, p};
            try {
              const OutputFolder scratch = OutputFolder::scratch();
              RunOptions options;
              options.output_directory = scratch.staging();
              Pipeline pipeline =
                  build_pipeline(pipeline_of(plan, run, keep_logs), registry, options);
              pipeline.cleanup();
            } catch (const ConfigError& error) {
              const std::string point = sweep_label(axes.sweep_keys, axes.sweep_points[p]);
              const std::string what =
                  fmt::format("{} / {} / {} m/s / {}{}", axes.algorithms[a], axes.motions[m],
                              axes.speeds[s], axes.noises[n], point.empty() ? "" : " / " + point);
              problems.push_back({SourceLocation{plan.spec().path, 0, 0, ""},
                                  "the pipeline of " + what + " cannot be built:"});
              problems.insert(problems.end(), error.diagnostics().begin(),
                              error.diagnostics().end());
            }
          }
  if (!problems.empty()) throw ConfigError(problems);
}

/// 64-bit FNV-1a of a file's bytes, as 16 hex digits.
std::string file_hash(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw BenchError("cannot read the plugin library " + path + " to fingerprint it");
  std::uint64_t hash = kFnv1aOffset;
  std::vector<char> block(1 << 20);
  while (file) {
    file.read(block.data(), static_cast<std::streamsize>(block.size()));
    hash = fnv1a(hash, block.data(), static_cast<std::size_t>(file.gcount()));
  }
  return fmt::format("{:016x}", hash);
}

const PluginInstanceSpec* instance_in(const std::vector<PluginInstanceSpec>& instances,
                                      const std::string& name) {
  for (const PluginInstanceSpec& instance : instances)
    if (instance.instance == name) return &instance;
  return nullptr;
}

/// The plugin libraries the bench's runs use (the pipelines' sensing, outputs and every agent's
/// predictor and planner), as `registry` serves them once the preflight has built each pipeline.
std::vector<BenchPlugin> bench_plugins(const BenchPlan& plan, const PluginRegistry& registry) {
  std::map<std::string, BenchPlugin> used;
  const auto note = [&](const PluginInstanceSpec* instance) {
    if (instance == nullptr || used.count(instance->plugin) != 0) return;
    const PluginInfo* info = registry.find(instance->plugin);
    if (info == nullptr) return;  // the preflight has reported it
    const std::string library = instance->library.empty()
                                    ? info->library
                                    : fs::weakly_canonical(instance->library).string();
    used[instance->plugin] = {instance->plugin, info->version, library, file_hash(library)};
  };
  const BenchAxes& axes = plan.axes();
  for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)  // a sweep may change a plugin
    for (std::size_t a = 0; a < axes.algorithms.size(); ++a) {
      const PipelineSpec pipeline = plan.pipeline_for({0, a, 0, 0, 0, axes.first_seed, p});
      note(&pipeline.sensing);
      for (const PluginInstanceSpec& output : pipeline.outputs) note(&output);
      for (const AgentSpec& agent : pipeline.agents) {
        note(instance_in(pipeline.predictors, agent.predictor));
        note(instance_in(pipeline.planners, agent.planner));
      }
    }
  std::vector<BenchPlugin> plugins;
  for (auto& [name, plugin] : used) plugins.push_back(std::move(plugin));
  return plugins;
}

/// The child's work: one run, as a journal line. Every failure becomes a record; a plugin that
/// crashes is recorded as crashed, naming the instance and the call (crash_guard.hpp).
std::string run_one(const BenchPlan& plan, PluginRegistry& registry, const std::string& directory,
                    std::uint64_t index, bool keep_log, int threads) {
  install_crash_guard();
  const BenchRun run = bench_run_at(plan.axes(), index);
  RunRecord record = record_skeleton(plan.axes(), run);
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  try {
    const PipelineSpec spec = pipeline_of(plan, run, keep_log);
    std::optional<OutputFolder> folder;
    if (!spec.outputs.empty()) folder.emplace(plan.output_directory(run, directory));
    RunOptions options;
    options.seed = run.seed;
    options.output_directory = folder ? folder->staging() : plan.output_directory(run, directory);
    Pipeline pipeline = build_pipeline(spec, registry, options);
    RunMetrics metrics;
    std::uint64_t digest = 0;
    try {
      RunControls controls;
      controls.threads = threads;
      controls.input_digest = &digest;
      metrics = run_pipeline(pipeline, controls);
    } catch (...) {
      if (folder) folder->publish();  // the run's log up to its failure, in its own folder
      throw;
    }
    if (folder) folder->publish();
    record.outcome = fold_run_metrics(metrics);
    record.input_digest = fmt::format("{:016x}", digest);
    record.timing = run_timing(metrics, elapsed(), process_cpu_seconds(), threads);
  } catch (const PluginCrash& crash) {
    record.status = RunStatus::crashed;
    record.detail = crash.what();
    record.timing.wall_seconds = elapsed();
  } catch (const std::exception& error) {
    record.status = RunStatus::error;
    record.detail = error.what();
    record.timing.wall_seconds = elapsed();
  }
  return to_json_line(record);
}

RunRecord record_of(const BenchAxes& axes, const JobResult& result) {
  if (result.ending == JobResult::Ending::finished) return record_from_json_line(result.output);
  RunRecord record = record_skeleton(axes, bench_run_at(axes, result.job));
  record.status =
      result.ending == JobResult::Ending::crashed ? RunStatus::crashed : RunStatus::overran;
  record.detail = result.detail;
  record.timing.wall_seconds = result.wall_seconds;
  return record;
}

}  // namespace

BenchRunSummary run_bench(const BenchPlan& plan, PluginRegistry& registry,
                          const BenchRunOptions& options) {
  BenchRunSummary summary;
  preflight(plan, registry, options.keep_logs);
  BenchIdentity identity;
  identity.fingerprint = plan.fingerprint();
  identity.bench_file = fs::absolute(plan.spec().path).lexically_normal().string();
  identity.shard = options.shard;
  identity.plugins = bench_plugins(plan, registry);
  BenchDirectory directory = BenchDirectory::for_bench(options.directory, plan.axes(), identity);
  const std::string logs = (fs::path(options.directory) / "logs").string();
  LogBudget budget(options.log_budget, options.keep_logs ? directory_bytes(logs) : 0);
  std::uint64_t without_log = 0;
  std::set<RunKey> done;
  for (const RunRecord& record : directory.records(&summary.warnings)) done.insert(key_of(record));
  std::vector<std::uint64_t> to_run;
  for (const BenchRun& run : plan.runs(options.shard)) {
    ++summary.in_shard;
    if (done.count(key_of(record_skeleton(plan.axes(), run))) != 0)
      ++summary.already_done;
    else
      to_run.push_back(run.index);
  }
  std::optional<BenchProgress> progress;
  if (options.progress != nullptr)
    progress.emplace(*options.progress, to_run.size(), options.interactive);
  ProcessPoolOptions pool;
  pool.jobs = options.jobs;
  pool.time_limit = plan.spec().run_time_limit;
  pool.stop = options.stop;
  const bool finished = run_in_processes(
      to_run,
      [&](std::uint64_t index) {  // in the child, with the parent's budget as it forked
        return run_one(plan, registry, options.directory, index,
                       options.keep_logs && budget.has_room(), options.threads);
      },
      [&](const JobResult& result) {
        const RunRecord record = record_of(plan.axes(), result);
        if (options.keep_logs) {
          const std::string log =
              plan.output_directory(bench_run_at(plan.axes(), result.job), options.directory);
          budget.add(directory_bytes(log));
          without_log += fs::exists(fs::path(log) / "run.csv") ? 0 : 1;
        }
        directory.append(record);
        ++summary.ran;
        const bool not_completed = record.status != RunStatus::completed;
        summary.not_completed += not_completed ? 1 : 0;
        if (progress) progress->run_finished(not_completed);
      },
      pool);
  summary.interrupted = !finished;
  if (options.keep_logs) {
    summary.kept_log_bytes = directory_bytes(logs);
    if (without_log > 0)
      summary.warnings.push_back(fmt::format(
          "--keep-logs: {} of the {} runs kept no log (the logs reached the budget of {} MB, or "
          "the run failed before its log began); --log-budget raises it",
          without_log, summary.ran, budget.budget() / 1000000));
  }
  if (progress) progress->finish(summary.interrupted);
  write_bench_tables(options.directory, plan.axes(),
                     directory.records(nullptr));  // its warnings are in already
  return summary;
}

namespace {

/// Refuses a merge that misses shards of the bench; warns of shards cut short.
void check_shards(const std::vector<std::string>& inputs, const std::vector<BenchDirectory>& shards,
                  std::vector<std::string>* warnings) {
  const std::uint64_t count = shards.front().identity().shard.count;
  std::set<std::uint64_t> present;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Shard& shard = shards[i].identity().shard;
    if (shard.count != count)
      throw BenchError(fmt::format(
          "{} holds shard {}/{} and {} shard {}/{}: merge combines the shards of one split",
          inputs.front(), shards.front().identity().shard.number, count, inputs[i], shard.number,
          shard.count));
    present.insert(shard.number);
  }
  std::vector<std::string> missing;
  for (std::uint64_t k = 1; k <= count; ++k)
    if (present.count(k) == 0) missing.push_back(std::to_string(k));
  if (!missing.empty()) {
    std::string list;
    for (const std::string& k : missing) list += (list.empty() ? "" : ", ") + k;
    throw BenchError(fmt::format(
        "shard{} {} of {} {} missing: merge needs every shard of the bench (run the missing "
        "ones, or pass their directories too)",
        missing.size() == 1 ? "" : "s", list, count, missing.size() == 1 ? "is" : "are"));
  }
  if (warnings == nullptr) return;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const Shard& shard = shards[i].identity().shard;
    std::uint64_t expected = 0;
    for (std::uint64_t index = 0; index < shards[i].axes().run_count(); ++index)
      expected += shard.contains(index) ? 1 : 0;
    const std::size_t recorded = shards[i].records(nullptr).size();
    if (recorded < expected)
      warnings->push_back(fmt::format(
          "{} (shard {}/{}) holds {} of its {} runs: it was cut short; rerun it with the same "
          "--out to finish it, then merge again",
          inputs[i], shard.number, shard.count, recorded, expected));
  }
}

}  // namespace

std::uint64_t merge_benches(const std::vector<std::string>& inputs, const std::string& output,
                            std::vector<std::string>* warnings) {
  if (inputs.empty()) throw BenchError("merge needs at least one results directory");
  std::vector<BenchDirectory> shards;
  for (const std::string& input : inputs) shards.push_back(BenchDirectory::existing(input));
  const BenchDirectory& first = shards.front();
  for (std::size_t i = 1; i < shards.size(); ++i) {
    const BenchDirectory& shard = shards[i];
    if (shard.fingerprint() != first.fingerprint() || !(shard.axes() == first.axes()))
      throw BenchError(
          fmt::format("{} and {} hold different benches (fingerprints {} and {}); merge combines "
                      "shards of one bench",
                      inputs.front(), inputs[i], first.fingerprint(), shard.fingerprint()));
    if (!(shard.identity().plugins == first.identity().plugins))
      throw BenchError(fmt::format(
          "{} and {} were run with different plugin libraries (a plugin rebuilt or changed "
          "between the shards; bench.json lists each one's): their runs are not comparable",
          inputs.front(), inputs[i]));
  }
  check_shards(inputs, shards, warnings);
  std::map<RunKey, RunRecord> merged;
  for (const BenchDirectory& shard : shards) {
    for (RunRecord& record : shard.records(warnings)) {
      const auto [it, inserted] = merged.emplace(key_of(record), record);
      // Timings differ between machines; the deterministic part must not.
      if (!inserted && runs_csv_row(it->second, first.axes().lookaheads) !=
                           runs_csv_row(record, first.axes().lookaheads))
        throw BenchError(fmt::format(
            "run {} is recorded differently in two of the directories (one of them is "
            "from a changed build?)",
            describe_run(first.axes(),
                         locate_run(first.axes(), record.algorithm, record.motion, record.speed,
                                    record.noise, record.seed, record.sweep))));
    }
  }
  if (fs::exists(fs::path(output) / "journal.jsonl"))
    throw BenchError(output + " already holds a journal; merge writes into a new directory");
  BenchIdentity identity = first.identity();
  identity.shard = Shard{};
  BenchDirectory out = BenchDirectory::for_bench(output, first.axes(), identity);
  std::vector<RunRecord> records;
  for (const auto& [key, record] : merged) {
    out.append(record);
    records.push_back(record);
  }
  write_bench_tables(output, first.axes(), records);
  return records.size();
}

}  // namespace foresight
