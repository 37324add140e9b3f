#include "foresight/manifest.hpp"
#include "mader_planner.hpp"
#include "rmader_planner.hpp"

FORESIGHT_PLUGIN_LIBRARY(
    FORESIGHT_PLUGIN(foresight::mader::MaderPlanner, "mader", "1.0.0",
                     "MADER: B-spline planner with MINVO hulls, separating planes, "
                     "octopus search and convex or NLopt optimisation"),
    FORESIGHT_PLUGIN(foresight::mader::RmaderPlanner, "rmader", "1.0.0",
                     "RMADER: MADER with two-step publication and a delay check "
                     "against every stored trajectory, robust to communication delays"))
