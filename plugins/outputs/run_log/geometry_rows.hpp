// The run log's `hull` and `plane` rows: the geometry a planner recorded for its candidate
// (PlanRecord::geometry: the hulls of the candidate per collision interval and the separating
// planes that keep them from the obstacles'), so that a replay (foresight view) can show why a
// plan passes where it does.
//
// They follow the plan's candidate rows, for every plan whose planner recorded geometry (mader's
// and rmader's record_geometry), whichever plans the `candidates` parameter selects: the
// planner's parameter is the switch, as the geometry costs the planner a copy and the log about
// ten times a candidate's rows. Hulls come first, vertex by vertex; then the planes. A plan with
// no geometry has none.
#pragma once

#include <string>
#include <string_view>

#include "foresight/output.hpp"

namespace foresight::detail {

/// Appends the hull and plane rows of `plan` (agent named `agent`).
void append_geometry_rows(const PlanRecord& plan, std::string_view agent, std::string& out);

}  // namespace foresight::detail
