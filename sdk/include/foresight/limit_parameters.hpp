// speed_and_acceleration_parameters(): a flight's speed and acceleration limits as the plugin
// parameters v_max and a_max, declared once for every planner that takes them.
//
// A planner keeps a KinematicLimits member and includes this binding at it; the member's own
// values are then the parameters' defaults:
//
//     struct Settings { KinematicLimits limits{3.0, 4.0}; double gain = 1.0; };
//     ParamBinding<Settings> p;
//     p.include(speed_and_acceleration_parameters(), &Settings::limits);
//
// The bounds keep a flight's duration finite and its numbers exact enough: a speed below 1 cm/s
// or an acceleration of 1e300 is not a flight any sensing or controller follows.
#pragma once

#include "foresight/kinematic_limits.hpp"
#include "foresight/param_binding.hpp"

namespace foresight {

/// v_max in [0.01, 100] m/s and a_max in [0.01, 1000] m/s^2, bound to KinematicLimits' max_speed
/// and max_acceleration (the jerk is left unlimited). Used on its own, its defaults are the
/// paper's simulation limits, 10 m/s and 20 m/s^2.
inline ParamBinding<KinematicLimits> speed_and_acceleration_parameters() {
  ParamBinding<KinematicLimits> p(KinematicLimits{10.0, 20.0});
  p.add("v_max", &KinematicLimits::max_speed, "largest speed |v| of the flight")
      .at_least(0.01)
      .at_most(100.0)
      .in("m/s");
  p.add("a_max", &KinematicLimits::max_acceleration, "largest acceleration |a| of the flight")
      .at_least(0.01)
      .at_most(1000.0)
      .in("m/s^2");
  return p;
}

}  // namespace foresight
