#include "loader/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "foresight/manifest.hpp"
#include "loader/boundary.hpp"
#include "loader/plugin_probe.hpp"

#ifndef FORESIGHT_PLUGIN_INSTALL_SUBDIR
#error "FORESIGHT_PLUGIN_INSTALL_SUBDIR must be defined by the build"
#endif

namespace foresight {

namespace fs = boost::filesystem;

/// One opened plugin library and its checked manifest. Plugin instances hold a shared_ptr to it,
/// so it is closed only after the last instance made from it is destroyed.
class LoadedLibrary {
 public:
  LoadedLibrary(boost::dll::shared_library library, const Manifest* manifest, std::string path)
      : library_(std::move(library)), manifest_(manifest), path_(std::move(path)) {}

  const Manifest& manifest() const { return *manifest_; }
  const std::string& path() const { return path_; }

 private:
  boost::dll::shared_library library_;
  const Manifest* manifest_;
  std::string path_;
};

namespace {

std::string describe_mismatch(const char* what, const std::string& plugin,
                              const std::string& host) {
  return std::string(what) + " differs: the plugin was built with " + plugin +
         ", this program with " + host;
}

/// Why the manifest's build does not match this program's, or empty when it matches.
std::string build_mismatch(const Manifest& manifest) {
  const SdkTypeSizes host_sizes = sdk_type_sizes();
  const auto* plugin_fields = reinterpret_cast<const std::uint32_t*>(&manifest.sizes);
  const auto* host_fields = reinterpret_cast<const std::uint32_t*>(&host_sizes);
  std::vector<std::string> differences;
  for (std::size_t i = 0; i < std::size(kSdkTypeNames); ++i)
    if (plugin_fields[i] != host_fields[i])
      differences.push_back("sizeof(" + std::string(kSdkTypeNames[i]) + ") is " +
                            std::to_string(plugin_fields[i]) + " in the plugin and " +
                            std::to_string(host_fields[i]) + " here");
  if (!differences.empty()) {
    std::string message =
        "SDK type sizes differ (the plugin was compiled against different SDK headers or "
        "settings): ";
    for (std::size_t i = 0; i < differences.size(); ++i)
      message += (i ? "; " : "") + differences[i];
    return message;
  }
  const BuildSignature host = build_signature();
  const BuildSignature& plugin = manifest.build;
  if (plugin.compiler == nullptr || std::strcmp(plugin.compiler, host.compiler) != 0)
    return describe_mismatch("the compiler", plugin.compiler ? plugin.compiler : "(none)",
                             host.compiler);
  if (plugin.cplusplus != host.cplusplus)
    return describe_mismatch("the C++ standard (__cplusplus)", std::to_string(plugin.cplusplus),
                             std::to_string(host.cplusplus));
  auto eigen = [](const BuildSignature& b) {
    return std::to_string(b.eigen_world) + "." + std::to_string(b.eigen_major) + "." +
           std::to_string(b.eigen_minor);
  };
  if (eigen(plugin) != eigen(host))
    return describe_mismatch("the Eigen version", eigen(plugin), eigen(host));
  if (plugin.eigen_max_static_align_bytes != host.eigen_max_static_align_bytes)
    return describe_mismatch("Eigen's static alignment (EIGEN_MAX_STATIC_ALIGN_BYTES)",
                             std::to_string(plugin.eigen_max_static_align_bytes),
                             std::to_string(host.eigen_max_static_align_bytes));
  if (plugin.glibcxx_debug != host.glibcxx_debug)
    return describe_mismatch("libstdc++ debug mode (_GLIBCXX_DEBUG)",
                             std::to_string(plugin.glibcxx_debug),
                             std::to_string(host.glibcxx_debug));
  return {};
}

bool is_plugin_name(const char* name) {
  if (name == nullptr || !std::islower(static_cast<unsigned char>(name[0]))) return false;
  for (const char* c = name; *c != '\0'; ++c)
    if (!std::islower(static_cast<unsigned char>(*c)) &&
        !std::isdigit(static_cast<unsigned char>(*c)) && *c != '_')
      return false;
  return true;
}

/// Why the manifest's entries are unusable, or empty.
std::string entries_problem(const Manifest& manifest) {
  if (manifest.entries == nullptr || manifest.entry_count == 0)
    return "the manifest lists no plugins";
  std::vector<std::string> names;
  for (std::uint32_t i = 0; i < manifest.entry_count; ++i) {
    const PluginEntry& entry = manifest.entries[i];
    const std::string where = "manifest entry " + std::to_string(i) + ": ";
    if (!is_plugin_name(entry.name))
      return where + "plugin name '" + std::string(entry.name ? entry.name : "") +
             "' is not lower_snake (a-z, 0-9, _; starting with a letter)";
    if (static_cast<unsigned>(entry.kind) > static_cast<unsigned>(PluginKind::output))
      return where + "unknown plugin kind " + std::to_string(static_cast<unsigned>(entry.kind));
    if (entry.create == nullptr) return where + "no factory";
    if (entry.version == nullptr || entry.description == nullptr)
      return where + "no version or description";
    if (std::find(names.begin(), names.end(), entry.name) != names.end())
      return "the manifest lists plugin '" + std::string(entry.name) + "' twice";
    names.emplace_back(entry.name);
  }
  return {};
}

std::shared_ptr<LoadedLibrary> open_library(const std::string& path) {
  boost::system::error_code error;
  if (!fs::exists(path, error)) throw LoadError("plugin library " + path + ": no such file");
  if (fs::is_directory(path, error))
    throw LoadError("plugin library " + path +
                    ": is a directory; name the library file in it (lib<name>.so), or list the "
                    "directory in plugin_paths");
  if (!fs::is_regular_file(path, error))
    throw LoadError("plugin library " + path + ": not a regular file");
  dlerror();
  boost::dll::shared_library library(
      fs::path(path), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, error);
  if (error) {
    const char* reason = dlerror();
    throw LoadError("plugin library " + path +
                    ": cannot be loaded: " + (reason ? reason : error.message()));
  }
  if (!library.has(kManifestSymbol))
    throw LoadError("plugin library " + path + ": not a Foresight plugin (it exports no '" +
                    std::string(kManifestSymbol) +
                    "' symbol; declare its plugins with FORESIGHT_PLUGIN_LIBRARY)");
  const Manifest* manifest = nullptr;
  try {
    manifest = library.get<ManifestFunction>(kManifestSymbol)();
  } catch (const std::exception& e) {
    throw LoadError("plugin library " + path + ": its manifest function failed: " + e.what());
  }
  if (manifest == nullptr)
    throw LoadError("plugin library " + path + ": its manifest function returned null");
  if (manifest->abi_version != kAbiVersion)
    throw LoadError("plugin library " + path + ": built for plugin ABI version " +
                    std::to_string(manifest->abi_version) + ", this program uses ABI version " +
                    std::to_string(kAbiVersion) + "; rebuild the plugin against this SDK");
  if (manifest->manifest_size != sizeof(Manifest))
    throw LoadError("plugin library " + path + ": manifest size " +
                    std::to_string(manifest->manifest_size) + " differs from this program's " +
                    std::to_string(sizeof(Manifest)) + "; rebuild the plugin against this SDK");
  if (const std::string mismatch = build_mismatch(*manifest); !mismatch.empty())
    throw LoadError("plugin library " + path + ": " + mismatch +
                    "; rebuild the plugin against this SDK");
  if (const std::string problem = entries_problem(*manifest); !problem.empty())
    throw LoadError("plugin library " + path + ": " + problem);
  return std::make_shared<LoadedLibrary>(std::move(library), manifest, path);
}

std::vector<std::string> libraries_in(const std::string& directory) {
  std::vector<std::string> paths;
  boost::system::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error))
    if (it->path().extension() == ".so" && fs::is_regular_file(it->path()))
      paths.push_back(it->path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::string canonical_or_self(const std::string& path) {
  boost::system::error_code error;
  const fs::path canonical = fs::canonical(path, error);
  return error ? path : canonical.string();
}

/// `directory` without "." and ".." steps or a trailing separator, as "searched:" lists it.
std::string spelled_plainly(const std::string& directory) {
  std::filesystem::path normal = std::filesystem::path(directory).lexically_normal();
  if (!normal.has_filename() && normal.has_parent_path() && normal != normal.root_path())
    normal = normal.parent_path();
  return normal.string();
}

/// Whether two spellings name one directory (the same path, or one reached through a link).
bool same_directory(const std::string& a, const std::string& b) {
  if (spelled_plainly(a) == spelled_plainly(b)) return true;
  std::error_code error_a;
  std::error_code error_b;
  const auto canonical_a = std::filesystem::canonical(a, error_a);
  const auto canonical_b = std::filesystem::canonical(b, error_b);
  return !error_a && !error_b && canonical_a == canonical_b;
}

}  // namespace

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::scan(const std::vector<std::string>& directories) {
  std::vector<std::string> unique;
  for (const std::string& directory : directories)
    if (std::none_of(searched_.begin(), searched_.end(),
                     [&](const std::string& known) { return same_directory(known, directory); })) {
      searched_.push_back(spelled_plainly(directory));
      unique.push_back(searched_.back());
    }
  std::vector<std::vector<std::string>> libraries;
  std::vector<std::string> to_probe;
  for (const std::string& directory : unique) {
    libraries.emplace_back();
    for (const std::string& path : libraries_in(directory)) {
      if (is_loaded(path)) continue;
      libraries.back().push_back(canonical_or_self(path));
      to_probe.push_back(libraries.back().back());
    }
  }
  // A child process opens each library first, one step ahead of this one: a library that kills
  // its process when opened is a problem here, not the end of this program (plugin_probe.hpp).
  std::vector<std::size_t> directory_of;
  for (std::size_t d = 0; d < libraries.size(); ++d)
    directory_of.insert(directory_of.end(), libraries[d].size(), d);
  std::vector<std::vector<std::string>> names_in_directory(libraries.size());
  probe_libraries(to_probe, [&](std::size_t index, const std::string& verdict) {
    const std::string& path = to_probe[index];
    if (!verdict.empty()) {
      problems_.push_back({path, "plugin library " + path + ": " + verdict + "; it is skipped"});
      return;
    }
    try {
      add_library(open_library(path), false, &names_in_directory[directory_of[index]]);
    } catch (const LoadError& error) {
      problems_.push_back({path, error.what()});
    }
  });
}

std::vector<PluginInfo> PluginRegistry::load_library(const std::string& path) {
  const std::string canonical = canonical_or_self(path);
  std::shared_ptr<LoadedLibrary> library = loaded(canonical);
  if (!library) {
    boost::system::error_code error;
    std::string verdict;
    if (fs::is_regular_file(canonical, error))
      probe_libraries({canonical}, [&verdict](std::size_t, const std::string& v) { verdict = v; });
    if (!verdict.empty()) throw LoadError("plugin library " + path + ": " + verdict);
    library = open_library(canonical);
  }
  add_library(library, true, nullptr);
  std::vector<PluginInfo> offered;
  const Manifest& manifest = library->manifest();
  for (std::uint32_t i = 0; i < manifest.entry_count; ++i) offered.push_back(info_of(*library, i));
  return offered;
}

std::shared_ptr<LoadedLibrary> PluginRegistry::loaded(const std::string& canonical) const {
  for (const std::shared_ptr<LoadedLibrary>& library : libraries_)
    if (library->path() == canonical) return library;
  return nullptr;
}

bool PluginRegistry::is_loaded(const std::string& path) const {
  return loaded(canonical_or_self(path)) != nullptr;
}

void PluginRegistry::add_library(const std::shared_ptr<LoadedLibrary>& library,
                                 bool shadow_existing,
                                 std::vector<std::string>* names_in_directory) {
  if (!loaded(library->path())) libraries_.push_back(library);
  const Manifest& manifest = library->manifest();
  for (std::uint32_t i = 0; i < manifest.entry_count; ++i) {
    const PluginInfo info = info_of(*library, i);
    auto existing = std::find_if(entries_.begin(), entries_.end(),
                                 [&](const Entry& e) { return e.info.name == info.name; });
    if (existing != entries_.end() && existing->library == library) continue;
    const bool same_directory = names_in_directory != nullptr &&
                                std::find(names_in_directory->begin(), names_in_directory->end(),
                                          info.name) != names_in_directory->end();
    if (existing != entries_.end() && same_directory) {
      existing->conflict =
          "plugin '" + info.name +
          "' is offered by two libraries in one directory: " + existing->info.library + " and " +
          info.library + "; remove one of them";
      problems_.push_back({info.library, existing->conflict});
      continue;
    }
    if (existing != entries_.end() && !shadow_existing) {
      shadowed_.push_back(info);
      continue;
    }
    if (existing != entries_.end()) {
      shadowed_.push_back(existing->info);
      entries_.erase(existing);
    }
    if (names_in_directory != nullptr) names_in_directory->push_back(info.name);
    entries_.push_back({info, library, i, {}});
  }
  plugins_.clear();
  for (const Entry& entry : entries_) plugins_.push_back(entry.info);
  std::sort(plugins_.begin(), plugins_.end(), [](const PluginInfo& a, const PluginInfo& b) {
    return std::make_pair(a.kind, a.name) < std::make_pair(b.kind, b.name);
  });
}

PluginInfo PluginRegistry::info_of(const LoadedLibrary& library, std::uint32_t index) {
  const Manifest& manifest = library.manifest();
  const PluginEntry& plugin = manifest.entries[index];
  return {plugin.kind,    plugin.name,
          plugin.version, plugin.description,
          library.path(), manifest.build.build_type ? manifest.build.build_type : ""};
}

const PluginInfo* PluginRegistry::find(const std::string& name) const {
  for (const PluginInfo& info : plugins_)
    if (info.name == name) return &info;
  return nullptr;
}

std::string PluginRegistry::unknown_plugin_message(PluginKind kind, const std::string& name) const {
  std::vector<std::string> same_kind;
  for (const PluginInfo& info : plugins_)
    if (info.kind == kind) same_kind.push_back(info.name);
  std::ostringstream message;
  message << "no " << to_string(kind) << " plugin named '" << name << "'"
          << did_you_mean(name, same_kind) << "; available " << to_string(kind) << " plugins: ";
  if (same_kind.empty()) message << "none";
  for (std::size_t i = 0; i < same_kind.size(); ++i) message << (i ? ", " : "") << same_kind[i];
  message << "; searched:";
  if (searched_.empty()) message << " nothing";
  for (const std::string& directory : searched_) message << ' ' << directory;
  for (const LoadProblem& problem : problems_) message << "\n  note: " << problem.message;
  return message.str();
}

std::shared_ptr<Plugin> PluginRegistry::create(PluginKind kind, const std::string& name) const {
  const auto entry = std::find_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) { return e.info.name == name; });
  if (entry == entries_.end()) throw UnknownPluginError(unknown_plugin_message(kind, name));
  if (!entry->conflict.empty()) throw UnknownPluginError(entry->conflict);
  if (entry->info.kind != kind)
    throw UnknownPluginError("plugin '" + name + "' is a " + to_string(entry->info.kind) +
                             " plugin, not a " + to_string(kind) + " plugin");
  const std::shared_ptr<LoadedLibrary> library = entry->library;
  const PluginEntry& factory = library->manifest().entries[entry->index];
  const std::string who = std::string(to_string(kind)) + " plugin '" + name + "'";
  Plugin* made = call_plugin(who, "its factory", [&] { return factory.create(); });
  if (made == nullptr) throw PluginError(who + ": its factory returned null");
  // The deleter owns a reference to the library: the plugin's destructor runs while its code is
  // still mapped, and the library closes after the last instance is gone.
  std::shared_ptr<Plugin> instance(made, [library](Plugin* plugin) { delete plugin; });
  if (instance->kind() != kind)
    throw PluginError(who + ": its factory made a " + to_string(instance->kind()) + " plugin");
  return instance;
}

std::vector<std::string> plugin_search_path(const std::vector<std::string>& pipeline_paths) {
  std::vector<std::string> path = pipeline_paths;
  if (const char* environment = std::getenv("FORESIGHT_PLUGIN_PATH")) {
    std::stringstream entries(environment);
    for (std::string entry; std::getline(entries, entry, ':');)
      if (!entry.empty()) path.push_back(entry);
  }
  boost::system::error_code error;
  const fs::path program = boost::dll::program_location(error);
  if (!error)
    path.push_back((program.parent_path().parent_path() / FORESIGHT_PLUGIN_INSTALL_SUBDIR)
                       .lexically_normal()
                       .string());
  return path;
}

}  // namespace foresight
