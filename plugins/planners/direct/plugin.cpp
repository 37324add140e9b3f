// The `direct` plugin library: its manifest, and nothing else.
#include "direct_planner.hpp"
#include "foresight/manifest.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::DirectPlanner, "direct", "1.0.0",
                                          "Minimum-jerk flight to the goal within v_max and "
                                          "a_max; ignores obstacles (the no-avoidance floor)"))
