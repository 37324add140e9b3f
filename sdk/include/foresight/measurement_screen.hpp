// Measurement screen: the checks a filter applies to a measurement before looking at its value,
// so that every predictor refuses the same measurements with the same UpdateResult.
//
// A measurement is refused without touching the filter when it is unusable (measurement_defect(),
// or it belongs to another obstacle: a host bug that must not corrupt a track) or when it is older
// than the filter's state (filters do not retrodict). A measurement at the filter's own time is
// usable: two sources may report the same instant. The predictor conformance suite holds every
// predictor to this screen.
#pragma once

#include <optional>

#include "foresight/measurement.hpp"
#include "foresight/predictor.hpp"

namespace foresight {

/// The rejection for `m` given the track's obstacle and the filter's time, or nullopt if usable.
inline std::optional<UpdateResult> screen_measurement(const Measurement& m, ObstacleId track,
                                                      double filter_time) {
  if (m.obstacle != track || measurement_defect(m) != nullptr)
    return UpdateResult::rejected_invalid;
  if (m.time < filter_time) return UpdateResult::rejected_out_of_order;
  return std::nullopt;
}

}  // namespace foresight
