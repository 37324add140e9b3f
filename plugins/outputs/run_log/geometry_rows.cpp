#include "geometry_rows.hpp"

#include <fmt/format.h>

#include <limits>

#include "run_log_rows.hpp"

namespace foresight::detail {

void append_geometry_rows(const PlanRecord& plan, std::string_view agent, std::string& out) {
  const std::vector<PlanHull>& hulls = plan.geometry.hulls;
  for (std::size_t h = 0; h < hulls.size(); ++h)
    for (std::size_t v = 0; v < hulls[h].vertices.size(); ++v) {
      RunLogRow row{"hull", hulls[h].start, agent};
      row.object = static_cast<ObstacleId>(h);
      row.k = v;
      row.position = &hulls[h].vertices[v];
      row.extra_number = hulls[h].end;
      append_row(row, out);
    }
  std::string extra;
  for (const SeparatingPlane& plane : plan.geometry.planes) {
    // A plane names its hull by index; one that names none (a planner's mistake) is written
    // with no k and its interval unknown (nan), not dropped, so that the mistake stays visible.
    const bool known = plane.hull >= 0 && static_cast<std::size_t>(plane.hull) < hulls.size();
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    const double start = known ? hulls[static_cast<std::size_t>(plane.hull)].start : unknown;
    const double end = known ? hulls[static_cast<std::size_t>(plane.hull)].end : unknown;
    RunLogRow row{"plane", start, agent};
    row.object = plane.id;
    if (known) row.k = static_cast<std::size_t>(plane.hull);
    row.position = &plane.normal;
    row.vx = plane.offset;
    extra = fmt::format("{}:{}", to_string(plane.from), end);
    row.extra_text = extra;
    append_row(row, out);
  }
}

}  // namespace foresight::detail
