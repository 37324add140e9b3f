// VoxelSet: which (level, voxel) cells the search has already expanded.
//
// An open-addressing hash set over integer cell keys whose storage is kept between runs: clear()
// only bumps a generation stamp, and the table grows (doubling) only while a run needs more room
// than any run before it, so a steady stream of replans allocates nothing here.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foresight::mader::detail {

struct VoxelKey {
  std::int32_t level = 0;
  Eigen::Vector3i cell = Eigen::Vector3i::Zero();
  bool operator==(const VoxelKey& other) const {
    return level == other.level && cell == other.cell;
  }
};

class VoxelSet {
 public:
  /// Empties the set, keeping its storage.
  void clear();
  bool contains(const VoxelKey& key) const;
  /// Adds `key`; returns false if it was already there.
  bool insert(const VoxelKey& key);
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    VoxelKey key;
    std::uint32_t stamp = 0;  ///< the slot is in use when stamp == stamp_
  };

  static std::uint64_t hash(const VoxelKey& key);
  /// The slot holding `key`, or the empty slot where it would go.
  std::size_t find_slot(const VoxelKey& key) const;
  void grow();

  std::vector<Slot> slots_;
  std::uint32_t stamp_ = 1;
  std::size_t size_ = 0;
};

}  // namespace foresight::mader::detail
