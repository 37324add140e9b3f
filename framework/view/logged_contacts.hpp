// The contacts of a recorded run at its logged steps, so that the replay can list the collisions
// with their times and jump to each.
//
// The run's metrics (summary.json) count collisions exactly, in continuous time; the log holds the
// true states only at the logged steps, so a contact is found here when it holds at one of them:
// the agent's sphere touches an obstacle's box (the exact sphere-box test) or another agent's
// sphere. A contact shorter than the logging interval can be missed; the page shows the metrics'
// counts beside the list. Each contact is one run of consecutive logged steps in contact, from the
// first to the last of them.
#pragma once

#include <string>
#include <vector>

#include "view/recorded_run.hpp"

namespace foresight {

struct LoggedContact {
  std::size_t agent = 0;
  bool with_agent = false;  ///< the other is an agent (else an obstacle)
  std::size_t other = 0;    ///< its index in the run's agents or obstacles
  double start = 0.0;       ///< the first logged step in contact
  double end = 0.0;         ///< the last one
};

/// Every contact, ordered by start time (then agent, then other). An agent-agent contact is listed
/// once, under the lower agent index; obstacles without truth (no simulated world) have none.
/// Throws ViewError when the agents' and obstacles' truth are not logged at the same times (a log
/// that is not one run_log wrote).
std::vector<LoggedContact> logged_contacts(const RecordedRun& run);

}  // namespace foresight
