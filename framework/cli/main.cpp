// The `foresight` program: run, validate and inspect pipelines. docs/architecture.md lists the
// commands and exit codes; `foresight --help` prints them.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <boost/filesystem.hpp>
#include <cstdio>
#include <iostream>

#include "cli/run_report.hpp"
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
};

std::string default_output_directory(const std::string& config_path, std::uint64_t seed) {
  return (boost::filesystem::path("out") / boost::filesystem::path(config_path).stem() /
          fmt::format("seed-{}", seed)).string();
}

int run_command(const std::string& config_path, const std::optional<std::uint64_t>& seed, std::string output_directory,
                bool quiet) {
  const PipelineSpec spec = load_pipeline(config_path);
  PluginRegistry registry;
  registry.scan(plugin_search_path(spec.plugin_paths));
  RunOptions options;
  options.seed = seed;
  options.output_directory =
      output_directory.empty() ? default_output_directory(config_path, seed.value_or(spec.seed)) : output_directory;
  Pipeline pipeline = build_pipeline(spec, registry, options);
  const RunMetrics metrics = run_pipeline(pipeline);
  if (!quiet) std::cout << format_run_report(metrics, config_path);
  if (!quiet && !spec.outputs.empty()) std::cout << "  outputs written to " << options.output_directory << "\n";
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
  std::cout << config_path << ": valid (" << spec.agents.size() << " agent" << (spec.agents.size() == 1 ? "" : "s")
            << ", sensing " << spec.sensing.plugin << ", " << spec.outputs.size() << " output"
            << (spec.outputs.size() == 1 ? "" : "s") << ")\n";
  return kSuccess;
}

void print_plugin_list(const PluginRegistry& registry) {
  std::cout << fmt::format("{:<10} {:<14} {:<9} {}\n", "KIND", "NAME", "VERSION", "DESCRIPTION");
  for (const PluginInfo& info : registry.plugins())
    std::cout << fmt::format("{:<10} {:<14} {:<9} {}\n           from {}\n", to_string(info.kind), info.name,
                             info.version, info.description, info.library);
  for (const PluginInfo& info : registry.shadowed())
    std::cout << fmt::format("note: {} {} from {} is shadowed by an earlier directory\n", to_string(info.kind),
                             info.name, info.library);
  for (const LoadProblem& problem : registry.problems()) std::cout << "problem: " << problem.message << "\n";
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
  const ParamSchema schema = call_plugin(name, "parameters()", [&] { return plugin->parameters(); });
  std::cout << fmt::format("{} {} {} ({})\n  {}\n  library: {}\nparameters:\n", to_string(info->kind), info->name,
                           info->version, info->build_type, info->description, info->library);
  if (schema.specs().empty()) std::cout << "  (none)\n";
  for (const ParamSpec& spec : schema.specs())
    std::cout << fmt::format("  {:<26} {}\n  {:<26} {}: {}\n", spec.name, spec.allowed(), "",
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

  CLI::App app{"Foresight: UAV trajectory planning among moving obstacles, with predictor and planner plugins."};
  app.set_version_flag("--version", std::string("foresight ") + kVersion + " (plugin ABI " +
                                        std::to_string(kAbiVersion) + ")");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 internal error; 2 usage error; 3 configuration error (pipeline file, plugin\n"
      "parameters, unknown or unloadable plugin, a plugin refusing its configuration); 4 the run failed\n"
      "(a plugin failed while running). Plugins are searched in the pipeline's plugin_paths, then\n"
      "FORESIGHT_PLUGIN_PATH (colon-separated), then the install location.");

  std::string config_path;
  std::optional<std::uint64_t> seed;
  std::string output_directory;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "Run a pipeline once and print its metrics.");
  run->add_option("config", config_path, "The pipeline YAML file.")->required()->check(CLI::ExistingFile);
  run->add_option("--seed", seed, "Run seed (overrides the file's `seed`).");
  run->add_option("--out", output_directory, "Directory for the outputs (default out/<config>/seed-<N>).");
  run->add_flag("--quiet", quiet, "Do not print the report.");

  auto* validate = app.add_subcommand("validate", "Check a pipeline: YAML, plugins, parameters, configuration.");
  validate->add_option("config", config_path, "The pipeline YAML file.")->required()->check(CLI::ExistingFile);

  std::vector<std::string> plugin_directories;
  std::string describe;
  auto* plugins = app.add_subcommand("plugins", "List the plugins found, or describe one's parameters.");
  plugins->add_option("--describe", describe, "Print the parameter schema of plugin NAME.");
  plugins->add_option("--plugin-path", plugin_directories, "Search these directories first.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kUsageError;
  }
  if (*run) return reporting_failures([&] { return run_command(config_path, seed, output_directory, quiet); });
  if (*validate) return reporting_failures([&] { return validate_command(config_path); });
  return reporting_failures([&] { return plugins_command(plugin_directories, describe); });
}
