// The `sim_mocap` plugin library: its manifest, and nothing else.
#include "foresight/manifest.hpp"
#include "sim_mocap.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::SimMocap, "sim_mocap", "1.0.0",
                                          "Simulated motion capture: the world's obstacle "
                                          "positions with configurable noise, at a fixed rate"))
