#include "staged_directory.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace foresight::crazyswarm {
namespace {

void remove_or_throw(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::remove_all(path, error);
  if (error)
    throw std::runtime_error("crazyswarm: cannot remove " + path.string() + ": " + error.message());
}

}  // namespace

StagedDirectory::StagedDirectory(std::filesystem::path target)
    : target_(std::move(target)),
      staging_(target_.parent_path() / ("." + target_.filename().string() + ".partial")) {}

void StagedDirectory::begin() {
  discard();
  remove_or_throw(target_);
  remove_or_throw(staging_);
  std::error_code error;
  std::filesystem::create_directories(staging_, error);
  if (error)
    throw std::runtime_error("crazyswarm: cannot create " + staging_.string() + ": " +
                             error.message());
  open_ = true;
}

void StagedDirectory::write(const std::string& relative, const std::string& text) const {
  const std::filesystem::path path = staging_ / relative;
  if (!open_) throw std::runtime_error("crazyswarm: " + path.string() + " written outside a run");
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (error || !out) throw std::runtime_error("crazyswarm: cannot write " + path.string());
}

void StagedDirectory::commit() {
  std::error_code error;
  std::filesystem::rename(staging_, target_, error);
  if (error)
    throw std::runtime_error("crazyswarm: cannot move " + staging_.string() + " to " +
                             target_.string() + ": " + error.message());
  open_ = false;
}

void StagedDirectory::discard() noexcept {
  if (!open_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
  open_ = false;
}

}  // namespace foresight::crazyswarm
