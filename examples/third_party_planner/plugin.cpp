// The potential_field plugin library: its manifest, and nothing else.
#include <foresight/manifest.hpp>

#include "potential_field_planner.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(example::PotentialFieldPlanner, "potential_field",
                                          "1.0.0", "Potential-field sub-goal, flight to rest"))
