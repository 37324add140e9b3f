// Test-only: ImmOptions built through the real schema, and measurements, for the imm tests.
#pragma once

#include <map>
#include <string>

#include "foresight/measurement.hpp"
#include "foresight/testing/plugin_inputs.hpp"
#include "foresight/testing/predictor_conformance.hpp"  // prints UpdateResult by name
#include "imm_options.hpp"

namespace foresight::imm::test {

inline ImmOptions options_with(const std::map<std::string, ParamValue>& given) {
  return imm_options(testing::resolved_params(imm_parameters().schema(), given));
}

using testing::position_fix;

/// Process noise densities of every model, distinct so that a test can tell them apart.
inline ProcessNoiseDensities densities() {
  ProcessNoiseDensities q;
  q.cv_acceleration = 0.7;
  q.ca_jerk = 3.0;
  q.ct_acceleration = 0.9;
  q.ct_turn_rate = 0.2;
  return q;
}

/// The paper's Crazyflie motion-capture noise (section IV-D), m^2 per axis.
inline Mat3 crazyflie_noise() { return Vec3(0.0197, 0.0215, 0.0034).asDiagonal(); }

}  // namespace foresight::imm::test
