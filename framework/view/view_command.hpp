// `foresight view`: a run (or two, or an A/B pair of a bench) as one self-contained HTML page with
// an interactive 3D replay (docs/viewer.md).
//
//   foresight view RUN_DIR [RUN_DIR2] [--out FILE.html]
//   foresight view BENCH_DIR --cell MOTION/SPEED/NOISE --seed N --algorithms A [B] [--out
//   FILE.html]
//
// The command's options live here, beside the code that runs it, so that the program's main()
// only registers the subcommand and calls view_command().
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace foresight {

struct ViewOptions {
  std::vector<std::string> inputs;  ///< one or two run directories, or a bench directory
  std::string out;                  ///< the page; empty: a default next to the input
  std::string config;               ///< the pipeline file for the layers; empty: the logged one
  std::string cell;                 ///< bench only
  std::optional<std::uint64_t> seed;
  std::vector<std::string> algorithms;
  double truth_step = 0.05;
  std::size_t forecast_points = 12;
  double forecast_interval = 0.0;
  std::size_t max_forecast_points = 60000;
  std::size_t max_candidate_points = 120000;
};

/// Registers the `view` subcommand of `app`, filling `options`.
CLI::App* add_view_subcommand(CLI::App& app, ViewOptions& options);

/// Writes the page and reports it on `out`. Throws ViewError (or BenchError for an unreadable
/// bench manifest) for inputs it cannot use and when the page cannot be written.
int view_command(const ViewOptions& options, std::ostream& out);

}  // namespace foresight
