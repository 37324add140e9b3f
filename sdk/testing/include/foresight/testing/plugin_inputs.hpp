// Test-only: inputs for a plugin's unit tests, made as a pipeline would make them: parameters
// resolved through the plugin's own schema (defaults, ranges and all), and position measurements.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/params.hpp"

namespace foresight::testing {

/// `given` resolved against `schema`; a test that gives parameters the schema refuses is itself
/// wrong, so it throws with the first issue.
inline Params resolved_params(const ParamSchema& schema,
                              const std::map<std::string, ParamValue>& given) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(schema, given, &issues);
  if (!params) throw std::logic_error("test parameters do not resolve: " + issues.front().message);
  return *params;
}

/// A position measurement of obstacle `id`, a 0.3 m box unless told otherwise.
inline Measurement position_fix(double t, const Vec3& position, const Mat3& covariance,
                                ObstacleId id = 5, const Vec3& half_extent = Vec3::Constant(0.15)) {
  Measurement m;
  m.obstacle = id;
  m.time = t;
  m.position = position;
  m.covariance = covariance;
  m.half_extent = half_extent;
  return m;
}

}  // namespace foresight::testing
