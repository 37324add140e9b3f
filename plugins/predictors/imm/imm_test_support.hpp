// Test-only: ImmOptions built through the real schema, and measurements, for the imm tests.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/testing/predictor_conformance.hpp"  // prints UpdateResult by name
#include "imm/imm_options.hpp"

namespace foresight::imm::test {

inline ImmOptions options_with(const std::map<std::string, ParamValue>& given) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(imm_parameters(), given, &issues);
  if (!params) throw std::logic_error("test options do not resolve: " + issues.front().message);
  return imm_options(*params);
}

inline Measurement fix(double t, const Vec3& position, const Mat3& covariance, ObstacleId id = 5) {
  Measurement m;
  m.obstacle = id;
  m.time = t;
  m.position = position;
  m.covariance = covariance;
  m.half_extent = Vec3::Constant(0.15);
  return m;
}

/// The paper's Crazyflie motion-capture noise (section IV-D), m^2 per axis.
inline Mat3 crazyflie_noise() { return Vec3(0.0197, 0.0215, 0.0034).asDiagonal(); }

}  // namespace foresight::imm::test
