#include "geometry_rows.hpp"

#include <fmt/format.h>

#include <limits>

#include "run_log_rows.hpp"

namespace foresight::detail {
namespace {

Vec3 centroid(const PlanHull& hull) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : hull.vertices) sum += v;
  return hull.vertices.empty() ? sum : (sum / static_cast<double>(hull.vertices.size())).eval();
}

/// The point of the plane nearest x (the normal is unit).
Vec3 point_nearest(const SeparatingPlane& plane, const Vec3& x) {
  return x - (plane.normal.dot(x) + plane.offset) * plane.normal;
}

}  // namespace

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
    const PlanHull* hull = known ? &hulls[static_cast<std::size_t>(plane.hull)] : nullptr;
    RunLogRow row{"plane", hull ? hull->start : unknown, agent};
    row.object = plane.id;
    if (known) row.k = static_cast<std::size_t>(plane.hull);
    row.position = &plane.normal;
    // A point rather than the offset alone: readers take vx..vz all given or all empty.
    const Vec3 point = point_nearest(plane, hull ? centroid(*hull) : Vec3::Zero());
    row.velocity = &point;
    const double end = hull ? hull->end : unknown;
    extra = fmt::format("{}:{}", to_string(plane.from), end);
    row.extra_text = extra;
    append_row(row, out);
  }
}

}  // namespace foresight::detail
