// RmaderOptions: the settings RMADER adds to MADER's (mader_options.hpp), declared together with
// MADER's (taken over from mader_parameters()) as the `rmader` plugin's parameters.
//
// The shared settings keep mader's defaults, so that an A/B run of the two planners differs only
// in what RMADER adds. RMADER's own defaults are those of its authors' code (mit-acl/rmader):
// no MADER-style check (master; the RA-L runs turned it on), the adaptive delay check off with a
// window of 10 messages and a weight of 0.5; the delay check itself is set per run upstream, and
// defaults here to 75 ms, the RMADER paper's delta_DC with no introduced delay.
#pragma once

#include "foresight/param_binding.hpp"
#include "replan/mader_options.hpp"

namespace foresight::mader {

/// The adaptive delay check (delay_check_duration.hpp has the rule).
struct AdaptiveDelayCheckOptions {
  bool enabled = false;   ///< adaptive_delay_check
  int window = 10;        ///< adaptive_window: messages between updates
  double weight = 0.5;    ///< adaptive_weight: of the previous duration in each update
  double margin = 0.075;  ///< adaptive_margin: s added to the largest measured delay of a window
};

/// The parameters (each member's comment names its key where the two differ).
struct RmaderOptions {
  MaderOptions mader;
  double delay_check = 0.075;  ///< s: delta_DC (the first value when adaptive)
  /// delay_check_rechecks: validations over delta_DC (RMADER: every delta_DC / 5)
  int rechecks = 5;
  bool check = false;  ///< MADER's check at publication, against every stored trajectory
  AdaptiveDelayCheckOptions adaptive;
};

/// mader_parameters() and RMADER's own.
ParamBinding<RmaderOptions> rmader_parameters();

/// Reads validated params; throws ConfigurationError naming the key for combinations the schema
/// cannot express.
RmaderOptions rmader_options(const Params& params);

}  // namespace foresight::mader
