// RmaderOptions: the settings RMADER adds to MADER's (mader_options.hpp), declared together with
// MADER's as the `rmader` plugin's schema.
//
// The shared settings keep mader's defaults, so that an A/B run of the two planners differs only
// in what RMADER adds. RMADER's own defaults are those of its authors' code (mit-acl/rmader):
// no MADER-style check (master; the RA-L runs turned it on), the adaptive delay check off with a
// window of 10 messages and a weight of 0.5; the delay check itself is set per run upstream, and
// defaults here to 75 ms, the RMADER paper's delta_DC with no introduced delay.
#pragma once

#include "foresight/params.hpp"
#include "replan/mader_options.hpp"

namespace foresight::mader {

/// The adaptive delay check (delay_check_duration.hpp has the rule).
struct AdaptiveDelayCheckOptions {
  bool enabled = false;
  int window = 10;        ///< messages between updates
  double weight = 0.5;    ///< of the previous duration in each update
  double margin = 0.075;  ///< s added to the largest measured delay of a window
};

struct RmaderOptions {
  MaderOptions mader;
  double delay_check = 0.075;  ///< s: delta_DC (the first value when adaptive)
  int rechecks = 5;            ///< validations over delta_DC (RMADER: every delta_DC / 5)
  bool check = false;          ///< MADER's check at publication, against every stored trajectory
  AdaptiveDelayCheckOptions adaptive;
};

/// mader_parameters() and RMADER's own.
ParamSchema rmader_parameters();

/// Reads validated params; throws ConfigurationError naming the key for combinations the schema
/// cannot express.
RmaderOptions rmader_options(const Params& params);

}  // namespace foresight::mader
