// The run log's `candidate` rows: the trajectory a plan() call proposed, sampled in time, so that
// a replay (foresight view) can draw what each replan offered and what the host did with it.
//
// A candidate is written right after its `plan` row, for the plans the `candidates` parameter
// selects (every plan that produced a trajectory, only the committed ones, or none). Its samples
// are at the trajectory's start, every `step` s after it, and at its end; the k = 0 row carries,
// in `extra`, the time the host decided on the candidate (PlanRecord::commit_time: its commit, or
// its refusal), which is later than the planning start the plan row holds and, with RMADER's delay
// check, later than the publication. A plan without a trajectory (no solution) has no rows.
#pragma once

#include <string>
#include <string_view>

#include "foresight/output.hpp"

namespace foresight::detail {

/// Appends the candidate rows of `plan` (agent named `agent`), sampled every `step` s (> 0).
void append_candidate_rows(const PlanRecord& plan, std::string_view agent, double step,
                           std::string& out);

}  // namespace foresight::detail
