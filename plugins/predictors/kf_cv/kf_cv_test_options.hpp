// Test-only: KfCvOptions and measurements for the kf_cv tests, built through the real schema so
// that a test runs the filter exactly as a pipeline would configure it.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "foresight/measurement.hpp"
#include "foresight/testing/predictor_conformance.hpp"  // prints UpdateResult by name
#include "kf_cv/kf_cv_options.hpp"

namespace foresight::kf_cv::test {

inline KfCvOptions options_with(const std::map<std::string, ParamValue>& given) {
  std::vector<ParamIssue> issues;
  const std::optional<Params> params = resolve(kf_cv_parameters(), given, &issues);
  if (!params) throw std::logic_error("test options do not resolve: " + issues.front().message);
  return kf_cv_options(*params);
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

}  // namespace foresight::kf_cv::test
