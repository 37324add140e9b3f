// BenchSpec: a bench file, parsed and checked for structure. A bench is a sweep over algorithms
// (named pipeline variants), obstacle motions, obstacle speeds, sensing-noise settings, any other
// pipeline keys (`sweep`) and seeds; `foresight bench` runs every combination (docs/benchmarks.md,
// "The bench command").
//
//   pipeline: ../scenarios/paper_crossing.yaml   # the base pipeline (relative to this file)
//   algorithms:
//     MADER:     {predictor: hold}               # instances of the base pipeline, for every agent
//     POF+MADER: {predictor: pof}
//   motions: [straight, sinusoid, vertical_wave, trefoil]
//   speeds: [1, 3, 5, 10]
//   noise:
//     - {name: sigma 0.2, noise: isotropic, sigma: 0.2}   # sensing parameters to set
//   sweep: {agents.perception_range: [5, 10]}      # any pipeline key (pipeline_override.hpp)
//   seeds: {first: 1, count: 10}
//   pairs: [[POF+MADER, MADER]]
//
// Like load_pipeline(), load_bench() reports every problem at once, with file, line, key and what
// is allowed. Whether an algorithm's instances exist in its pipeline, and whether a noise
// setting's parameters fit the sensing plugin, is checked when the bench is planned (bench module),
// since that needs the pipelines and the plugins.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "config/pipeline_spec.hpp"

namespace foresight {

struct BenchAlgorithm {
  std::string name;       ///< as in the tables, e.g. "POF+MADER"
  std::string pipeline;   ///< absolute path of its base pipeline
  std::string predictor;  ///< instance every agent uses; empty: as the pipeline says
  std::string planner;    ///< the same for the planner
  SourceLocation where;
};

struct BenchNoise {
  std::string name;                         ///< as in the tables, e.g. "sigma 0.2"
  std::map<std::string, RawParam> sensing;  ///< sensing parameters set on the pipeline's source
  SourceLocation where;
};

/// One key of `sweep`: a pipeline key and the values it takes, each its own column of the tables.
struct BenchSweep {
  std::string key;               ///< a dotted pipeline path (config/pipeline_override.hpp)
  std::vector<RawParam> values;  ///< as written, in order
  SourceLocation where;
};

struct BenchPair {
  std::string a;  ///< the algorithm compared ...
  std::string b;  ///< ... against this one, on the same seeds
  SourceLocation where;
};

struct BenchSpec {
  std::string path;  ///< the file as given
  std::string text;  ///< its contents (part of the bench's fingerprint)
  std::vector<BenchAlgorithm> algorithms;
  /// Motion names: the paper's four or the pipelines' world.motions; empty: each pipeline's own.
  std::vector<std::string> motions;
  SourceLocation motions_where;
  std::vector<double> speeds;  ///< m/s; empty: each pipeline's own layout speed
  SourceLocation speeds_where;
  std::vector<BenchNoise> noises;  ///< empty: the sensing as configured
  /// The swept keys; every combination of their values is a point of one more axis.
  std::vector<BenchSweep> sweeps;
  std::uint64_t first_seed = 1;
  std::uint64_t seed_count = 10;
  double run_time_limit = 600.0;  ///< s of wall time one run may take before it is stopped
  std::vector<BenchPair> pairs;
};

/// Parses and checks the bench file at `path`; throws ConfigError listing every problem found.
BenchSpec load_bench(const std::string& path);

/// The same, from text; `name` stands in for the file name, `directory` resolves pipelines.
BenchSpec parse_bench(const std::string& yaml_text, const std::string& name,
                      const std::string& directory);

}  // namespace foresight
