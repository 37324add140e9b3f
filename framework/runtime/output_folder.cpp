#include "runtime/output_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace foresight {
namespace {

namespace fs = std::filesystem;

constexpr const char* kListing = ".foresight-run";
constexpr const char* kStagingPrefix = ".staging-";

std::string staging_name(long pid) { return kStagingPrefix + std::to_string(pid); }

/// An entry of a listing that publish() may remove: a plain name, never the folder's own files.
bool is_removable_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name != kListing &&
         name.find('/') == std::string::npos && name.rfind(kStagingPrefix, 0) != 0;
}

std::vector<std::string> previous_listing(const fs::path& folder) {
  std::vector<std::string> names;
  std::ifstream listing(folder / kListing);
  for (std::string name; std::getline(listing, name);)
    if (is_removable_name(name)) names.push_back(name);
  return names;
}

void remove_entry(const fs::path& entry) {
  std::error_code error;
  fs::remove_all(entry, error);
  if (error)
    throw OutputFolderError("cannot remove " + entry.string() +
                            " (a file of the previous run): " + error.message());
}

/// Staging folders of processes that are gone (a run killed with SIGKILL left them).
void remove_abandoned_staging(const fs::path& folder) {
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0) continue;
    char* rest = nullptr;
    const long pid = std::strtol(name.c_str() + std::string(kStagingPrefix).size(), &rest, 10);
    if (pid <= 0 || rest == nullptr || *rest != '\0' || pid == static_cast<long>(::getpid()))
      continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

void write_listing(const fs::path& folder, std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  const fs::path partial = folder / (std::string(kListing) + ".partial");
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    for (const std::string& name : names) out << name << '\n';
    if (!out.flush()) throw OutputFolderError("cannot write " + partial.string());
  }
  std::error_code error;
  fs::rename(partial, folder / kListing, error);
  if (error)
    throw OutputFolderError("cannot write " + (folder / kListing).string() + ": " +
                            error.message());
}

}  // namespace

OutputFolder::OutputFolder(std::string path, std::string staging, bool scratch)
    : path_(std::move(path)), staging_(std::move(staging)), scratch_(scratch) {}

OutputFolder::OutputFolder(std::string path)
    : path_(path.empty() ? std::string(".") : std::move(path)) {
  staging_ = (fs::path(path_) / staging_name(static_cast<long>(::getpid()))).string();
  std::error_code error;
  created_ = !fs::exists(path_, error);
  fs::create_directories(path_, error);
  if (error || !fs::is_directory(path_))
    throw OutputFolderError("cannot create the output folder " + path_ +
                            (error ? ": " + error.message() : ": a file of that name exists"));
  fs::remove_all(staging_, error);  // an earlier run of this process that did not publish
  fs::create_directory(staging_, error);
  if (error)
    throw OutputFolderError("cannot create the staging folder " + staging_ + ": " +
                            error.message());
}

OutputFolder OutputFolder::scratch() {
  std::error_code error;
  const fs::path temporary = fs::temp_directory_path(error);
  std::string pattern =
      ((error ? fs::path("/tmp") : temporary) / "foresight-scratch-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw OutputFolderError("cannot create a scratch folder " + pattern + ": " +
                            std::error_code(errno, std::generic_category()).message());
  return OutputFolder(pattern, pattern, true);
}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : path_(std::move(other.path_)),
      staging_(std::move(other.staging_)),
      scratch_(other.scratch_),
      created_(other.created_),
      published_(other.published_) {
  other.published_ = true;  // nothing left for it to remove
}

OutputFolder::~OutputFolder() {
  if (published_) return;
  std::error_code ignored;
  fs::remove_all(scratch_ ? path_ : staging_, ignored);
  if (created_) fs::remove(path_, ignored);  // only if empty: a run that never started made it
}

void OutputFolder::publish() {
  if (published_ || scratch_) return;
  const fs::path folder(path_);
  for (const std::string& name : previous_listing(folder)) remove_entry(folder / name);
  remove_abandoned_staging(folder);
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(staging_, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const fs::path target = folder / name;
    if (fs::exists(fs::symlink_status(target))) remove_entry(target);
    std::error_code moved;
    fs::rename(it->path(), target, moved);
    if (moved)
      throw OutputFolderError("cannot move " + it->path().string() + " to " + target.string() +
                              ": " + moved.message());
    names.push_back(name);
  }
  if (error)
    throw OutputFolderError("cannot read the staging folder " + staging_ + ": " + error.message());
  write_listing(folder, names);
  published_ = true;
  fs::remove_all(staging_, error);
}

std::string output_folder_problem(const std::string& path) {
  std::error_code error;
  fs::path existing = fs::absolute(path.empty() ? fs::path(".") : fs::path(path), error);
  if (error) return "cannot resolve " + path + ": " + error.message();
  if (fs::exists(existing, error) && !fs::is_directory(existing, error))
    return path + " exists and is not a folder";
  while (!fs::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, error))
    return "cannot create " + path + ": " + existing.string() + " is not a folder";
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    return "cannot create " + path + ": " + existing.string() + " is not writable";
  return {};
}

}  // namespace foresight
