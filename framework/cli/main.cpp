// The `foresight` program: run, validate and inspect pipelines. docs/architecture.md lists the
// commands and exit codes; `foresight --help` prints them.
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <boost/filesystem.hpp>
#include <cctype>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
#include "loader/crash_guard.hpp"
#include "loader/plugin_registry.hpp"
#include "runtime/output_folder.hpp"
#include "runtime/pipeline.hpp"
#include "runtime/plan_workers.hpp"
#include "runtime/run_loop.hpp"
#include "view/view_command.hpp"
#include "view/view_error.hpp"

namespace foresight {
namespace {

/// Exit codes, documented in docs/architecture.md and README.md (the same words as here).
constexpr const char* kExitCodes =
    "Exit codes: 0 success (also a run whose agents collide or miss their goals, or whose\n"
    "planner never commits: the report and a warning say so; a bench some of whose runs crashed);\n"
    "1 internal error; 2 usage error (the command line); 3 configuration error (the pipeline or\n"
    "bench file, plugin parameters, an unknown or unloadable plugin, a plugin refusing its\n"
    "configuration, an output folder that cannot be made, a results folder that holds another\n"
    "bench or another shard, shards missing from a merge, a run directory, run log or bench\n"
    "folder `view` cannot use); 4 the run failed (a plugin failed or\n"
    "crashed while running, or the simulated world failed: the run's outputs up to then are kept\n"
    "and say so); 130 stopped by Ctrl-C or SIGTERM (a run keeps its outputs up to then, a bench\n"
    "its finished runs). Plugins are searched in the pipeline's plugin_paths, then\n"
    "FORESIGHT_PLUGIN_PATH (colon-separated), then the install location.";

enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,
  kUsageError = 2,
  kConfigurationError = 3,
  kRunFailed = 4,
  kInterrupted = 130,
};

std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};

extern "C" void request_stop(int signal) {
  g_stop_signal.store(signal);
  g_stop_requested.store(true);
}

/// Ctrl-C (and SIGTERM, as a batch scheduler sends) stops a run or a bench cleanly instead of
/// killing it: a run keeps its log up to then, a bench its finished runs. A second one kills at
/// once (SA_RESETHAND).
void stop_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string default_output_directory(const std::string& config_path, std::uint64_t seed) {
  return (boost::filesystem::path("out") / boost::filesystem::path(config_path).stem() /
          fmt::format("seed-{}", seed))
      .string();
}

/// Ends the program after a plugin crashed, once its report is out and its outputs saved: the
/// crash skipped destructors, so neither static destructors (the plugins' own among them) nor
/// exit handlers may run in this state (crash_guard.hpp).
[[noreturn]] void exit_after_crash(int code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  ::_exit(code);
}

/// Whether the exception in flight is a plugin's crash.
bool is_crash() {
  try {
    throw;
  } catch (const PluginCrash&) {
    return true;
  } catch (...) {
    return false;
  }
}

/// The exit code and the message for the exception in flight, once a run has started.
int report_run_failure() {
  try {
    throw;
  } catch (const RunInterrupted& error) {
    std::cerr << "foresight: the run was " << error.what() << "\n";
    return kInterrupted;
  } catch (const PluginCrash& error) {
    std::cerr << "foresight: the run failed: " << error.what() << "\n";
    return kRunFailed;
  } catch (const PluginError& error) {
    std::cerr << "foresight: the run failed: " << error.what() << "\n";
    return kRunFailed;
  } catch (const RunError& error) {
    std::cerr << "foresight: the run failed: " << error.what() << "\n";
    return kRunFailed;
  } catch (const std::exception& error) {
    std::cerr << "foresight: internal error: " << error.what() << "\n";
    return kInternalError;
  }
}

/// A warning for every agent none of whose replans was committed: its planner never gave a plan
/// the host accepts, which the metrics alone (FAILURE, a count) do not say.
void warn_about_planners(const PipelineSpec& spec, const std::vector<ReplanTally>& tallies) {
  for (std::size_t i = 0; i < tallies.size() && i < spec.agents.size(); ++i) {
    const ReplanTally& tally = tallies[i];
    if (tally.replans == 0 || tally.not_committed < tally.replans) continue;
    std::cerr << fmt::format(
        "warning: none of the {} replans of {} was committed (planner '{}'): {}{}\n", tally.replans,
        spec.agents[i].name, spec.agents[i].planner,
        tally.reasons.empty() ? "" : tally.reasons.front().example,
        tally.reasons.size() > 1 || tally.other > 0 ? " (and other reasons)" : "");
  }
}

/// Every core of the machine, as planning threads (at most PlanWorkers::kMaxThreads).
int machine_threads() {
  return static_cast<int>(std::min<unsigned>(std::max(1U, std::thread::hardware_concurrency()),
                                             PlanWorkers::kMaxThreads));
}

int run_command(const std::string& config_path, const std::optional<std::uint64_t>& seed,
                std::string output_directory, bool quiet, int threads) {
  const PipelineSpec spec = load_pipeline(config_path);
  PluginRegistry registry;
  registry.scan(plugin_search_path(spec.plugin_paths));
  RunOptions options;
  options.seed = seed;
  const std::string folder_path =
      output_directory.empty() ? default_output_directory(config_path, seed.value_or(spec.seed))
                               : output_directory;
  std::optional<OutputFolder> folder;
  if (!spec.outputs.empty()) folder.emplace(folder_path);
  options.output_directory = folder ? folder->staging() : folder_path;
  Pipeline pipeline = build_pipeline(spec, registry, options);
  std::vector<ReplanTally> tallies;
  RunControls controls;
  controls.stop_signal = &g_stop_signal;
  controls.tallies = &tallies;
  controls.threads = threads > 0 ? threads : machine_threads();
  stop_on_interrupt();
  RunMetrics metrics;
  try {
    metrics = run_pipeline(pipeline, controls);
  } catch (...) {
    const bool crashed = is_crash();
    const int code = report_run_failure();
    if (folder) {
      try {
        folder->publish();
        std::cerr << "  the run's outputs up to then are in " << folder_path << "\n";
      } catch (const OutputFolderError& error) {
        std::cerr << "  and its outputs could not be kept: " << error.what() << "\n";
      }
    }
    if (!quiet) std::cerr << format_replan_problems(spec, tallies);
    if (crashed) exit_after_crash(code);
    return code;
  }
  if (folder) folder->publish();
  if (!quiet)
    std::cout << format_run_report(metrics, config_path) << format_replan_problems(spec, tallies);
  if (!quiet && folder) std::cout << "  outputs written to " << folder_path << "\n";
  warn_about_planners(spec, tallies);
  return kSuccess;
}

int validate_command(const std::string& config_path) {
  const PipelineSpec spec = load_pipeline(config_path);
  PluginRegistry registry;
  registry.scan(plugin_search_path(spec.plugin_paths));
  // Configuring the outputs must not create the run's folder: they get a scratch one.
  OutputFolder scratch = OutputFolder::scratch();
  RunOptions options;
  options.output_directory = scratch.staging();
  Pipeline pipeline = build_pipeline(spec, registry, options);
  pipeline.cleanup();
  if (!spec.outputs.empty()) {
    const std::string folder = default_output_directory(config_path, spec.seed);
    if (const std::string problem = output_folder_problem(folder); !problem.empty())
      throw OutputFolderError("the run's output folder: " + problem);
  }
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

/// A Slurm array variable as a whole number; throws std::invalid_argument naming it.
std::optional<long long> slurm_number(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) return std::nullopt;
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used == std::strlen(text) && value >= 0) return value;
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument(fmt::format(
      "--shard slurm: {} is \"{}\", not a task index (a whole number >= 0)", name, text));
}

/// The shard of this Slurm array task: its position in the array (the array must be one range,
/// with or without a step: --array=1-8, 0-15, 1-7:2), of as many shards as the array has tasks.
Shard slurm_shard() {
  const auto id = slurm_number("SLURM_ARRAY_TASK_ID");
  const auto first = slurm_number("SLURM_ARRAY_TASK_MIN");
  const auto last = slurm_number("SLURM_ARRAY_TASK_MAX");
  const auto count = slurm_number("SLURM_ARRAY_TASK_COUNT");
  const long long step = slurm_number("SLURM_ARRAY_TASK_STEP").value_or(1);
  if (!id || !first || !last || !count)
    throw std::invalid_argument(
        "--shard slurm needs SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_MAX and "
        "SLURM_ARRAY_TASK_COUNT (run it inside a Slurm job array, sbatch --array=1-N)");
  const std::string array =
      fmt::format("(SLURM_ARRAY_TASK_MIN {}, _MAX {}, _STEP {}, _COUNT {}, this task {})", *first,
                  *last, step, *count, *id);
  if (*count == 1 && *id > 1)
    throw std::invalid_argument(fmt::format(
        "--shard slurm: this Slurm array is the one task {} {}, which would be shard 1/1, the "
        "whole bench. To rerun one task of an N-task array, give its shard: --shard {}/N",
        *id, array, *id));
  if (step < 1 || *last < *first || (*last - *first) % step != 0 ||
      (*last - *first) / step + 1 != *count || *id < *first || (*id - *first) % step != 0)
    throw std::invalid_argument(fmt::format(
        "--shard slurm: this Slurm array is not one range of task ids {}; submit --array=A-B or "
        "A-B:S, or give each task its shard with --shard k/N",
        array));
  return Shard{static_cast<std::uint64_t>((*id - *first) / step + 1),
               static_cast<std::uint64_t>(*count)};
}

/// --shard: "k/N", or "slurm" for the task of a Slurm job array.
Shard shard_from_option(const std::string& text) {
  return text == "slurm" ? slurm_shard() : parse_shard(text);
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
    if (pair.scope == "all" && pair.paired_seeds == 0)
      std::cout << fmt::format("{} vs {}: no seed has runs of both yet\n", pair.a, pair.b);
    else if (pair.scope == "all")
      std::cout << fmt::format(
          "{} vs {}: {:+.1f} points of success on {} paired seeds (McNemar p = {:.3g}), navigation "
          "time {:+.1f}%\n",
          pair.a, pair.b, 100.0 * pair.difference, pair.paired_seeds, pair.p_value,
          100.0 * pair.navigation_change);
}

int bench_command(const std::string& bench_path, int jobs, int threads, std::string directory,
                  const std::string& shard_text, bool keep_logs, double log_budget_mb) {
  Shard shard;
  try {
    if (!shard_text.empty()) shard = shard_from_option(shard_text);
  } catch (const std::invalid_argument& error) {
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
  // The cores are shared out: `jobs` runs at once, each with its share of the threads.
  options.threads = threads > 0 ? threads : std::max(1, machine_threads() / options.jobs);
  options.shard = shard;
  options.progress = &std::cerr;
  options.interactive = isatty(STDERR_FILENO) != 0;
  options.stop = &g_stop_requested;
  options.keep_logs = keep_logs;
  options.log_budget = static_cast<std::uint64_t>(log_budget_mb * 1e6);
  stop_on_interrupt();
  std::cerr << fmt::format(
      "bench {}: {} runs ({} algorithms x {} motions x {} speeds x {} noise{} x {} seeds){}, {} at "
      "once with {} planning thread{} each, into {}\n",
      bench_path, plan.runs(shard).size(), plan.axes().algorithms.size(),
      plan.axes().motions.size(), plan.axes().speeds.size(), plan.axes().noises.size(),
      plan.axes().sweep_keys.empty()
          ? std::string()
          : fmt::format(" x {} sweep points", plan.axes().sweep_points.size()),
      plan.axes().seed_count,
      shard.count > 1 ? fmt::format(" in shard {}/{}", shard.number, shard.count) : "",
      options.jobs, options.threads, options.threads == 1 ? "" : "s", options.directory);
  const BenchRunSummary summary = run_bench(plan, registry, options);
  for (const std::string& warning : summary.warnings) std::cerr << "warning: " << warning << "\n";
  if (summary.already_done > 0)
    std::cerr << fmt::format("bench: {} runs were already in {} and were not run again\n",
                             summary.already_done, options.directory);
  print_bench_totals(BenchDirectory::existing(options.directory));
  if (keep_logs)
    std::cout << fmt::format(
        "run logs in {}/logs: {:.1f} MB (budget {:.0f} MB); `foresight view` "
        "shows a run or an A/B pair\n",
        options.directory, static_cast<double>(summary.kept_log_bytes) / 1e6, log_budget_mb);
  std::cout << "tables in " << options.directory
            << ": runs.csv, summary.md, summary.csv, pairs.csv, timing.csv\n";
  return summary.interrupted ? kInterrupted : kSuccess;
}

/// --seed as the file's `seed` takes it: a whole number in [0, 2^63 - 1], nothing else.
CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.size() <= 19 && std::all_of(text.begin(), text.end(), [](char c) {
              return std::isdigit(static_cast<unsigned char>(c)) != 0;
            });
        if (digits && std::stoull(text) <= static_cast<unsigned long long>(INT64_MAX)) return {};
        return "takes a whole number in [0, 2^63 - 1], as the pipeline file's `seed` does; got \"" +
               text + "\"";
      },
      "SEED", "seed");
}

/// --jobs: how many runs at once.
CLI::Validator jobs_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int jobs = 0;
        if (CLI::detail::lexical_cast(text, jobs) && jobs >= 1 && jobs <= 1024) return {};
        return "takes the number of runs at once, 1 to 1024; got \"" + text + "\"";
      },
      "N", "jobs");
}

/// --threads: planning threads per run.
CLI::Validator threads_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int threads = 0;
        if (CLI::detail::lexical_cast(text, threads) && threads >= 1 &&
            threads <= PlanWorkers::kMaxThreads)
          return {};
        return fmt::format(
            "takes the number of threads that compute plans in a run, 1 to {}; got \"{}\"",
            PlanWorkers::kMaxThreads, text);
      },
      "N", "threads");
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
  } catch (const OutputFolderError& error) {
    std::cerr << "foresight: " << error.what() << "\n";
    return kConfigurationError;
  } catch (const PluginCrash& error) {
    std::cerr << "foresight: " << error.what() << "\n";
    exit_after_crash(kRunFailed);
  } catch (const ViewError& error) {
    std::cerr << "foresight view: " << error.what() << "\n";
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
  install_crash_guard();
  spdlog::set_default_logger(spdlog::stderr_color_mt("foresight"));
  spdlog::set_pattern("[%l] %v");

  CLI::App app{
      "Foresight: UAV trajectory planning among moving obstacles, with predictor and planner "
      "plugins."};
  app.set_version_flag("--version", std::string("foresight ") + kVersion + " (plugin ABI " +
                                        std::to_string(kAbiVersion) + ")");
  app.require_subcommand(1);
  app.footer(kExitCodes);

  std::string config_path;
  std::string seed_text;
  std::string output_directory;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "Run a pipeline once and print its metrics.");
  run->add_option("config", config_path, "The pipeline YAML file.")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--seed", seed_text, "Run seed (overrides the file's `seed`): 0 to 2^63 - 1.")
      ->check(seed_validator());
  run->add_option("--out", output_directory,
                  "Directory for the outputs (default out/<config>/seed-<N>).");
  run->add_flag("--quiet", quiet, "Do not print the report.");
  int threads = 0;
  run->add_option("--threads", threads,
                  "Threads that compute plans, 1 to 256 (default: every core); the results are the "
                  "same for any number.")
      ->check(threads_validator());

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
  bench->add_option("--jobs,-j", jobs, "Runs at once, 1 to 1024 (default: every core).")
      ->check(jobs_validator());
  bench
      ->add_option("--threads", threads,
                   "Planning threads of each run, 1 to 256 (default: the cores shared out among "
                   "the jobs); the results are the same for any number.")
      ->check(threads_validator());
  bench->add_option("--out", bench_directory,
                    "Results directory (default out/bench/<bench>, or "
                    "out/bench/<bench>/shard-k-of-N). Rerunning into "
                    "it resumes.");
  bench->add_option("--shard", shard,
                    "Run only shard k of N (k/N), or `slurm` for this Slurm array task's shard.");
  bool keep_logs = false;
  double log_budget_mb = static_cast<double>(kDefaultLogBudgetBytes) / 1e6;
  bench->add_flag("--keep-logs", keep_logs,
                  "Keep each run's log (what `foresight view` replays) under logs/, within "
                  "--log-budget.");
  bench
      ->add_option("--log-budget", log_budget_mb,
                   "MB the kept logs may take (default 2000); later runs keep none.")
      ->check(CLI::PositiveNumber);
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

  ViewOptions view_options;
  CLI::App* view = add_view_subcommand(app, view_options);

  try {
    app.parse(argc, argv);
    if (*bench && !*merge && bench_path.empty())
      throw CLI::RequiredError("bench: the bench file (or `merge DIR...`)");
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kUsageError;
  }
  if (*run) {
    const std::optional<std::uint64_t> seed =
        seed_text.empty() ? std::nullopt : std::optional<std::uint64_t>(std::stoull(seed_text));
    return reporting_failures(
        [&] { return run_command(config_path, seed, output_directory, quiet, threads); });
  }
  if (*view) return reporting_failures([&] { return view_command(view_options, std::cout); });
  if (*validate) return reporting_failures([&] { return validate_command(config_path); });
  if (*merge) return reporting_failures([&] { return merge_command(merge_inputs, merge_output); });
  if (*bench)
    return reporting_failures([&] {
      return bench_command(bench_path, jobs, threads, bench_directory, shard, keep_logs,
                           log_budget_mb);
    });
  return reporting_failures([&] { return plugins_command(plugin_directories, describe); });
}
