#include "search/voxel_set.hpp"

#include <utility>

namespace foresight::mader::detail {
namespace {

constexpr std::size_t kInitialSlots = 256;  // a power of two

}  // namespace

void VoxelSet::clear() {
  size_ = 0;
  ++stamp_;
  if (stamp_ == 0) {  // the stamp wrapped: old slots could look used again
    for (Slot& slot : slots_) slot.stamp = 0;
    stamp_ = 1;
  }
}

std::uint64_t VoxelSet::hash(const VoxelKey& key) {
  // Mix each coordinate in with a multiply-xorshift step (splitmix64's finaliser constants).
  std::uint64_t h = static_cast<std::uint32_t>(key.level);
  for (int axis = 0; axis < 3; ++axis) {
    h ^= static_cast<std::uint32_t>(key.cell[axis]) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  }
  return (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
}

std::size_t VoxelSet::find_slot(const VoxelKey& key) const {
  const std::size_t mask = slots_.size() - 1;
  std::size_t index = static_cast<std::size_t>(hash(key)) & mask;
  while (slots_[index].stamp == stamp_ && !(slots_[index].key == key)) index = (index + 1) & mask;
  return index;
}

bool VoxelSet::contains(const VoxelKey& key) const {
  if (slots_.empty()) return false;
  return slots_[find_slot(key)].stamp == stamp_;
}

bool VoxelSet::insert(const VoxelKey& key) {
  if (2 * (size_ + 1) > slots_.size()) grow();
  Slot& slot = slots_[find_slot(key)];
  if (slot.stamp == stamp_) return false;
  slot.key = key;
  slot.stamp = stamp_;
  ++size_;
  return true;
}

void VoxelSet::grow() {
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(old.empty() ? kInitialSlots : 2 * old.size(), Slot{});
  const std::uint32_t old_stamp = stamp_;
  stamp_ = 1;
  for (const Slot& slot : old) {
    if (slot.stamp != old_stamp) continue;
    Slot& target = slots_[find_slot(slot.key)];
    target.key = slot.key;
    target.stamp = stamp_;
  }
}

}  // namespace foresight::mader::detail
