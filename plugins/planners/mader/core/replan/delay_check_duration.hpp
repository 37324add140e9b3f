// DelayCheckDuration: delta_DC, fixed or adaptive (RMADER's adpt.* option).
//
// Adaptive rule: the agent measures each new message's delay as received_time - sent_time (its
// own clock minus the sender's, so clock offsets bias it; a negative age counts as 0). After every
// `window` messages, delta_DC = weight * delta_DC + (1 - weight) * (the window's largest delay +
// margin). Upstream blends the window's mean delay; the largest is used here because the delay
// check is safe only when it outlasts every delay, and a mean lets the slower half of the
// messages arrive after the check is over.
#pragma once

#include "replan/rmader_options.hpp"

namespace foresight::mader {

class DelayCheckDuration {
 public:
  DelayCheckDuration(double initial, const AdaptiveDelayCheckOptions& adaptive);

  /// A new message's measured delay (s); ignored when the duration is fixed.
  void observe(double delay);

  double seconds() const { return seconds_; }

 private:
  double seconds_;
  AdaptiveDelayCheckOptions adaptive_;
  int in_window_ = 0;
  double largest_in_window_ = 0.0;
};

}  // namespace foresight::mader
