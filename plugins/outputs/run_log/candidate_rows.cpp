#include "candidate_rows.hpp"

#include <algorithm>
#include <cmath>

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

void append_candidate_rows(const PlanRecord& plan, std::string_view agent, double step,
                           std::string& out) {
  if (plan.trajectory.empty()) return;
  const double start = plan.trajectory.start_time();
  const double duration = plan.trajectory.end_time() - start;
  // The samples before the end (at least the start), then the end itself: the last sample is
  // exactly the end, not a rounding error before it, and a hold (no duration) is one sample.
  const double before_end = std::max(1.0, std::ceil(duration / step - 1e-9));
  const auto count = static_cast<std::size_t>(before_end);
  for (std::size_t k = 0; k < count; ++k)
    append_sample(plan, agent, k, start + static_cast<double>(k) * step, out);
  if (duration > 0.0) append_sample(plan, agent, count, plan.trajectory.end_time(), out);
}

}  // namespace foresight::detail
