#include "config/limits_section.hpp"

#include <string>

namespace foresight::detail {
namespace {

/// A limit may be raised this far: every product the checks form stays exact in a double.
constexpr double kLargestLimit = 1e15;

std::string count_text(double count) {
  return count < 1e15 ? std::to_string(static_cast<std::int64_t>(count)) : format_value(count);
}

/// "more than limits.NAME (VALUE)", for messages.
std::string more_than(const char* name, std::int64_t limit) {
  return std::string("more than limits.") + name + " (" + std::to_string(limit) + ")";
}

}  // namespace

RunLimits read_limits(Diagnostics& diagnostics, const Field& field) {
  MapReader mapping(diagnostics, field,
                    {"max_steps", "max_pair_steps", "max_measurements", "max_forecast_samples",
                     "max_output_bytes"});
  RunLimits limits;
  const ParamSpec rule = integer_rule().at_least(1).at_most(kLargestLimit);
  mapping.read("max_steps", rule, limits.max_steps);
  mapping.read("max_pair_steps", rule, limits.max_pair_steps);
  mapping.read("max_measurements", rule, limits.max_measurements);
  mapping.read("max_forecast_samples", rule, limits.max_forecast_samples);
  mapping.read("max_output_bytes", rule, limits.max_output_bytes);
  return limits;
}

void check_run_size(Diagnostics& diagnostics, const PipelineSpec& spec) {
  // A refused step or duration would be counted with its default, which the file does not say.
  if (!spec.limits_places.clock_read) return;
  const ClockSpec& clock = spec.clock;
  const double steps = step_count(clock);
  if (steps > static_cast<double>(spec.limits.max_steps)) {
    diagnostics.add(spec.limits_places.max_duration,
                    "a run of " + format_value(clock.max_duration) + " s in steps of " +
                        format_value(clock.step) + " s has " + count_text(steps) + " steps, " +
                        more_than("max_steps", spec.limits.max_steps) +
                        ": shorten clock.max_duration, lengthen clock.step or raise the limit");
    return;
  }
  if (spec.agents.empty()) return;
  const double agents = static_cast<double>(spec.agents.size());
  const double bodies = static_cast<double>(world_obstacle_count(spec)) + agents - 1.0;
  const double pair_steps = steps * agents * bodies;
  if (pair_steps <= static_cast<double>(spec.limits.max_pair_steps)) return;
  const bool obstacles_dominate = spec.world && bodies >= 2.0 * (agents - 1.0);
  diagnostics.add(obstacles_dominate ? spec.world->where : spec.limits_places.agents,
                  "the metrics would check " + count_text(steps) + " steps x " +
                      count_text(agents) + " agent(s) x " + count_text(bodies) +
                      " obstacles and other agents = " + count_text(pair_steps) +
                      " pairs for contact, " +
                      more_than("max_pair_steps", spec.limits.max_pair_steps) +
                      ": use fewer obstacles or agents, a shorter run, or raise the limit");
}

}  // namespace foresight::detail
