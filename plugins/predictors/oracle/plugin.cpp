// The oracle plugin library's manifest.
#include "foresight/manifest.hpp"
#include "oracle.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::oracle::OraclePredictor, "oracle", "1.0.0",
                                          "the true future from the simulated world (the ceiling; "
                                          "simulation only)"))
