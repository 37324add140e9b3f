// The example planner run through the SDK's planner conformance suite, out of tree.
#include "potential_field_planner.hpp"

#include <gtest/gtest.h>

#include <foresight/testing/planner_conformance.hpp>

TEST(PotentialFieldPlanner, ConformsToThePlannerContract) {
  example::PotentialFieldPlanner planner;
  foresight::testing::PlannerConformanceOptions options;
  options.limits = example::PotentialFieldSettings().limits;  // the defaults of v_max and a_max
  foresight::testing::expect_planner_conforms(planner, options);
}
