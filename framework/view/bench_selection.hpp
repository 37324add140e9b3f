// Finding runs in a bench's results directory for foresight view:
//   foresight view BENCH_DIR --cell sinusoid/5/nominal --seed 4 --algorithms MADER POF+MADER
// --cell names the motion, the speed (m/s) and the noise setting, separated by '/', in any order
// (names cannot hold '/': bench_spec.hpp); an axis of the bench with one value may be left out.
// --algorithms names one algorithm or two (an A/B pair on the same seed).
//
// A run's log is where the bench wrote its outputs (bench_plan.hpp's run_output_directory). A
// bench keeps logs only when its pipelines have outputs or it ran with --keep-logs
// (docs/benchmarks.md); a run without one is reported with how to get it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foresight {

struct BenchSelection {
  std::string cell;
  std::uint64_t seed = 0;
  std::vector<std::string> algorithms;
};

struct SelectedRun {
  std::string label;        ///< the algorithm
  std::string directory;    ///< its log
  std::string description;  ///< "POF+MADER / sinusoid / 5 m/s / nominal / seed 4"
  /// The cell's motion, speed and noise as far as the bench sweeps them, and the seed:
  /// {"sinusoid", "5 m/s", "nominal", "seed 4"}; a pipeline's own value ("configured") left out.
  std::vector<std::string> cell;
};

/// Whether `directory` is a bench's results directory (it holds bench.json).
bool is_bench_directory(const std::string& directory);

/// The runs `selection` names in the bench results directory `directory`, in the order of
/// selection.algorithms. Throws ViewError naming the option and the values allowed, or the run
/// whose log the bench did not keep; BenchError when the directory's manifest is unreadable.
std::vector<SelectedRun> select_bench_runs(const std::string& directory,
                                           const BenchSelection& selection);

}  // namespace foresight
