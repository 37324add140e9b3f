// The `crazyswarm` plugin library: its manifest, and nothing else.
#include "crazyswarm_output.hpp"
#include "foresight/manifest.hpp"

FORESIGHT_PLUGIN_LIBRARY(
    FORESIGHT_PLUGIN(foresight::crazyswarm::CrazyswarmOutput, "crazyswarm", "1.0.0",
                     "Crazyswarm files and streams: uav_trajectory CSVs with an upload "
                     "plan and the run's verdict, full-state setpoints over UDP, obstacle "
                     "drones, swarm files"))
