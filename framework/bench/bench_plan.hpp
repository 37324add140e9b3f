// BenchPlan: a bench file made concrete: its base pipelines loaded and checked, its axes fixed, and
// every run it asks for in one canonical order.
//
// The canonical order is sweep point, motion, noise, speed, seed, algorithm (outermost first): the
// algorithms of one seed are neighbours, so a partial bench still holds paired runs. A bench
// without `sweep` has one sweep point (no key set), so its order and indices are those of the
// axes before the sweep existed. runs.csv is written in
// this order whatever order the runs finished in, which is what makes it byte-identical for any
// --jobs; shard k of N runs the runs whose canonical index i has i mod N == k - 1.
//
// Each run's pipeline is its algorithm's base pipeline read with the sweep point's keys set
// (config/pipeline_override.hpp), with, for every agent, the algorithm's predictor and planner
// instances; the layout's motion (by name: the paper's four or the pipeline's world.motions) and
// speed; and the noise setting's sensing parameters. The run seed is the bench seed, so every
// algorithm of a seed sees the same obstacle layout and the same noise draws (seeds are derived by
// role, never by instance: runtime/seeds.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/bench_spec.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {

/// The values a bench sweeps, as they label its tables. A motion or speed the bench leaves to the
/// pipelines has one entry: the pipelines' common value, or "configured" / NaN when they differ.
struct BenchAxes {
  std::vector<std::string> algorithms;
  std::vector<std::string> motions;
  std::vector<double> speeds;  ///< m/s
  std::vector<std::string> noises;
  /// The swept pipeline keys (empty without `sweep`), and every combination of their values as
  /// written, one point a row (a single empty point without `sweep`).
  std::vector<std::string> sweep_keys;
  std::vector<std::vector<std::string>> sweep_points{{}};
  std::uint64_t first_seed = 1;
  std::uint64_t seed_count = 0;
  std::vector<std::pair<std::string, std::string>> pairs;  ///< (A, B) compared on the same seeds
  std::vector<double> lookaheads;  ///< s, forecast-accuracy columns (union over the pipelines)

  std::uint64_t run_count() const {
    return sweep_points.size() * algorithms.size() * motions.size() * speeds.size() *
           noises.size() * seed_count;
  }
  bool operator==(const BenchAxes& other) const;
};

/// One run: indices into the axes, and its seed.
struct BenchRun {
  std::uint64_t index = 0;  ///< canonical position
  std::size_t algorithm = 0;
  std::size_t motion = 0;
  std::size_t speed = 0;
  std::size_t noise = 0;
  std::uint64_t seed = 0;
  std::size_t sweep = 0;  ///< the sweep point
};

/// "agents.count=8, comm.delay=0.1": a sweep point as the tables label it; "" for no sweep.
std::string sweep_label(const std::vector<std::string>& keys,
                        const std::vector<std::string>& values);

/// The run at canonical position `index` of `axes` (index < axes.run_count()).
BenchRun bench_run_at(const BenchAxes& axes, std::uint64_t index);

/// The run with these labels: its indices and canonical position. Throws BenchError
/// naming the label that is not on the axes (a record from another bench).
BenchRun locate_run(const BenchAxes& axes, const std::string& algorithm, const std::string& motion,
                    double speed, const std::string& noise, std::uint64_t seed,
                    const std::vector<std::string>& sweep = {});

/// The canonical index of run (sweep, motion, noise, speed, seed, algorithm) indices.
std::uint64_t canonical_index(const BenchAxes& axes, const BenchRun& run);

/// "POF+MADER / sinusoid / 5 m/s / sigma 0.2 / seed 3" (then the sweep point, if any), for
/// messages and progress.
std::string describe_run(const BenchAxes& axes, const BenchRun& run);

/// Where `run` writes its outputs (if its pipeline has any) under the results directory
/// `output_root`: logs/<algorithm>/<motion>/<speed>ms/<noise>/seed-N, spaces as underscores.
std::string run_output_directory(const BenchAxes& axes, const BenchRun& run,
                                 const std::string& output_root);

/// A shard of a bench: runs with index mod count == number - 1 (1 <= number <= count).
struct Shard {
  std::uint64_t number = 1;
  std::uint64_t count = 1;
  bool contains(std::uint64_t index) const { return index % count == number - 1; }
};

/// Parses "k/N"; throws std::invalid_argument saying what is allowed.
Shard parse_shard(const std::string& text);

class BenchPlan {
 public:
  /// Loads every algorithm's pipeline at every sweep point and checks that the bench fits them:
  /// the named predictor and planner instances exist, a pipeline whose motion or speed is swept
  /// has a world.layout and knows every motion named, and each sweep point's keys lead somewhere
  /// and hold values the pipeline accepts. Throws ConfigError (every problem, with its place in
  /// the bench file).
  explicit BenchPlan(BenchSpec spec);

  const BenchSpec& spec() const { return spec_; }
  const BenchAxes& axes() const { return axes_; }
  /// Identifies the bench: a hash of the bench file's text and of each pipeline file's text. A
  /// results directory holds the runs of one fingerprint only.
  const std::string& fingerprint() const { return fingerprint_; }

  /// The runs of `shard`, in canonical order.
  std::vector<BenchRun> runs(const Shard& shard = {}) const;

  /// The pipeline of `run` (see the file comment), with the run seed as its seed.
  PipelineSpec pipeline_for(const BenchRun& run) const;

  /// run_output_directory() of `run` on this bench's axes.
  std::string output_directory(const BenchRun& run, const std::string& output_root) const;

 private:
  BenchSpec spec_;
  std::vector<std::vector<PipelineSpec>> pipelines_;  ///< per algorithm, per sweep point
  BenchAxes axes_;
  std::string fingerprint_;
};

}  // namespace foresight
