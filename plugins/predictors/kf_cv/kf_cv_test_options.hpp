// Test-only: KfCvOptions and measurements for the kf_cv tests, built through the real schema so
// that a test runs the filter exactly as a pipeline would configure it.
#pragma once

#include <map>
#include <string>

#include "foresight/measurement.hpp"
#include "foresight/testing/plugin_inputs.hpp"
#include "foresight/testing/predictor_conformance.hpp"  // prints UpdateResult by name
#include "kf_cv_options.hpp"

namespace foresight::kf_cv::test {

inline KfCvOptions options_with(const std::map<std::string, ParamValue>& given) {
  return kf_cv_options(testing::resolved_params(kf_cv_parameters().schema(), given));
}

using testing::position_fix;

}  // namespace foresight::kf_cv::test
