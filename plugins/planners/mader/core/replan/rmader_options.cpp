#include "replan/rmader_options.hpp"

namespace foresight::mader {

ParamSchema rmader_parameters() {
  const RmaderOptions d;
  ParamSchema schema = mader_parameters();
  schema.add(
      ParamSpec::real(
          "delay_check", d.delay_check,
          "delta_DC: how long a candidate is published as not committed and re-checked against "
          "every stored trajectory before it is committed (with adaptive_delay_check: its first "
          "value); set it above the largest communication delay")
          .greater_than(0.0)
          .at_most(10.0)
          .in("s"));
  schema.add(ParamSpec::integer("delay_check_rechecks", d.rechecks,
                                "validations over delta_DC, evenly spaced, the last at its end "
                                "(RMADER: every delta_DC / 5)")
                 .at_least(1)
                 .at_most(100));
  schema.add(ParamSpec::boolean("check", d.check,
                                "also check the candidate against every stored trajectory when it "
                                "is published (MADER's check; RMADER's is_check)"));
  schema.add(
      ParamSpec::boolean("adaptive_delay_check", d.adaptive.enabled,
                         "delta_DC follows the measured message delays: after every "
                         "adaptive_window messages, delta_DC = adaptive_weight * delta_DC + (1 - "
                         "adaptive_weight) * (largest delay of the window + adaptive_margin)"));
  schema.add(ParamSpec::integer("adaptive_window", d.adaptive.window,
                                "adaptive delay check: messages between updates")
                 .at_least(1)
                 .at_most(10000));
  schema.add(ParamSpec::real("adaptive_weight", d.adaptive.weight,
                             "adaptive delay check: weight of the previous delta_DC in an update")
                 .at_least(0.0)
                 .at_most(1.0));
  schema.add(ParamSpec::real("adaptive_margin", d.adaptive.margin,
                             "adaptive delay check: added to the largest delay of a window")
                 .at_least(0.0)
                 .at_most(10.0)
                 .in("s"));
  return schema;
}

RmaderOptions rmader_options(const Params& params) {
  RmaderOptions o;
  o.mader = mader_options(params);
  o.delay_check = params.real("delay_check");
  o.rechecks = static_cast<int>(params.integer("delay_check_rechecks"));
  o.check = params.boolean("check");
  o.adaptive.enabled = params.boolean("adaptive_delay_check");
  o.adaptive.window = static_cast<int>(params.integer("adaptive_window"));
  o.adaptive.weight = params.real("adaptive_weight");
  o.adaptive.margin = params.real("adaptive_margin");
  return o;
}

}  // namespace foresight::mader
