#include "ego_options.hpp"

#include <gtest/gtest.h>

#include "foresight/errors.hpp"

namespace foresight::ego {
namespace {

Params defaults() {
  Params params;
  const ParamSchema schema = ego_parameters().schema();
  for (const ParamSpec& spec : schema.specs()) params.set(spec.name, *spec.default_value);
  return params;
}

TEST(EgoOptions, DefaultsAreEgoSwarms) {
  const EgoOptions o = ego_options(defaults());
  EXPECT_EQ(o.max_vel, 2.0);
  EXPECT_EQ(o.max_acc, 3.0);
  EXPECT_EQ(o.planning_horizon, 7.5);
  EXPECT_EQ(o.control_points_distance, 0.4);
  EXPECT_EQ(o.weights.smoothness, 1.0);
  EXPECT_EQ(o.weights.collision, 0.5);
  EXPECT_EQ(o.weights.feasibility, 0.1);
  EXPECT_EQ(o.obstacle_clearance, 0.5);
  EXPECT_EQ(o.swarm_clearance, 0.5);
  EXPECT_EQ(o.max_iterations, 200);
  EXPECT_EQ(o.lbfgs_memory, 16);
  EXPECT_EQ(o.max_collision_restarts, 3);
  EXPECT_EQ(o.static_rebound, StaticRebound::astar);
  EXPECT_EQ(o.astar_resolution, 0.1);
}

TEST(EgoOptions, SidewaysStaticReboundIsRead) {
  Params params = defaults();
  params.set("static_rebound", std::string("sideways"));
  EXPECT_EQ(ego_options(params).static_rebound, StaticRebound::sideways);
}

TEST(EgoOptions, BallInflationIsRead) {
  Params params = defaults();
  params.set("uncertainty_inflation", std::string("ball"));
  EXPECT_EQ(ego_options(params).uncertainty_inflation, UncertaintyInflation::ball);
}

TEST(EgoOptions, TooManySegmentsPerHorizonIsAConfigurationErrorNamingBothKeys) {
  Params params = defaults();
  params.set("control_points_distance", 0.01);
  try {
    ego_options(params);
    FAIL() << "no error";
  } catch (const ConfigurationError& error) {
    EXPECT_NE(std::string(error.what()).find("planning_horizon / control_points_distance"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace foresight::ego
