#include "candidate_rows.hpp"

#include "run_log_rows.hpp"

namespace foresight::detail {
namespace {

void append_sample(const PlanRecord& plan, std::string_view agent, std::size_t k, double t,
                   std::string& out) {
  const Vec3 position = plan.trajectory.position(t);
  RunLogRow row{"candidate", t, agent};
  row.k = k;
  row.position = &position;
  if (k == 0) row.extra_number = plan.commit_time;
  append_row(row, out);
}

}  // namespace

void append_candidate_rows(const PlanRecord& plan, std::string_view agent, std::size_t points,
                           std::string& out) {
  if (plan.trajectory.empty()) return;
  const double start = plan.trajectory.start_time();
  const double end = plan.trajectory.end_time();
  if (!(end > start)) {
    append_sample(plan, agent, 0, start, out);
    return;
  }
  // The last sample is the end itself, not a rounding error before it.
  const double last = static_cast<double>(points - 1);
  for (std::size_t k = 0; k + 1 < points; ++k)
    append_sample(plan, agent, k, start + (end - start) * static_cast<double>(k) / last, out);
  append_sample(plan, agent, points - 1, end, out);
}

}  // namespace foresight::detail
