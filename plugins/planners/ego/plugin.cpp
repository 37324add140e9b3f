// The `ego` plugin library: its manifest, and nothing else.
#include "ego_planner.hpp"
#include "foresight/manifest.hpp"

FORESIGHT_PLUGIN_LIBRARY(
    FORESIGHT_PLUGIN(foresight::EgoPlanner, "ego", "1.0.0",
                     "EGO-style local planner: a cubic B-spline optimised by "
                     "L-BFGS against time-indexed clearances to the forecasts"))
