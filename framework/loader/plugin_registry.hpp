// PluginRegistry: finds plugin libraries, checks their manifests, and makes plugin instances.
//
// Loading follows the rules of docs/architecture.md ("Loading plugins"):
//   - libraries are opened with every symbol resolved now (RTLD_NOW | RTLD_LOCAL), so a missing
//     symbol is a load error, not a crash on first call;
//   - the manifest is read and checked (ABI version, SDK type sizes, compiler, C++ standard, Eigen
//     version and alignment, libstdc++ debug mode) before any factory runs;
//   - every instance holds its library: the shared_ptr's deleter owns a reference, so the code of
//     the plugin's destructor is still mapped when it runs;
//   - exceptions thrown by plugin code are caught at the boundary and rethrown as framework types
//     (see boundary.hpp), with the message copied while the library is loaded.
// Directories are searched in order; a plugin name found in an earlier directory shadows the same
// name later. Two libraries in one directory offering one name is an error for that name.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/plugin.hpp"

namespace foresight {

/// A library could not be used: it names the library and what is wrong with it.
class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A plugin name the registry cannot serve (unknown, wrong kind, or ambiguous).
class UnknownPluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PluginInfo {
  PluginKind kind = PluginKind::predictor;
  std::string name;
  std::string version;
  std::string description;
  std::string library;  ///< path of the library that provides it
  std::string build_type;
};

struct LoadProblem {
  std::string library;
  std::string message;
};

class LoadedLibrary;

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads every *.so in each directory, in order (a directory listed twice is searched once). A
  /// library that fails, or whose opening kills the probe's child process (plugin_probe.hpp), is
  /// recorded in problems() and does not stop the scan; a directory that does not exist is
  /// skipped.
  void scan(const std::vector<std::string>& directories);

  /// Loads one library explicitly (or takes it again if loaded) and returns the plugins it
  /// offers; throws LoadError. Its plugins shadow all others of the same names.
  std::vector<PluginInfo> load_library(const std::string& path);

  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<LoadProblem>& problems() const { return problems_; }
  /// Plugins not used because an earlier directory (or an explicit library) offers the same name.
  const std::vector<PluginInfo>& shadowed() const { return shadowed_; }
  const std::vector<std::string>& searched() const { return searched_; }
  const PluginInfo* find(const std::string& name) const;

  /// A new instance of plugin `name`, which must be of `kind`. Throws UnknownPluginError (with the
  /// closest known name and any load problems) or PluginError (the factory threw).
  std::shared_ptr<Plugin> create(PluginKind kind, const std::string& name) const;

  /// create() for one of the SDK interfaces (Predictor, Planner, Sensing, Output).
  template <typename Interface>
  std::shared_ptr<Interface> create_as(const std::string& name) const {
    return std::static_pointer_cast<Interface>(create(Interface::kKind, name));
  }

 private:
  void add_library(const std::shared_ptr<LoadedLibrary>& library, bool shadow_existing,
                   std::vector<std::string>* names_in_directory);
  std::shared_ptr<LoadedLibrary> loaded(const std::string& canonical) const;
  bool is_loaded(const std::string& path) const;
  static PluginInfo info_of(const LoadedLibrary& library, std::uint32_t index);
  std::string unknown_plugin_message(PluginKind kind, const std::string& name) const;

  struct Entry {
    PluginInfo info;
    std::shared_ptr<LoadedLibrary> library;
    std::size_t index = 0;  // in the library's manifest
    std::string conflict;   // non-empty: another library in the same directory offers this name
  };
  std::vector<Entry> entries_;
  std::vector<PluginInfo> plugins_;
  std::vector<LoadProblem> problems_;
  std::vector<PluginInfo> shadowed_;
  std::vector<std::shared_ptr<LoadedLibrary>> libraries_;  // every library opened, in order
  std::vector<std::string> searched_;
};

/// The plugin search path: the pipeline's plugin_paths, then FORESIGHT_PLUGIN_PATH (colon
/// separated), then the install location (bin/../lib/foresight/plugins relative to the program).
std::vector<std::string> plugin_search_path(const std::vector<std::string>& pipeline_paths);

}  // namespace foresight
