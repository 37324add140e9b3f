// The run logs a bench keeps for foresight view (`foresight bench BENCH --keep-logs`), within a
// size budget.
//
// Bench pipelines have no outputs (a run's record is its journal line), so a failed run can be
// counted but not looked at. With --keep-logs each run also gets a `run_log` output, unless its
// pipeline has one already, with what a replay needs and no more (kept_log_params()): the true
// states every 0.05 s of simulated time, the forecasts, the plans and their candidates, no
// measurement rows. It writes to the run's own folder, logs/<algorithm>/<motion>/<speed>ms/
// <noise>/seed-N/ (bench_plan.hpp). docs/benchmarks.md gives the bytes a run takes.
//
// The logs stop at a budget: before each run starts, the bytes under logs/ so far (those of an
// earlier, resumed bench included) are compared with it, and once they reach it the later runs
// keep no log; the bench says how many. With --jobs N the runs still running when the budget is
// reached finish their logs, so the total can pass it by at most N runs' logs. A log changes no
// result: outputs only watch a run.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "config/pipeline_spec.hpp"

namespace foresight {

/// --log-budget's default: 2 GB.
inline constexpr std::uint64_t kDefaultLogBudgetBytes = 2'000'000'000;

/// `pipeline` with a `run_log` output named `kept_log` added (kept_log_params()), unless it has a
/// run_log output already; `bench_file` is where its (invented) parameters are said to come from
/// in messages.
PipelineSpec with_kept_log(PipelineSpec pipeline, const std::string& bench_file);

/// The run_log parameters of a kept log for a pipeline stepping every `step` s.
std::map<std::string, RawParam> kept_log_params(double step, const std::string& bench_file);

/// The bytes of the regular files under `path` (0 when it does not exist).
std::uint64_t directory_bytes(const std::string& path);

/// What --keep-logs has used of its budget.
class LogBudget {
 public:
  /// `existing`: bytes already under logs/ (a resumed bench).
  LogBudget(std::uint64_t budget, std::uint64_t existing) : budget_(budget), used_(existing) {}

  /// Whether the next run to start keeps a log.
  bool has_room() const { return used_ < budget_; }
  void add(std::uint64_t bytes) { used_ += bytes; }

  std::uint64_t budget() const { return budget_; }
  std::uint64_t used() const { return used_; }

 private:
  std::uint64_t budget_;
  std::uint64_t used_;
};

}  // namespace foresight
