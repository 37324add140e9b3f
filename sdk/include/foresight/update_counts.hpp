// Update counts: how many updates of one filter ended in each UpdateResult.
//
// The host counts outcomes across all tracks; a filter keeps its own tally so that its tests (and
// a plugin author debugging one track) can see what happened to every measurement it was given.
#pragma once

#include <array>
#include <cstddef>

#include "foresight/predictor.hpp"

namespace foresight {

class UpdateCounts {
 public:
  /// Tallies `outcome` and hands it back, so that a filter can `return counts_.record(...)`.
  UpdateOutcome record(UpdateOutcome outcome) {
    ++counts_[static_cast<std::size_t>(outcome.result)];
    return outcome;
  }
  std::size_t of(UpdateResult result) const { return counts_[static_cast<std::size_t>(result)]; }
  std::size_t total() const {
    std::size_t sum = 0;
    for (const std::size_t count : counts_) sum += count;
    return sum;
  }

 private:
  static constexpr std::size_t kResults =
      static_cast<std::size_t>(UpdateResult::rejected_out_of_order) + 1;
  std::array<std::size_t, kResults> counts_{};
};

}  // namespace foresight
