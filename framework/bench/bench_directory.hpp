// BenchDirectory: a bench's results directory, which is also how a bench resumes and merges.
//
//   bench.json     the manifest: the bench's fingerprint, its file, its axes, the shard it holds
//                  and the plugins its runs used (name, version, library and a hash of its file)
//   journal.jsonl  one RunRecord a line (run_record.hpp), appended and flushed as each run ends
//   runs.csv, timing.csv, summary.csv, summary.md, pairs.csv: the tables, rewritten from the
//                  journal whenever a bench stops (finished or interrupted) and by merge
//   logs/          the runs' own outputs, when their pipelines have outputs
//
// Rerunning a bench into the same directory skips every run the journal holds. A directory holds
// one bench, one shard of it, with one build of its plugins: opening it for a bench with another
// fingerprint (the bench file or one of its pipelines changed), for another shard, or with a
// plugin library that changed since (rebuilt with another default, another version) is an error
// naming what differs, not a silent mix of results.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "bench/bench_plan.hpp"
#include "bench/run_record.hpp"

namespace foresight {

/// A plugin library a bench's runs use, as bench.json records it.
struct BenchPlugin {
  std::string name;
  std::string version;
  std::string library;  ///< its path when recorded (not compared: shards may run elsewhere)
  std::string hash;     ///< of the library file's bytes

  bool operator==(const BenchPlugin& other) const {
    return name == other.name && version == other.version && hash == other.hash;
  }
};

/// What identifies a results directory's contents.
struct BenchIdentity {
  std::string fingerprint;  ///< BenchPlan::fingerprint(): the bench file and its pipelines
  std::string bench_file;   ///< absolute path of the bench file
  Shard shard;
  std::vector<BenchPlugin> plugins;  ///< sorted by name
};

class BenchDirectory {
 public:
  /// Creates `path` for the bench, or opens it when it already holds the same bench, shard and
  /// plugins. Throws BenchError when it holds something else (the message says what differs), or
  /// cannot be created or written.
  static BenchDirectory for_bench(const std::string& path, const BenchAxes& axes,
                                  const BenchIdentity& identity);
  /// Opens a directory a bench has written (for merge). Throws BenchError when there is
  /// no readable manifest.
  static BenchDirectory existing(const std::string& path);

  const std::string& path() const { return path_; }
  const BenchAxes& axes() const { return axes_; }
  const BenchIdentity& identity() const { return identity_; }
  const std::string& fingerprint() const { return identity_.fingerprint; }

  /// The journal's records. A line that is not a whole record (a bench killed while writing it)
  /// is skipped and described in *warnings; that run counts as not done. A run recorded twice is
  /// refused (BenchError naming both lines of the journal).
  std::vector<RunRecord> records(std::vector<std::string>* warnings) const;
  /// Appends one record and flushes it to the file.
  void append(const RunRecord& record);

 private:
  BenchDirectory(std::string path, BenchAxes axes, BenchIdentity identity);

  std::string path_;
  BenchAxes axes_;
  BenchIdentity identity_;
  std::ofstream journal_;
};

/// Writes runs.csv, timing.csv, summary.csv, summary.md and pairs.csv into `directory`: the
/// records in canonical order (bench_plan.hpp) and their summary. Throws BenchError when
/// a file cannot be written.
void write_bench_tables(const std::string& directory, const BenchAxes& axes,
                        std::vector<RunRecord> records);

}  // namespace foresight
