// The hold_last plugin library's manifest.
#include "foresight/manifest.hpp"
#include "hold_last.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::hold_last::HoldLastPredictor, "hold_last",
                                          "1.0.0",
                                          "the obstacle stays where it was last measured (MADER's "
                                          "baseline, no future knowledge)"))
