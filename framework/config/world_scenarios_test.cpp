// The scenario keys of the pipeline: draws, expression parameters and definitions, named motions,
// obstacle groups, forests, bounds, the agent generator, and pipelines read with overrides.
#include "config/world_scenarios.hpp"

#include <gtest/gtest.h>

#include "config/config_test_support.hpp"
#include "config/pipeline_override.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

using config_testing::diagnostics_of;
using config_testing::expect_diagnostic;
using config_testing::expect_only_diagnostic;
using config_testing::kMinimalPipeline;
using config_testing::parse;
using config_testing::TempDirectory;

// World lines appended after kMinimalPipeline (5 lines) and "world:" (line 6) start at line 7.
std::string scenario_world(const std::string& world_lines) {
  return kMinimalPipeline + "world:\n" + world_lines;
}
constexpr int kFirstScenarioLine = 7;

const std::string kWeave =
    "  motions:\n"                                                             // 7
    "    weave:\n"                                                             // 8
    "      motion: expression\n"                                               // 9
    "      parameters: {a: {uniform: [1, 3]}, b: 0.5, k: {choice: [1, 2]}}\n"  // 10
    "      definitions: {w: \"t - b*sin(t)\"}\n"                               // 11
    "      x: \"a*cos(k*w)\"\n"                                                // 12
    "      y: \"a*sin(k*w)\"\n"                                                // 13
    "      z: \"0\"\n"                                                         // 14
    "      speed_window: [0, 6.283185307179586]\n"                             // 15
    "      encounter_time: 1.5\n";                                             // 16

TEST(NamedMotions, AnExpressionKeepsItsParametersDefinitionsAndTiming) {
  const PipelineSpec spec = parse(scenario_world(kWeave));
  ASSERT_EQ(spec.world->motions.size(), 1u);
  const NamedMotion& weave = spec.world->motions[0];
  EXPECT_EQ(weave.name, "weave");
  EXPECT_EQ(weave.motion.kind, MotionKind::expression);
  ASSERT_EQ(weave.motion.parameters.size(), 3u);
  EXPECT_EQ(weave.motion.parameters[0].name, "a");
  EXPECT_EQ(weave.motion.parameters[0].value.kind, Draw::Kind::uniform);
  EXPECT_EQ(weave.motion.parameters[0].value.values, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(weave.motion.parameters[1].value.value(), 0.5);
  EXPECT_EQ(weave.motion.parameters[2].value.kind, Draw::Kind::choice);
  ASSERT_EQ(weave.motion.definitions.size(), 1u);
  EXPECT_EQ(weave.motion.definitions[0].expression, "t - b*sin(t)");
  EXPECT_EQ(weave.motion.path.path_time, 1.5);
  ASSERT_TRUE(weave.motion.path.speed_window.has_value());
  EXPECT_EQ((*weave.motion.path.speed_window)[0], 0.0);
}

TEST(NamedMotions, TheLayoutFliesOneByName) {
  const PipelineSpec spec =
      parse(scenario_world(kWeave + "  layout: {count: 3, motion: weave, lateral_offset: 0.5}\n"));
  const LayoutPlacement& layout = *spec.world->layout;
  EXPECT_EQ(layout.motion, "weave");
  EXPECT_EQ(layout.layout.motion, MotionKind::expression);
  EXPECT_EQ(layout.layout.path.expressions[0], "a*cos(k*w)");
  EXPECT_EQ(layout.layout.lateral_offset.value(), 0.5);
  WorldSpec world = *spec.world;
  set_layout_motion(world, "trefoil");
  EXPECT_EQ(world.layout->layout.motion, MotionKind::trefoil);
  EXPECT_TRUE(world.layout->layout.path.expressions[0].empty());
  EXPECT_THROW(set_layout_motion(world, "weav"), std::invalid_argument);
}

TEST(NamedMotions, ABuiltInMotionTakesOnlyALateralOffset) {
  const PipelineSpec spec = parse(scenario_world(
      "  motions: {aside: {motion: straight, lateral_offset: {uniform: [-0.5, 0.5]}}}\n"
      "  layout: {motion: aside, lateral_offset: 2}\n"));
  EXPECT_EQ(spec.world->layout->layout.motion, MotionKind::straight);
  EXPECT_EQ(spec.world->layout->layout.lateral_offset.kind, Draw::Kind::uniform);
  EXPECT_EQ(spec.world->layout->own_lateral_offset.value(), 2.0);
  expect_only_diagnostic(scenario_world("  motions: {aside: {motion: straight, x: \"t\"}}\n"),
                         "world.motions.aside.x", kFirstScenarioLine,
                         {"'x' does not apply to motion straight"});
}

TEST(NamedMotions, MistakesAreReportedAtTheirKeys) {
  const auto found = diagnostics_of(scenario_world(
      "  motions:\n"                                                               // 7
      "    straight: {motion: straight}\n"                                         // 8
      "    bad:\n"                                                                 // 9
      "      motion: expression\n"                                                 // 10
      "      parameters: {a: {uniform: [3, 1]}, b: {gauss: [0, 1]}, c: [1, 2]}\n"  // 11
      "      definitions: {a: \"t\"}\n"                                            // 12
      "      x: t\n"                                                               // 13
      "      y: t\n"                                                               // 14
      "      speed_window: [2, 1]\n"));                                            // 15
  expect_diagnostic(found, "world.motions.straight", 8, {"a built-in motion's name"});
  expect_diagnostic(found, "world.motions.bad.parameters.a", 11, {"low must not exceed high"});
  expect_diagnostic(found, "world.motions.bad.parameters.b.gauss", 11,
                    {"unknown key 'gauss'", "uniform, normal, choice"});
  expect_diagnostic(found, "world.motions.bad.parameters.c", 11, {"got a list"});
  expect_diagnostic(found, "world.motions.bad.definitions.a", 12, {"is a parameter already"});
  expect_diagnostic(found, "world.motions.bad.z", 9, {"missing required key 'z'"});
  expect_diagnostic(found, "world.motions.bad.speed_window", 15, {"u0 < u1"});
}

TEST(Obstacles, AnExpressionObstacleMayBeRetimedAndUseParameters) {
  const PipelineSpec spec = parse(
      scenario_world("  obstacles:\n"
                     "    - {id: 1, motion: expression, x: \"a*t\", y: \"0\", z: \"1\", speed: 2,\n"
                     "       parameters: {a: {normal: [1, 0.1]}}, speed_window: [0, 5]}\n"));
  const ObstacleSpec& obstacle = spec.world->obstacles[0];
  EXPECT_EQ(obstacle.path.speed, 2.0);
  EXPECT_EQ(obstacle.parameters[0].value.kind, Draw::Kind::normal);
  expect_only_diagnostic(
      scenario_world(
          "  obstacles: [{id: 1, motion: straight, anchor: [0, 0, 1], parameters: {}}]\n"),
      "world.obstacles[0].parameters", kFirstScenarioLine,
      {"'parameters' does not apply to motion straight"});
}

TEST(Groups, EachObstacleOfAGroupIsACopyOfItsPath) {
  const PipelineSpec spec = parse(scenario_world(
      kWeave + "  groups: [{motion: weave, count: 4, first_id: 10, size: [1, 1, 1], speed: 2}]\n"));
  ASSERT_EQ(spec.world->obstacles.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(spec.world->obstacles[k].id, 10 + static_cast<ObstacleId>(k));
    EXPECT_EQ(spec.world->obstacles[k].half_extent, Vec3::Constant(0.5));
    EXPECT_EQ(spec.world->obstacles[k].path.speed, 2.0);
    EXPECT_EQ(spec.world->obstacles[k].parameters.size(), 3u);
  }
}

TEST(Groups, IdsMustNotClashAndTheMotionMustBeANamedPath) {
  const auto found =
      diagnostics_of(scenario_world(
          kWeave + "  obstacles: [{id: 12, motion: straight, anchor: [0, 0, 1]}]\n"  // 17
                   "  groups:\n"                                                     // 18
                   "    - {motion: weave, count: 4, first_id: 10}\n"                 // 19
                   "    - {motion: straight, count: 1, first_id: 50}\n"              // 20
                   "    - {motion: weave, count: 200000, first_id: 60}\n"));         // 21
  expect_diagnostic(found, "world.groups[0].first_id", 19,
                    {"duplicate obstacle id 12 (first given at line 17)"});
  expect_diagnostic(found, "world.groups[1].motion", 20, {"not a path of world.motions"});
  expect_diagnostic(found, "world.groups[2].count", 21, {"out of range"});
}

TEST(Forest, KeysAreReadAndChecked) {
  const PipelineSpec spec = parse(scenario_world(
      "  forest: {count: 12, x: [10, 80], y: [-4, 4], width: {uniform: [0.3, 0.6]}, height: 3}\n"));
  ASSERT_TRUE(spec.world->forest.has_value());
  EXPECT_EQ(spec.world->forest->count, 12);
  EXPECT_EQ(spec.world->forest->x[1], 80.0);
  EXPECT_EQ(spec.world->forest->height.value(), 3.0);
  const auto found = diagnostics_of(
      scenario_world("  forest: {count: 20000, x: [5, 1], y: [0, 1], width: {normal: [1, 1]}}\n"));
  expect_diagnostic(found, "world.forest.count", kFirstScenarioLine, {"out of range"});
  expect_diagnostic(found, "world.forest.x", kFirstScenarioLine, {"low <= high"});
  expect_diagnostic(found, "world.forest.width", kFirstScenarioLine,
                    {"a normal draw cannot promise"});
}

TEST(Bounds, TheFloorIsAtZeroUnlessSaidOtherwise) {
  EXPECT_EQ(parse(scenario_world("  obstacles: []\n")).world->bounds.floor, 0.0);
  const PipelineSpec boxed =
      parse(scenario_world("  bounds: {floor: -1, min: [-5, -5, 0], max: [100, 5, 3]}\n"));
  EXPECT_EQ(boxed.world->bounds.floor, -1.0);
  EXPECT_FALSE(parse(scenario_world("  bounds: {floor: none}\n")).world->bounds.floor.has_value());
  EXPECT_EQ(*boxed.world->bounds.max, Vec3(100, 5, 3));
  expect_only_diagnostic(scenario_world("  bounds: {min: [0, 0, 0]}\n"), "world.bounds.min",
                         kFirstScenarioLine, {"needs both min and max"});
  expect_only_diagnostic(scenario_world("  bounds: {min: [0, 0, 0], max: [1, 0, 1]}\n"),
                         "world.bounds.max", kFirstScenarioLine, {"min < max on every axis"});
  expect_only_diagnostic(scenario_world("  bounds: {floor: nothing}\n"), "world.bounds.floor",
                         kFirstScenarioLine, {"a real (m) or none", "got \"nothing\""});
  expect_only_diagnostic(scenario_world("  bounds: {floor: 2e6}\n"), "world.bounds.floor",
                         kFirstScenarioLine, {"expected real in [-1000000, 1000000]"});
}

TEST(Bounds, AnAgentMustStartAndEndInsideThem) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 0.1], goal: [90, 0, 1], predictor: pof, planner: straight}\n"
      "world: {obstacles: []}\n",
      "agents[0]", 5, {"at its start [0, 0, 0.1]", "not above world.bounds.floor"});
  // Without a floor (open space) the same start is allowed.
  EXPECT_NO_THROW(parse(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [0, 0, 0.1], goal: [90, 0, 1], predictor: pof, planner: straight}\n"
      "world: {obstacles: [], bounds: {floor: none}}\n"));
}

const std::string kGeneratedAgents =
    "sensing: {plugin: sim_mocap}\n"
    "predictors: {pof: {plugin: kf_cv}}\n"
    "planners: {straight: {plugin: direct}}\n";

TEST(AgentGenerator, SwapsNAgentsOnACircleOrASphere) {
  const PipelineSpec circle =
      parse(kGeneratedAgents +
            "agents: {swap: circle, count: 6, formation_radius: 10, center: [0, 0, 1], name: cf,\n"
            "         predictor: pof, planner: straight, radius: 0.1}\n");
  ASSERT_EQ(circle.agents.size(), 6u);
  EXPECT_EQ(circle.agents[3].name, "cf3");
  EXPECT_LT((circle.agents[0].start - Vec3(10, 0, 1)).norm(), 1e-12);
  EXPECT_LT((circle.agents[0].goal - Vec3(-10, 0, 1)).norm(), 1e-12);
  EXPECT_EQ(circle.agents[5].radius, 0.1);
  const PipelineSpec sphere =
      parse(kGeneratedAgents +
            "agents: {swap: sphere, count: 32, formation_radius: 10, center: [0, 0, 11],\n"
            "         predictor: pof, planner: straight}\n");
  EXPECT_EQ(sphere.agents.size(), 32u);
  EXPECT_EQ(sphere.agents[31].name, "uav31");
}

TEST(AgentGenerator, MistakesAreNamed) {
  const auto found = diagnostics_of(kGeneratedAgents +
                                    "agents: {swap: ring, count: 2000, formation_radius: 10, "
                                    "predictor: pf, planner: straight}\n");
  expect_diagnostic(found, "agents.swap", 4, {"one of: circle, sphere"});
  expect_diagnostic(found, "agents.count", 4, {"out of range"});
}

TEST(PipelineOverride, SetsAnyKeyAsIfItWereWrittenInTheFile) {
  TempDirectory directory;
  const std::string path = directory.write(
      "p.yaml", kGeneratedAgents +
                    "world: {layout: {count: 2}}\n"
                    "agents: {swap: circle, count: 4, formation_radius: 5,\n"
                    "         center: [0, 0, 1], predictor: pof, planner: straight}\n");
  const SourceLocation bench{"bench.yaml", 3, 5, "sweep"};
  const PipelineSpec spec =
      load_pipeline(path, {{"agents.count", RawParam{false, {"8"}, {}}, bench},
                           {"agents.perception_range", RawParam{false, {"4"}, {}}, bench},
                           {"planners.straight.v_max", RawParam{false, {"3"}, {}}, bench},
                           {"world.layout.count", RawParam{false, {"7"}, {}}, bench}});
  EXPECT_EQ(spec.agents.size(), 8u);
  EXPECT_EQ(spec.agents[7].perception_range, 4.0);
  EXPECT_EQ(spec.planners[0].params.at("v_max").items, std::vector<std::string>{"3"});
  EXPECT_EQ(spec.world->layout->layout.count, 7);
}

TEST(PipelineOverride, EveryListElementOrOneByIndex) {
  TempDirectory directory;
  const std::string path = directory.write("p.yaml", config_testing::kMinimalPipeline +
                                                         "  - {name: uav1, start: [0, 4, 1], "
                                                         "goal: [90, 4, 1], predictor: pof, "
                                                         "planner: straight}\n");
  const SourceLocation bench{"bench.yaml", 2, 1, "sweep"};
  const PipelineSpec every = load_pipeline(path, {{"agents.radius", {false, {"0.3"}, {}}, bench}});
  EXPECT_EQ(every.agents[0].radius, 0.3);
  EXPECT_EQ(every.agents[1].radius, 0.3);
  const PipelineSpec one = load_pipeline(path, {{"agents[1].radius", {false, {"0.3"}, {}}, bench}});
  EXPECT_EQ(one.agents[0].radius, 0.15);
  EXPECT_EQ(one.agents[1].radius, 0.3);
}

TEST(PipelineOverride, APathThatLeadsNowhereOrAValueRefusedIsNamedAtTheOverride) {
  TempDirectory directory;
  const std::string path = directory.write("p.yaml", config_testing::kMinimalPipeline);
  const SourceLocation bench{"bench.yaml", 4, 3, "sweep"};
  try {
    load_pipeline(path, {{"planners.strait.v_max", {false, {"3"}, {}}, bench}});
    FAIL() << "a path through a missing instance was accepted";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("bench.yaml:4:3"), std::string::npos) << text;
    EXPECT_NE(text.find("planners has no 'strait'; it has: straight"), std::string::npos) << text;
  }
  try {
    load_pipeline(path, {{"agents.radius", {false, {"-1"}, {}}, bench}});
    FAIL() << "a negative radius was accepted";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("with agents.radius = -1, the pipeline"), std::string::npos) << text;
    EXPECT_NE(text.find("agents[0].radius: out of range"), std::string::npos) << text;
  }
  EXPECT_EQ(override_key_problem("agents[x].radius"),
            "'agents[x]' is not NAME[INDEX] with a whole index");
  EXPECT_EQ(override_key_problem("a..b"), "'' is not a key name (letters, digits, _ and -)");
}

}  // namespace
}  // namespace foresight
