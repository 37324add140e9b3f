#include "foresight/manifest.hpp"
#include "mader_planner.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::mader::MaderPlanner, "mader", "1.0.0",
                                          "MADER: B-spline planner with MINVO hulls, separating planes, "
                                          "octopus search and convex or NLopt optimisation"))
