// The ego plugin through the SDK's planner conformance suite, with the limits it promises: every
// candidate within max_vel and max_acc on each axis, up to its feasibility_tolerance above them.
#include "ego_planner.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "foresight/testing/planner_conformance.hpp"

namespace foresight {
namespace {

TEST(EgoPlanner, ConformsToThePlannerContract) {
  EgoPlanner planner;
  testing::PlannerConformanceOptions options;
  options.params = {{"max_vel", 3.0}, {"max_acc", 4.0}, {"feasibility_tolerance", 0.05}};
  options.limits.max_axis_velocity = Vec3::Constant(3.0 * 1.05);
  options.limits.max_axis_acceleration = Vec3::Constant(4.0 * 1.05);
  options.another_instance = [] { return std::make_unique<EgoPlanner>(); };
  testing::expect_planner_conforms(planner, options);
}

}  // namespace
}  // namespace foresight
