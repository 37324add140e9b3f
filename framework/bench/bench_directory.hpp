// BenchDirectory: a bench's results directory, which is also how a bench resumes and merges.
//
//   bench.json     the manifest: the bench's fingerprint, its file, and its axes
//   journal.jsonl  one RunRecord a line (run_record.hpp), appended and flushed as each run ends
//   runs.csv, timing.csv, summary.csv, summary.md, pairs.csv: the tables, rewritten from the
//                  journal whenever a bench stops (finished or interrupted) and by merge
//   logs/          the runs' own outputs, when their pipelines have outputs
//
// Rerunning a bench into the same directory skips every run the journal holds. A directory holds
// one bench: opening it for a bench with another fingerprint (the bench file or one of its
// pipelines changed) is an error, not a silent mix of results.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_plan.hpp"
#include "bench/run_record.hpp"

namespace foresight {

class BenchDirectory {
 public:
  /// Creates `path` for the bench, or opens it when it already holds the same bench. Throws
  /// BenchError when it holds another bench, or cannot be created or written.
  static BenchDirectory for_bench(const std::string& path, const BenchPlan& plan);
  /// The same for a bench known by its manifest's contents (merge writes its output so).
  static BenchDirectory for_manifest(const std::string& path, const BenchAxes& axes,
                                     const std::string& fingerprint, const std::string& bench_file);
  /// Opens a directory a bench has written (for merge). Throws BenchError when there is
  /// no readable manifest.
  static BenchDirectory existing(const std::string& path);

  const std::string& path() const { return path_; }
  const BenchAxes& axes() const { return axes_; }
  const std::string& fingerprint() const { return fingerprint_; }
  const std::string& bench_file() const {
    return bench_file_;
  }  ///< absolute path of the bench file

  /// The journal's records. A line that is not a whole record (a bench killed while writing it)
  /// is skipped and described in *warnings; that run counts as not done.
  std::vector<RunRecord> records(std::vector<std::string>* warnings) const;
  /// Appends one record and flushes it to the file.
  void append(const RunRecord& record);

 private:
  BenchDirectory(std::string path, BenchAxes axes, std::string fingerprint, std::string bench_file);

  std::string path_;
  BenchAxes axes_;
  std::string fingerprint_;
  std::string bench_file_;
  std::ofstream journal_;
};

/// Writes runs.csv, timing.csv, summary.csv, summary.md and pairs.csv into `directory`: the
/// records in canonical order (bench_plan.hpp) and their summary. Throws BenchError when
/// a file cannot be written.
void write_bench_tables(const std::string& directory, const BenchAxes& axes,
                        std::vector<RunRecord> records);

}  // namespace foresight
