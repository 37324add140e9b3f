// The bench command's two halves: run a bench (all of it, or one shard) into a results directory,
// and merge the directories of several shards into one.
//
// run_bench() first builds every distinct pipeline of the bench once (algorithm x motion x speed x
// noise, at the first seed), so a bad parameter or plugin is reported before any run starts and
// names the combination. It then opens the directory for the bench, its shard and the plugin
// libraries those pipelines use (bench_directory.hpp), runs the runs the directory does not yet
// hold, each in its own process (process_pool.hpp) with the crash guard installed, appends each
// record to the journal as it ends, and rewrites the tables when it stops. With keep_logs, runs
// also keep a run log for foresight view while the logs fit the budget (kept_logs.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bench/bench_plan.hpp"
#include "bench/kept_logs.hpp"
#include "loader/plugin_registry.hpp"

namespace foresight {

struct BenchRunOptions {
  std::string directory;  ///< the results directory
  int jobs = 1;
  int threads = 1;  ///< planning threads of each run (RunControls::threads)
  Shard shard;
  std::ostream* progress = nullptr;         ///< where progress goes (none when null)
  bool interactive = false;                 ///< draw a progress bar (a terminal)
  const std::atomic<bool>* stop = nullptr;  ///< set on Ctrl-C
  bool keep_logs = false;                   ///< --keep-logs (kept_logs.hpp)
  std::uint64_t log_budget = kDefaultLogBudgetBytes;
};

struct BenchRunSummary {
  std::uint64_t in_shard = 0;       ///< runs of the bench (or of its shard)
  std::uint64_t already_done = 0;   ///< found in the directory and skipped
  std::uint64_t ran = 0;            ///< run now
  std::uint64_t not_completed = 0;  ///< of those: crashed, overran or error
  bool interrupted = false;
  std::vector<std::string> warnings;  ///< e.g. a cut-off journal line
  std::uint64_t kept_log_bytes = 0;   ///< under logs/ at the end, with keep_logs
};

/// Throws ConfigError when a pipeline of the bench cannot be built, BenchError when the
/// directory holds another bench, another shard or results of other plugin builds, or cannot be
/// written.
BenchRunSummary run_bench(const BenchPlan& plan, PluginRegistry& registry,
                          const BenchRunOptions& options);

/// Merges the results directories `inputs` (every shard of one bench) into `output`, writing its
/// manifest, journal and tables. Throws BenchError when they hold different benches or plugin
/// builds, miss a shard (naming it), or record the same run differently; a shard cut short is a
/// warning. Returns the number of runs merged.
std::uint64_t merge_benches(const std::vector<std::string>& inputs, const std::string& output,
                            std::vector<std::string>* warnings);

}  // namespace foresight
