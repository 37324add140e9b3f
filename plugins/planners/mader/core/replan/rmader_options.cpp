#include "replan/rmader_options.hpp"

namespace foresight::mader {

ParamBinding<RmaderOptions> rmader_parameters() {
  ParamBinding<RmaderOptions> p;
  p.include(mader_parameters(), &RmaderOptions::mader);
  p.add("delay_check", &RmaderOptions::delay_check,
        "delta_DC: how long a candidate is published as not committed and re-checked against "
        "every stored trajectory before it is committed (with adaptive_delay_check: its first "
        "value); set it above the largest communication delay")
      .greater_than(0.0)
      .at_most(10.0)
      .in("s");
  p.add("delay_check_rechecks", &RmaderOptions::rechecks,
        "validations over delta_DC, evenly spaced, the last at its end (RMADER: every delta_DC / "
        "5)")
      .at_least(1)
      .at_most(100);
  p.add("check", &RmaderOptions::check,
        "also check the candidate against every stored trajectory when it is published (MADER's "
        "check; RMADER's is_check)");
  p.add("adaptive_delay_check",
        member(&RmaderOptions::adaptive, &AdaptiveDelayCheckOptions::enabled),
        "delta_DC follows the measured message delays: after every adaptive_window messages, "
        "delta_DC = adaptive_weight * delta_DC + (1 - adaptive_weight) * (largest delay of the "
        "window + adaptive_margin)");
  p.add("adaptive_window", member(&RmaderOptions::adaptive, &AdaptiveDelayCheckOptions::window),
        "adaptive delay check: messages between updates")
      .at_least(1)
      .at_most(10000);
  p.add("adaptive_weight", member(&RmaderOptions::adaptive, &AdaptiveDelayCheckOptions::weight),
        "adaptive delay check: weight of the previous delta_DC in an update")
      .at_least(0.0)
      .at_most(1.0);
  p.add("adaptive_margin", member(&RmaderOptions::adaptive, &AdaptiveDelayCheckOptions::margin),
        "adaptive delay check: added to the largest delay of a window")
      .at_least(0.0)
      .at_most(10.0)
      .in("s");
  return p;
}

RmaderOptions rmader_options(const Params& params) {
  RmaderOptions o = rmader_parameters().read(params);
  complete_options(o.mader);
  return o;
}

}  // namespace foresight::mader
