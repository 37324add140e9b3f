// The kf_cv plugin library's manifest.
#include "foresight/manifest.hpp"
#include "kf_cv_predictor.hpp"

FORESIGHT_PLUGIN_LIBRARY(FORESIGHT_PLUGIN(foresight::kf_cv::KfCvPredictor, "kf_cv", "1.0.0",
                                          "POF: constant-velocity Kalman filter with NIS gating "
                                          "and the adaptive forecast horizon of eq. 19"))
