#include "bench/bench_runner.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "bench/bench_directory.hpp"
#include "bench/bench_error.hpp"
#include "bench/process_pool.hpp"
#include "bench/progress.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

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

/// Builds each distinct pipeline of the bench once, so that configuration problems surface
/// before the first run, each under the combination it belongs to.
void preflight(const BenchPlan& plan, PluginRegistry& registry, const std::string& directory) {
  const BenchAxes& axes = plan.axes();
  std::vector<Diagnostic> problems;
  const std::string scratch = (fs::path(directory) / "logs" / ".preflight").string();
  for (std::size_t p = 0; p < axes.sweep_points.size(); ++p)
    for (std::size_t a = 0; a < axes.algorithms.size(); ++a)
      for (std::size_t m = 0; m < axes.motions.size(); ++m)
        for (std::size_t s = 0; s < axes.speeds.size(); ++s)
          for (std::size_t n = 0; n < axes.noises.size(); ++n) {
            const BenchRun run{0, a, m, s, n, axes.first_seed, p};
            try {
              RunOptions options;
              options.output_directory = scratch;
              Pipeline pipeline = build_pipeline(plan.pipeline_for(run), registry, options);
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
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  if (!problems.empty()) throw ConfigError(problems);
}

/// The child's work: one run, as a journal line. Every failure becomes a record.
std::string run_one(const BenchPlan& plan, PluginRegistry& registry, const std::string& directory,
                    std::uint64_t index) {
  const BenchRun run = bench_run_at(plan.axes(), index);
  RunRecord record = record_skeleton(plan.axes(), run);
  const auto started = std::chrono::steady_clock::now();
  try {
    RunOptions options;
    options.seed = run.seed;
    options.output_directory = plan.output_directory(run, directory);
    Pipeline pipeline = build_pipeline(plan.pipeline_for(run), registry, options);
    std::uint64_t digest = 0;
    const RunMetrics metrics = run_pipeline(pipeline, &digest);
    record.outcome = fold_run_metrics(metrics);
    record.input_digest = fmt::format("{:016x}", digest);
    record.timing = run_timing(
        metrics, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  } catch (const std::exception& error) {
    record.status = RunStatus::error;
    record.detail = error.what();
    record.timing.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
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
  BenchDirectory directory = BenchDirectory::for_bench(options.directory, plan);
  preflight(plan, registry, options.directory);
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
      [&](std::uint64_t index) { return run_one(plan, registry, options.directory, index); },
      [&](const JobResult& result) {
        const RunRecord record = record_of(plan.axes(), result);
        directory.append(record);
        ++summary.ran;
        const bool not_completed = record.status != RunStatus::completed;
        summary.not_completed += not_completed ? 1 : 0;
        if (progress) progress->run_finished(not_completed);
      },
      pool);
  summary.interrupted = !finished;
  if (progress) progress->finish(summary.interrupted);
  write_bench_tables(options.directory, plan.axes(),
                     directory.records(nullptr));  // its warnings are in already
  return summary;
}

std::uint64_t merge_benches(const std::vector<std::string>& inputs, const std::string& output,
                            std::vector<std::string>* warnings) {
  if (inputs.empty()) throw BenchError("merge needs at least one results directory");
  const BenchDirectory first = BenchDirectory::existing(inputs.front());
  std::map<RunKey, RunRecord> merged;
  for (const std::string& input : inputs) {
    const BenchDirectory shard = BenchDirectory::existing(input);
    if (shard.fingerprint() != first.fingerprint() || !(shard.axes() == first.axes()))
      throw BenchError(
          fmt::format("{} and {} hold different benches (fingerprints {} and {}); merge combines "
                      "shards of one bench",
                      inputs.front(), input, first.fingerprint(), shard.fingerprint()));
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
  BenchDirectory out =
      BenchDirectory::for_manifest(output, first.axes(), first.fingerprint(), first.bench_file());
  std::vector<RunRecord> records;
  for (const auto& [key, record] : merged) {
    out.append(record);
    records.push_back(record);
  }
  write_bench_tables(output, first.axes(), records);
  return records.size();
}

}  // namespace foresight
