// Sensing: the source of timestamped obstacle measurements (simulated motion capture, a replayed
// recording, a live feed).
//
// A sensing source measures every obstacle it can see, for everyone; which agent perceives which
// obstacle (the perception range r_p of Algorithm 1) is decided afterwards by the host's
// per-agent perception gate.
#pragma once

#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/plugin.hpp"

namespace foresight {

class Sensing : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::sensing;
  PluginKind kind() const final { return kKind; }
  /// Appends to `out`, in time order, the measurements taken in (t_prev, now], where t_prev is
  /// the previous call's `now` (the first call covers everything up to `now`).
  virtual void poll(double now, std::vector<Measurement>& out) = 0;
};

}  // namespace foresight
