// Plugin: what every plugin kind shares: its parameter schema and the nav2-style lifecycle.
//
// Lifecycle, in order, possibly repeated:
//   configure(params, context)  validate the combination of parameters, allocate; may throw
//                               ConfigurationError. Called once per run (per seed).
//   activate()                  start threads or sockets; the plugin is now in use.
//   deactivate()                stop them, keep state.
//   cleanup()                   free everything; configure() may be called again afterwards.
// New optional methods get default bodies, so existing plugins keep building (and the ABI version
// is bumped, see version.hpp). Threads: the contract is at the end of this file.
#pragma once

#include <cstdint>
#include <string>

#include "foresight/params.hpp"
#include "foresight/run_bounds.hpp"

namespace foresight {

class GroundTruth;

enum class PluginKind { predictor, planner, sensing, output };

inline const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::predictor:
      return "predictor";
    case PluginKind::planner:
      return "planner";
    case PluginKind::sensing:
      return "sensing";
    case PluginKind::output:
      return "output";
  }
  return "?";
}

enum class LogLevel { debug, info, warning, error };

/// Host-owned sink for a plugin's messages.
class Logger {
 public:
  virtual ~Logger() = default;
  virtual void log(LogLevel level, const std::string& message) = 0;
};

/// What the host tells a plugin when configuring it.
struct PluginContext {
  std::string instance_name;  ///< the name this instance has in the pipeline YAML
  std::uint64_t seed = 0;  ///< for anything random; derived from the run seed and the instance role
  const GroundTruth* world = nullptr;  ///< the simulated world's truth; nullptr outside simulation
  Logger* logger = nullptr;            ///< never nullptr when the host configures a plugin
  std::string base_directory;          ///< relative file paths in parameters are relative to this
  std::string output_directory;        ///< where this run's files go (outputs write here)
  RunBounds run;  ///< the run's duration, step and agents, and the limits on its work
};

class Plugin {
 public:
  Plugin() = default;
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;
  virtual ~Plugin() = default;

  virtual PluginKind kind() const = 0;
  /// The parameters this plugin accepts; the host validates the YAML against it.
  virtual ParamSchema parameters() const = 0;
  virtual void configure(const Params& params, const PluginContext& context) = 0;
  virtual void activate() {}
  virtual void deactivate() {}
  virtual void cleanup() {}
};

}  // namespace foresight

// Threads: the host calls one instance from one thread at a time, never two of its calls at once,
// and each call sees everything the instance's earlier calls did (the host orders them); one
// instance's calls may come from different threads over a run. Different instances are called at
// the same time: every agent has its own predictor and planner objects, and an agent's plan()
// runs on a planning thread while the host calls other agents' planners, the predictors, the
// sensing source and the outputs. One instance per agent is therefore the whole rule for state a
// plugin keeps in its instance: no lock is needed. State shared between instances (a static or
// global variable, a cache in the library, a third-party library that is not thread-safe) must
// be safe to use from several threads at once, and must not make a result depend on which
// instance used it first, or the run would depend on the number of threads (`foresight run
// --threads 1` and `--threads 4` on your pipeline show it: their logs must be identical). Threads
// a plugin starts itself (in activate()) are its own to synchronise.
