// The parameters that shape the built-in predictors' forecast grid (step, horizon, margin),
// declared once for all of them. The grid itself is written with the SDK's
// foresight/forecast_grid.hpp.
#pragma once

#include "foresight/params.hpp"

namespace foresight::predictors {

inline ParamSpec forecast_step_param() {
  return ParamSpec::real("forecast_step", 0.1, "time between forecast grid points")
      .greater_than(0.0)
      .at_most(10.0)
      .in("s");
}

inline ParamSpec margin_param() {
  return ParamSpec::real("margin", 0.0,
                         "eps of the inflation rule, added to the box and sqrt(lambda_max(P)); 0 "
                         "leaves safety margins to the planner, the same for every predictor")
      .at_least(0.0)
      .at_most(100.0)
      .in("m");
}

inline ParamSpec horizon_param(double default_seconds) {
  return ParamSpec::real("horizon", default_seconds, "how far ahead the forecast reaches")
      .greater_than(0.0)
      .at_most(600.0)
      .in("s");
}

}  // namespace foresight::predictors
