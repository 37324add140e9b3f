// The example planner run through the SDK's planner conformance suite, out of tree.
#include "potential_field_planner.hpp"

#include <gtest/gtest.h>

#include <foresight/testing/planner_conformance.hpp>

TEST(PotentialFieldPlanner, ConformsToThePlannerContract) {
  example::PotentialFieldPlanner planner;
  foresight::testing::PlannerConformanceOptions options;
  options.limits.max_speed = 3.0;  // the defaults of v_max and a_max
  options.limits.max_acceleration = 4.0;
  foresight::testing::expect_planner_conforms(planner, options);
}
