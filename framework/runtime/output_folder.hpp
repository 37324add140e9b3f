// OutputFolder: the folder a run's outputs write into, which holds one run's files only.
//
// A run's outputs write into a fresh staging folder inside it (`.staging-<pid>`), which the host
// hands them as PluginContext::output_directory. publish() then removes what the previous run put
// in the folder (the entries listed in its `.foresight-run`), moves the staged entries in, lists
// them in a new `.foresight-run`, and removes the staging folder. A run that fails or is stopped
// publishes too: the folder then holds its partial log and the summary that says why, never a mix
// with an earlier run's files (a refused run leaves no earlier flight plan behind). Entries no run
// put there are left alone, unless this run writes one of the same name. Staging folders of
// processes that no longer run (a run killed with SIGKILL) are removed at the next publish.
//
// scratch() is the same for a run that never happens (`validate`, a bench's preflight): a fresh
// folder under the system's temporary directory, removed with the object, so that configuring
// outputs creates nothing where the run's files would go.
#pragma once

#include <stdexcept>
#include <string>

namespace foresight {

/// The output folder cannot be made or written; the message names it and the reason.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  /// Creates `path` (if needed) and a fresh staging folder in it. Throws OutputFolderError.
  explicit OutputFolder(std::string path);
  /// A throwaway folder for a run that only configures its outputs (see the file comment).
  static OutputFolder scratch();
  /// Removes the staging folder if it was not published (a run that never started), and the
  /// folder too if this object created it and it is empty.
  ~OutputFolder();
  OutputFolder(OutputFolder&& other) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return path_; }
  /// Where the outputs write while the run goes.
  const std::string& staging() const { return staging_; }

  /// Replaces the previous run's files in path() with the staged ones (see the file comment).
  /// Throws OutputFolderError naming the entry that could not be moved or removed.
  void publish();

 private:
  OutputFolder(std::string path, std::string staging, bool scratch);

  std::string path_;
  std::string staging_;
  bool scratch_ = false;
  bool created_ = false;  ///< path() did not exist before
  bool published_ = false;
};

/// Why a run could not create its output folder `path` (empty if it can): the nearest existing
/// ancestor must be a writable directory and `path` itself, if it exists, a directory. For
/// `validate`, which must not create it.
std::string output_folder_problem(const std::string& path);

}  // namespace foresight
