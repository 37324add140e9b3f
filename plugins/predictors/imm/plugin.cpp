// The imm plugin library's manifest.
#include "foresight/manifest.hpp"
#include "imm_predictor.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::imm::ImmPredictor, "imm", "1.0.0",
                                          "IMM: constant-velocity, constant-acceleration and "
                                          "coordinated-turn models mixed, NIS gating and the "
                                          "adaptive forecast horizon of eq. 19"))
