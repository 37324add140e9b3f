#include "replan/delay_check_duration.hpp"

#include <algorithm>

namespace foresight::mader {

DelayCheckDuration::DelayCheckDuration(double initial, const AdaptiveDelayCheckOptions& adaptive)
    : seconds_(initial), adaptive_(adaptive) {}

void DelayCheckDuration::observe(double delay) {
  if (!adaptive_.enabled) return;
  largest_in_window_ = std::max(largest_in_window_, std::max(delay, 0.0));
  if (++in_window_ < adaptive_.window) return;
  seconds_ = adaptive_.weight * seconds_ +
             (1.0 - adaptive_.weight) * (largest_in_window_ + adaptive_.margin);
  in_window_ = 0;
  largest_in_window_ = 0.0;
}

}  // namespace foresight::mader
