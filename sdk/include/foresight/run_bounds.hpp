// RunBounds: the extent of the run a plugin is configured for, and the limits on the work a run may
// cause, so that configure() can refuse parameters whose work would exceed them.
//
// The host checks what it can compute from the pipeline file alone (the step count, the contact
// pairs the metrics scan); only a plugin knows what its own parameters cost: a sensing source its
// measurements over the run (rate x duration x obstacles), a predictor the points of one forecast,
// an output the bytes it will write. Each plugin compares its estimate with `limits` in
// configure() and throws ConfigurationError naming the limit (e.g. "more than
// limits.max_measurements (10000000)"), so `foresight validate` refuses the run before it starts.
// The limits are the pipeline file's `limits:` section (docs/config-reference.md); the defaults
// below are the documented ones.
#pragma once

#include <cstdint>

namespace foresight {

struct RunLimits {
  /// Step instants after t = 0 (ceil(max_duration / step)).
  std::int64_t max_steps = 10'000'000;
  /// Steps x (agent, body) pairs the metrics scan for contact: steps x agents x (obstacles +
  /// agents - 1).
  std::int64_t max_pair_steps = 1'000'000'000;
  /// Measurements a sensing source may deliver in one run, over every obstacle.
  std::int64_t max_measurements = 10'000'000;
  /// Grid points of one forecast.
  std::int64_t max_forecast_samples = 10'000;
  /// Bytes one output may write in one run.
  std::int64_t max_output_bytes = 1'000'000'000;
};

struct RunBounds {
  double step = 0.01;         ///< s, the run's step (clock.step)
  double duration = 60.0;     ///< s, the run ends by then (clock.max_duration)
  std::int64_t steps = 6000;  ///< step instants after t = 0: ceil(duration / step)
  std::int64_t agents = 1;    ///< agents in the run
  RunLimits limits;
};

}  // namespace foresight
