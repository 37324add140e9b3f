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

using RunKey = std::tuple<std::string, std::string, double, std::string, std::uint64_t>;

RunKey key_of(const RunRecord& record) {
  return {record.algorithm, record.motion, record.speed, record.noise, record.seed};
}

RunRecord record_skeleton(const BenchAxes& axes, const BenchRun& run) {
  RunRecord record;
  record.algorithm = axes.algorithms[run.algorithm];
  record.motion = axes.motions[run.motion];
  record.speed = axes.speeds[run.speed];
  record.noise = axes.noises[run.noise];
  record.seed = run.seed;
  return record;
}

PipelineSpec pipeline_of(const BenchPlan& plan, const BenchRun& run, bool keep_log) {
  PipelineSpec pipeline = plan.pipeline_for(run);
  return keep_log ? with_kept_log(std::move(pipeline), plan.spec().path) : pipeline;
}

/// Builds each distinct pipeline of the bench once, so that configuration problems surface
/// before the first run, each under the combination it belongs to.
void preflight(const BenchPlan& plan, PluginRegistry& registry, const std::string& directory,
               bool keep_logs) {
  const BenchAxes& axes = plan.axes();
  std::vector<Diagnostic> problems;
  const std::string scratch = (fs::path(directory) / "logs" / ".preflight").string();
  for (std::size_t a = 0; a < axes.algorithms.size(); ++a)
    for (std::size_t m = 0; m < axes.motions.size(); ++m)
      for (std::size_t s = 0; s < axes.speeds.size(); ++s)
        for (std::size_t n = 0; n < axes.noises.size(); ++n) {
          const BenchRun run{0, a, m, s, n, axes.first_seed};
          try {
            RunOptions options;
            options.output_directory = scratch;
            Pipeline pipeline =
                build_pipeline(pipeline_of(plan, run, keep_logs), registry, options);
            pipeline.cleanup();
          } catch (const ConfigError& error) {
            const std::string what = fmt::format("{} / {} / {} m/s / {}", axes.algorithms[a],
                                                 axes.motions[m], axes.speeds[s], axes.noises[n]);
            problems.push_back({SourceLocation{plan.spec().path, 0, 0, ""},
                                "the pipeline of " + what + " cannot be built:"});
            problems.insert(problems.end(), error.diagnostics().begin(), error.diagnostics().end());
          }
        }
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  if (!problems.empty()) throw ConfigError(problems);
}

/// The child's work: one run, as a journal line. Every failure becomes a record.
std::string run_one(const BenchPlan& plan, PluginRegistry& registry, const std::string& directory,
                    std::uint64_t index, bool keep_log) {
  const BenchRun run = bench_run_at(plan.axes(), index);
  RunRecord record = record_skeleton(plan.axes(), run);
  const auto started = std::chrono::steady_clock::now();
  try {
    RunOptions options;
    options.seed = run.seed;
    options.output_directory = plan.output_directory(run, directory);
    Pipeline pipeline = build_pipeline(pipeline_of(plan, run, keep_log), registry, options);
    const RunMetrics metrics = run_pipeline(pipeline);
    record.outcome = fold_run_metrics(metrics);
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
  preflight(plan, registry, options.directory, options.keep_logs);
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
                       options.keep_logs && budget.has_room());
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
        throw BenchError(
            fmt::format("run {} / {} / {} m/s / {} / seed {} is recorded differently in two of the "
                        "directories (one of them is from a changed build?)",
                        record.algorithm, record.motion, record.speed, record.noise, record.seed));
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
