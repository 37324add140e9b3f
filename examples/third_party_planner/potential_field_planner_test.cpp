// The example planner run through the SDK's planner conformance suite, out of tree.
#include "potential_field_planner.hpp"

#include <gtest/gtest.h>

#include <foresight/testing/planner_conformance.hpp>
#include <memory>

TEST(PotentialFieldPlanner, ConformsToThePlannerContract) {
  example::PotentialFieldPlanner planner;
  foresight::testing::PlannerConformanceOptions options;
  options.limits = example::Settings().limits;  // the defaults of v_max and a_max
  // Also plans on several instances at once, as the host plans different agents.
  options.another_instance = [] { return std::make_unique<example::PotentialFieldPlanner>(); };
  foresight::testing::expect_planner_conforms(planner, options);
}
