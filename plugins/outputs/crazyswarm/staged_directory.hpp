// StagedDirectory: a folder whose files appear all together, or not at all.
//
// A flight's files must never mix two runs, nor look complete when the run that wrote them was
// refused. begin() removes what an earlier run left at the target and creates a fresh staging
// folder beside it (".<name>.partial"); write() puts files there; commit() moves the staging folder
// in place of the target in one rename; discard() removes it. A run that fails therefore leaves
// neither a target (its begin() removed the old one) nor, once discarded, a staging folder. The
// target belongs to its writer: everything in it is replaced.
#pragma once

#include <filesystem>
#include <string>

namespace foresight::crazyswarm {

class StagedDirectory {
 public:
  StagedDirectory() = default;
  explicit StagedDirectory(std::filesystem::path target);

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  bool is_open() const { return open_; }

  /// Removes the target and any staging folder, then creates the staging folder. Throws
  /// std::runtime_error naming the folder when it cannot.
  void begin();
  /// Writes `text` to `relative` (parents created) in the staging folder; throws
  /// std::runtime_error naming the file when it cannot.
  void write(const std::string& relative, const std::string& text) const;
  /// Moves the staging folder to the target; throws std::runtime_error when it cannot.
  void commit();
  /// Removes the staging folder, if open.
  void discard() noexcept;

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool open_ = false;
};

}  // namespace foresight::crazyswarm
