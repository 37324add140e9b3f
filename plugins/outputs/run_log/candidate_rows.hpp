// The run log's `candidate` rows: the trajectory a plan() call proposed, sampled in time, so that
// a replay (foresight view) can draw what each replan offered and what the host did with it.
//
// A candidate is written right after its `plan` row, for the plans the `candidates` parameter
// selects (every plan that produced a trajectory, only the committed ones, or none). Its `points`
// samples are evenly spaced in time from the trajectory's start to its end; the k = 0 row carries,
// in `extra`, the time the host decided on the candidate (PlanRecord::commit_time: its commit, or
// its refusal), which is later than the planning start the plan row holds and, with RMADER's delay
// check, later than the publication. A plan without a trajectory (no solution) has no rows.
// A fixed number of samples a candidate, rather than one every so many seconds, keeps the log's
// size independent of how slowly agents fly (a 6 m plan at 0.7 m/s spans 9 s).
#pragma once

#include <string>
#include <string_view>

#include "foresight/output.hpp"

namespace foresight::detail {

/// Appends the candidate rows of `plan` (agent named `agent`): `points` (>= 2) samples, or one
/// for a trajectory without duration (a hold).
void append_candidate_rows(const PlanRecord& plan, std::string_view agent, std::size_t points,
                           std::string& out);

}  // namespace foresight::detail
