// The `replay` plugin library: its manifest, and nothing else.
#include "foresight/manifest.hpp"
#include "replay.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::Replay, "replay", "1.0.0",
                                          "Obstacle measurements replayed from a CSV recording "
                                          "(t, id, x, y, z)"))
