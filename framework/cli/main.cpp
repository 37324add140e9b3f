// The `foresight` program: run, validate and inspect pipelines. docs/architecture.md lists the
// commands and exit codes; `foresight --help` prints them.
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <boost/filesystem.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "bench/bench_directory.hpp"
#include "bench/bench_error.hpp"
#include "bench/bench_runner.hpp"
#include "bench/bench_summary.hpp"
#include "cli/run_report.hpp"
#include "config/bench_spec.hpp"
#include "config/pipeline_spec.hpp"
#include "foresight/version.hpp"
#include "loader/boundary.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/run_loop.hpp"

namespace foresight {
namespace {

/// Exit codes, documented in docs/architecture.md.
enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,
  kUsageError = 2,
  kConfigurationError = 3,
  kRunFailed = 4,
  kInterrupted = 130,
};

std::atomic<bool> g_stop_requested{false};

extern "C" void request_stop(int) { g_stop_requested.store(true); }

/// Ctrl-C (and SIGTERM, as a batch scheduler sends) stops a bench cleanly instead of killing it.
void stop_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string default_output_directory(const std::string& config_path, std::uint64_t seed) {
  return (boost::filesystem::path("out") / boost::filesystem::path(config_path).stem() /
          fmt::format("seed-{}", seed))
      .string();
}

int run_command(const std::string& config_path, const std::optional<std::uint64_t>& seed,
                std::string output_directory, bool quiet) {
  const PipelineSpec spec = load_pipeline(config_path);
  PluginRegistry registry;
  registry.scan(plugin_search_path(spec.plugin_paths));
  RunOptions options;
  options.seed = seed;
  options.output_directory = output_directory.empty()
                                 ? default_output_directory(config_path, seed.value_or(spec.seed))
                                 : output_directory;
  Pipeline pipeline = build_pipeline(spec, registry, options);
  const RunMetrics metrics = run_pipeline(pipeline);
  if (!quiet) std::cout << format_run_report(metrics, config_path);
  if (!quiet && !spec.outputs.empty())
    std::cout << "  outputs written to " << options.output_directory << "\n";
  return kSuccess;
}

int validate_command(const std::string& config_path) {
  const PipelineSpec spec = load_pipeline(config_path);
  PluginRegistry registry;
  registry.scan(plugin_search_path(spec.plugin_paths));
  RunOptions options;
  options.output_directory = default_output_directory(config_path, spec.seed);
  Pipeline pipeline = build_pipeline(spec, registry, options);
  pipeline.cleanup();
  std::cout << config_path << ": valid (" << spec.agents.size() << " agent"
            << (spec.agents.size() == 1 ? "" : "s") << ", sensing " << spec.sensing.plugin << ", "
            << spec.outputs.size() << " output" << (spec.outputs.size() == 1 ? "" : "s") << ")\n";
  return kSuccess;
}

void print_plugin_list(const PluginRegistry& registry) {
  std::cout << fmt::format("{:<10} {:<14} {:<9} {}\n", "KIND", "NAME", "VERSION", "DESCRIPTION");
  for (const PluginInfo& info : registry.plugins())
    std::cout << fmt::format("{:<10} {:<14} {:<9} {}\n           from {}\n", to_string(info.kind),
                             info.name, info.version, info.description, info.library);
  for (const PluginInfo& info : registry.shadowed())
    std::cout << fmt::format("note: {} {} from {} is shadowed by an earlier directory\n",
                             to_string(info.kind), info.name, info.library);
  for (const LoadProblem& problem : registry.problems())
    std::cout << "problem: " << problem.message << "\n";
  std::cout << "searched:";
  for (const std::string& directory : registry.searched()) std::cout << ' ' << directory;
  std::cout << "\n";
}

int describe_plugin(const PluginRegistry& registry, const std::string& name) {
  const PluginInfo* info = registry.find(name);
  if (info == nullptr) {
    std::vector<std::string> names;
    for (const PluginInfo& known : registry.plugins()) names.push_back(known.name);
    std::cerr << "foresight: no plugin named '" << name << "'" << did_you_mean(name, names)
              << "; `foresight plugins` lists them\n";
    return kConfigurationError;
  }
  const std::shared_ptr<Plugin> plugin = registry.create(info->kind, name);
  const ParamSchema schema =
      call_plugin(name, "parameters()", [&] { return plugin->parameters(); });
  std::cout << fmt::format("{} {} {} ({})\n  {}\n  library: {}\nparameters:\n",
                           to_string(info->kind), info->name, info->version, info->build_type,
                           info->description, info->library);
  if (schema.specs().empty()) std::cout << "  (none)\n";
  for (const ParamSpec& spec : schema.specs())
    std::cout << fmt::format(
        "  {:<26} {}\n  {:<26} {}: {}\n", spec.name, spec.allowed(), "",
        spec.is_required() ? "required" : "default " + format_value(*spec.default_value), spec.doc);
  return kSuccess;
}

int plugins_command(const std::vector<std::string>& directories, const std::string& describe) {
  PluginRegistry registry;
  registry.scan(plugin_search_path(directories));
  if (!describe.empty()) return describe_plugin(registry, describe);
  print_plugin_list(registry);
  return kSuccess;
}

/// --shard: "k/N", or "slurm" for the task of a Slurm job array (its task id among the array's).
Shard shard_from_option(const std::string& text) {
  if (text != "slurm") return parse_shard(text);
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* first = std::getenv("SLURM_ARRAY_TASK_MIN");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || first == nullptr || count == nullptr)
    throw std::invalid_argument(
        "--shard slurm needs SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT "
        "(run it inside a "
        "Slurm job array, sbatch --array=1-N)");
  return parse_shard(std::to_string(std::stoll(id) - std::stoll(first) + 1) + "/" + count);
}

std::string default_bench_directory(const std::string& bench_path, const Shard& shard) {
  boost::filesystem::path path =
      boost::filesystem::path("out") / "bench" / boost::filesystem::path(bench_path).stem();
  if (shard.count > 1) path /= fmt::format("shard-{}-of-{}", shard.number, shard.count);
  return path.string();
}

void print_bench_totals(const BenchDirectory& directory) {
  const BenchSummary summary = summarise_bench(directory.axes(), directory.records(nullptr));
  for (const std::string& warning : summary.warnings) std::cerr << "warning: " << warning << "\n";
  std::cout << fmt::format("{:<22} {:>6} {:>10} {:>9} {:>12}\n", "algorithm", "runs", "successes",
                           "success", "nav time");
  for (const AlgorithmTotal& total : summary.totals)
    std::cout << fmt::format("{:<22} {:>6} {:>10} {:>8.1f}% {:>10.2f} s\n", total.algorithm,
                             total.runs, total.successes, 100.0 * total.success_rate,
                             total.navigation_duration);
  for (const PairComparison& pair : summary.pairs)
    if (pair.scope == "all")
      std::cout << fmt::format(
          "{} vs {}: {:+.1f} points of success on {} paired seeds (McNemar p = {:.3g}), navigation "
          "time {:+.1f}%\n",
          pair.a, pair.b, 100.0 * pair.difference, pair.paired_seeds, pair.p_value,
          100.0 * pair.navigation_change);
}

int bench_command(const std::string& bench_path, int jobs, std::string directory,
                  const std::string& shard_text) {
  Shard shard;
  try {
    if (!shard_text.empty()) shard = shard_from_option(shard_text);
  } catch (
      const std::logic_error& error) {  // invalid_argument, and out_of_range from the Slurm numbers
    std::cerr << "foresight: " << error.what() << "\n";
    return kUsageError;
  }
  const BenchPlan plan(load_bench(bench_path));
  PluginRegistry registry;
  std::vector<std::string> plugin_paths;
  for (const BenchAlgorithm& algorithm : plan.spec().algorithms) {
    const std::vector<std::string> paths = load_pipeline(algorithm.pipeline).plugin_paths;
    plugin_paths.insert(plugin_paths.end(), paths.begin(), paths.end());
  }
  registry.scan(plugin_search_path(plugin_paths));
  BenchRunOptions options;
  options.directory = directory.empty() ? default_bench_directory(bench_path, shard) : directory;
  options.jobs =
      jobs > 0 ? jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  options.shard = shard;
  options.progress = &std::cerr;
  options.interactive = isatty(STDERR_FILENO) != 0;
  options.stop = &g_stop_requested;
  stop_on_interrupt();
  std::cerr << fmt::format(
      "bench {}: {} runs ({} algorithms x {} motions x {} speeds x {} noise{} x {} seeds){}, {} at "
      "once, "
      "into {}\n",
      bench_path, plan.runs(shard).size(), plan.axes().algorithms.size(),
      plan.axes().motions.size(), plan.axes().speeds.size(), plan.axes().noises.size(),
      plan.axes().sweep_keys.empty()
          ? std::string()
          : fmt::format(" x {} sweep points", plan.axes().sweep_points.size()),
      plan.axes().seed_count,
      shard.count > 1 ? fmt::format(" in shard {}/{}", shard.number, shard.count) : "",
      options.jobs, options.directory);
  const BenchRunSummary summary = run_bench(plan, registry, options);
  for (const std::string& warning : summary.warnings) std::cerr << "warning: " << warning << "\n";
  if (summary.already_done > 0)
    std::cerr << fmt::format("bench: {} runs were already in {} and were not run again\n",
                             summary.already_done, options.directory);
  print_bench_totals(BenchDirectory::existing(options.directory));
  std::cout << "tables in " << options.directory
            << ": runs.csv, summary.md, summary.csv, pairs.csv, timing.csv\n";
  return summary.interrupted ? kInterrupted : kSuccess;
}

int merge_command(const std::vector<std::string>& inputs, std::string output) {
  if (output.empty())
    output = (boost::filesystem::path(inputs.front()).parent_path() / "merged").string();
  std::vector<std::string> warnings;
  const std::uint64_t merged = merge_benches(inputs, output, &warnings);
  for (const std::string& warning : warnings) std::cerr << "warning: " << warning << "\n";
  const BenchDirectory directory = BenchDirectory::existing(output);
  std::cout << fmt::format("merged {} runs of {} from {} directories into {}\n", merged,
                           directory.axes().run_count(), inputs.size(), output);
  print_bench_totals(directory);
  return kSuccess;
}

/// Runs `command`, mapping each failure to its exit code and a message on stderr.
template <typename Command>
int reporting_failures(Command&& command) {
  try {
    return command();
  } catch (const ConfigError& error) {
    std::cerr << "foresight: configuration error:\n" << error.what() << "\n";
    return kConfigurationError;
  } catch (const UnknownPluginError& error) {
    std::cerr << "foresight: " << error.what() << "\n";
    return kConfigurationError;
  } catch (const LoadError& error) {
    std::cerr << "foresight: " << error.what() << "\n";
    return kConfigurationError;
  } catch (const PluginError& error) {
    std::cerr << "foresight: the run failed: " << error.what() << "\n";
    return kRunFailed;
  } catch (const RunError& error) {
    std::cerr << "foresight: the run failed: " << error.what() << "\n";
    return kRunFailed;
  } catch (const BenchError& error) {
    std::cerr << "foresight: " << error.what() << "\n";
    return kConfigurationError;
  } catch (const std::exception& error) {
    std::cerr << "foresight: internal error: " << error.what() << "\n";
    return kInternalError;
  }
}

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) {
  using namespace foresight;
  spdlog::set_default_logger(spdlog::stderr_color_mt("foresight"));
  spdlog::set_pattern("[%l] %v");

  CLI::App app{
      "Foresight: UAV trajectory planning among moving obstacles, with predictor and planner "
      "plugins."};
  app.set_version_flag("--version", std::string("foresight ") + kVersion + " (plugin ABI " +
                                        std::to_string(kAbiVersion) + ")");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 internal error; 2 usage error; 3 configuration error (pipeline or "
      "bench file,\n"
      "plugin parameters, unknown or unloadable plugin, a plugin refusing its configuration, a "
      "results\n"
      "directory that holds another bench); 4 the run failed (a plugin failed while running); 130 "
      "a bench\n"
      "stopped by Ctrl-C (its finished runs are kept). Plugins are searched in the pipeline's "
      "plugin_paths, then\n"
      "FORESIGHT_PLUGIN_PATH (colon-separated), then the install location.");

  std::string config_path;
  std::optional<std::uint64_t> seed;
  std::string output_directory;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "Run a pipeline once and print its metrics.");
  run->add_option("config", config_path, "The pipeline YAML file.")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--seed", seed, "Run seed (overrides the file's `seed`).");
  run->add_option("--out", output_directory,
                  "Directory for the outputs (default out/<config>/seed-<N>).");
  run->add_flag("--quiet", quiet, "Do not print the report.");

  auto* validate =
      app.add_subcommand("validate", "Check a pipeline: YAML, plugins, parameters, configuration.");
  validate->add_option("config", config_path, "The pipeline YAML file.")
      ->required()
      ->check(CLI::ExistingFile);

  std::vector<std::string> plugin_directories;
  std::string describe;
  auto* plugins =
      app.add_subcommand("plugins", "List the plugins found, or describe one's parameters.");
  plugins->add_option("--describe", describe, "Print the parameter schema of plugin NAME.");
  plugins->add_option("--plugin-path", plugin_directories, "Search these directories first.");

  std::string bench_path;
  int jobs = 0;
  std::string bench_directory;
  std::string shard;
  auto* bench = app.add_subcommand("bench",
                                   "Run a bench file's sweep (algorithms x motions x speeds x "
                                   "noise x seeds) into a results directory.");
  bench->add_option("bench", bench_path, "The bench YAML file (configs/bench/*.yaml).")
      ->check(CLI::ExistingFile);
  bench->add_option("--jobs,-j", jobs, "Runs at once (default: every core).")
      ->check(CLI::PositiveNumber);
  bench->add_option("--out", bench_directory,
                    "Results directory (default out/bench/<bench>, or "
                    "out/bench/<bench>/shard-k-of-N). Rerunning into "
                    "it resumes.");
  bench->add_option("--shard", shard,
                    "Run only shard k of N (k/N), or `slurm` for this Slurm array task's shard.");
  std::vector<std::string> merge_inputs;
  std::string merge_output;
  auto* merge =
      bench->add_subcommand("merge", "Merge the results directories of a bench's shards into one.");
  merge->add_option("directories", merge_inputs, "Results directories of shards of one bench.")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", merge_output,
                    "Directory for the merged results (default: merged/ beside the first).");
  bench->require_subcommand(0, 1);

  try {
    app.parse(argc, argv);
    if (*bench && !*merge && bench_path.empty())
      throw CLI::RequiredError("bench: the bench file (or `merge DIR...`)");
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kUsageError;
  }
  if (*run)
    return reporting_failures(
        [&] { return run_command(config_path, seed, output_directory, quiet); });
  if (*validate) return reporting_failures([&] { return validate_command(config_path); });
  if (*merge) return reporting_failures([&] { return merge_command(merge_inputs, merge_output); });
  if (*bench)
    return reporting_failures(
        [&] { return bench_command(bench_path, jobs, bench_directory, shard); });
  return reporting_failures([&] { return plugins_command(plugin_directories, describe); });
}
