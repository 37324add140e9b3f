// Measurement: one timestamped position fix of one obstacle, as a sensing plugin delivers it.
//
// The covariance is the sensing source's own statement of its noise (R of the paper, eq. 9). A
// zero covariance means "unknown": a predictor then uses the R it was configured with. The
// obstacle's size travels with its measurements because only the sensing source knows it (the
// simulated world, a motion-capture rigid-body definition, a replay file's parameters).
#pragma once

#include <cmath>

#include "foresight/types.hpp"

namespace foresight {

struct Measurement {
  ObstacleId obstacle = 0;
  double time = 0.0;
  Vec3 position = Vec3::Zero();
  Mat3 covariance = Mat3::Zero();
  Vec3 half_extent =
      Vec3::Zero();  ///< the obstacle's box half-size, as the sensing source knows it
};

/// Positions farther than this from the origin are treated as corrupt rather than as data.
inline constexpr double kMaxPlausibleCoordinate = 1.0e5;

/// Why a measurement cannot be used at all, or nullptr when it can. Checks finiteness of time,
/// position and covariance, a plausible position, and a symmetric covariance with a non-negative
/// diagonal. Statistical gating (is it an outlier?) is the predictor's job, not this one's.
inline const char* measurement_defect(const Measurement& m) {
  if (!std::isfinite(m.time)) return "time is not finite";
  if (!m.position.allFinite()) return "position is not finite";
  if (m.position.cwiseAbs().maxCoeff() > kMaxPlausibleCoordinate)
    return "position is implausibly far";
  if (!m.covariance.allFinite()) return "covariance is not finite";
  if ((m.covariance - m.covariance.transpose()).cwiseAbs().maxCoeff() >
      1e-9 * (1.0 + m.covariance.cwiseAbs().maxCoeff()))
    return "covariance is not symmetric";
  if ((m.covariance.diagonal().array() < 0.0).any()) return "covariance has a negative variance";
  if (!m.half_extent.allFinite() || (m.half_extent.array() < 0.0).any())
    return "half-extent is not a size";
  return nullptr;
}

}  // namespace foresight
