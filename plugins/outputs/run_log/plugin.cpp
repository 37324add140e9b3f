// The `run_log` plugin library: its manifest, and nothing else.
#include "foresight/manifest.hpp"
#include "run_log.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::RunLog, "run_log", "1.0.0",
                                          "Per-run CSV of truth, measurements, forecasts and "
                                          "plans, and JSON summaries of the metrics"))
