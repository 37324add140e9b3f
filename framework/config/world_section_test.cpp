// The `world` section: layout and obstacle keys, the fields each motion needs, unique ids.
#include <gtest/gtest.h>

#include "config/config_test_support.hpp"
#include "config/pipeline_spec.hpp"

namespace foresight {
namespace {

using config_testing::diagnostics_of;
using config_testing::expect_diagnostic;
using config_testing::expect_only_diagnostic;
using config_testing::kMinimalPipeline;
using config_testing::TempDirectory;

// World lines appended after kMinimalPipeline (5 lines) and "world:" (line 6) start at line 7.
std::string with_world(const std::string& world_lines) {
  return kMinimalPipeline + "world:\n" + world_lines;
}
constexpr int kFirstWorldLine = 7;

TEST(Layout, MotionIsOneOfThePapersFourOrANamedOne) {
  expect_only_diagnostic(
      with_world("  layout: {motion: samples}\n"), "world.layout.motion", kFirstWorldLine,
      {"no motion named 'samples'", "the motions are straight, sinusoid, vertical_wave, trefoil"});
}

TEST(Layout, UnknownKeySuggestsTheClosest) {
  expect_only_diagnostic(with_world("  layout: {cont: 3}\n"), "world.layout.cont", kFirstWorldLine,
                         {"did you mean 'count'?", "known keys: count, motion"});
}

TEST(Layout, AgentMustNameAnAgent) {
  expect_only_diagnostic(with_world("  layout:\n    count: 3\n    agent: uav9\n"),
                         "world.layout.agent", kFirstWorldLine + 2,
                         {"'uav9' names no agent (did you mean 'uav0'?); agents: uav0"});
}

TEST(Layout, TheAgentsRouteMustHaveALength) {
  expect_only_diagnostic(
      "sensing: {plugin: sim_mocap}\n"
      "predictors: {pof: {plugin: kf_cv}}\n"
      "planners: {straight: {plugin: direct}}\n"
      "agents:\n"
      "  - {name: uav0, start: [1, 2, 3], goal: [1, 2, 3], predictor: pof, planner: straight}\n"
      "world: {layout: {count: 2}}\n",
      "agents[0]", 5, {"start and goal are the same point"});
}

TEST(Layout, LastFractionNotBeforeFirst) {
  expect_only_diagnostic(with_world("  layout: {first_fraction: 0.6, last_fraction: 0.4}\n"),
                         "world.layout.last_fraction", kFirstWorldLine,
                         {"must be at least first_fraction (0.6), got 0.4"});
}

// A bench sweeps one layout over the four motions, so its shape holds each motion's keys.
TEST(Layout, ShapeMaySetEveryMotionsKeys) {
  const PipelineSpec spec = config_testing::parse(with_world(
      "  layout:\n    motion: trefoil\n"
      "    shape: {trefoil_scale: 0.3, vertical_amplitude: 0.5, sinusoid_amplitude: 0.4}\n"));
  ASSERT_TRUE(spec.world);
  ASSERT_TRUE(spec.world->layout);
  const MotionShape& shape = spec.world->layout->layout.shape;
  EXPECT_DOUBLE_EQ(shape.trefoil_scale, 0.3);
  EXPECT_DOUBLE_EQ(shape.vertical_amplitude, 0.5);
  EXPECT_DOUBLE_EQ(shape.sinusoid_amplitude, 0.4);
  EXPECT_DOUBLE_EQ(shape.sinusoid_wavelength, MotionShape().sinusoid_wavelength);
}

TEST(Layout, ShapeKeysAreChecked) {
  expect_only_diagnostic(with_world("  layout:\n    shape: {vertical_amplitude: 0}\n"),
                         "world.layout.shape.vertical_amplitude", kFirstWorldLine + 1,
                         {"(0, 10000]"});
}

TEST(Layout, SizeIsFullEdgeLengthsEachPositive) {
  expect_only_diagnostic(with_world("  layout: {size: [0.3, 0, 0.3]}\n"), "world.layout.size",
                         kFirstWorldLine, {"each in (0, 10000]", "got [0.3, 0, 0.3]"});
}

TEST(Layout, CountIsANonNegativeInteger) {
  expect_only_diagnostic(with_world("  layout: {count: 2.5}\n"), "world.layout.count",
                         kFirstWorldLine, {"expected integer in [0, 100000]"});
}

TEST(Obstacles, AnalyticMotionsNeedAnAnchor) {
  expect_only_diagnostic(with_world("  obstacles:\n    - {id: 1, motion: vertical_wave}\n"),
                         "world.obstacles[0].anchor", kFirstWorldLine + 1,
                         {"missing required key 'anchor'", "vertical_wave"});
}

TEST(Obstacles, IdIsRequired) {
  expect_only_diagnostic(with_world("  obstacles:\n    - {anchor: [1, 2, 3]}\n"),
                         "world.obstacles[0].id", kFirstWorldLine + 1,
                         {"missing required key 'id'"});
}

TEST(Obstacles, SamplesNeedAFile) {
  expect_only_diagnostic(with_world("  obstacles:\n    - {id: 1, motion: samples}\n"),
                         "world.obstacles[0].file", kFirstWorldLine + 1,
                         {"missing required key 'file'", "t,x,y,z"});
}

TEST(Obstacles, SamplesFileMustExist) {
  expect_only_diagnostic(with_world("  obstacles:\n    - {id: 1, motion: samples, file: t.csv}\n"),
                         "world.obstacles[0].file", kFirstWorldLine + 1,
                         {"no such file: /configs/t.csv"});
}

TEST(Obstacles, SamplesFileIsResolvedAgainstThePipelineDirectory) {
  const TempDirectory directory;
  directory.write("truth/a.csv", "t,x,y,z\n");
  const std::string path = directory.write(
      "p.yaml", with_world("  obstacles:\n    - {id: 1, motion: samples, file: truth/a.csv}\n"));
  const PipelineSpec spec = load_pipeline(path);
  ASSERT_TRUE(spec.world);
  EXPECT_EQ(spec.world->obstacles.at(0).samples_file, (directory.path() / "truth/a.csv").string());
}

TEST(Obstacles, ExpressionsNeedAllThreeAxes) {
  const auto diagnostics =
      diagnostics_of(with_world("  obstacles:\n    - {id: 1, motion: expression, y: \"t\"}\n"));
  EXPECT_EQ(diagnostics.size(), 2u) << config_testing::all_messages(diagnostics);
  expect_diagnostic(diagnostics, "world.obstacles[0].x", kFirstWorldLine + 1,
                    {"missing required key 'x'", "muparser expression of t"});
  expect_diagnostic(diagnostics, "world.obstacles[0].z", kFirstWorldLine + 1,
                    {"missing required key 'z'"});
}

TEST(Obstacles, KeysThatDoNotApplyToTheMotionAreErrors) {
  expect_only_diagnostic(
      with_world("  obstacles:\n    - id: 1\n      anchor: [0, 0, 1]\n      file: a.csv\n"),
      "world.obstacles[0].file", kFirstWorldLine + 3,
      {"'file' does not apply to motion straight (it is for: samples)"});
}

TEST(Obstacles, ShapeKeysMustFitTheMotion) {
  expect_only_diagnostic(
      with_world("  obstacles:\n    - id: 1\n      motion: trefoil\n      anchor: [0, 0, 1]\n"
                 "      shape: {sinusoid_amplitude: 2}\n"),
      "world.obstacles[0].shape.sinusoid_amplitude", kFirstWorldLine + 4,
      {"'sinusoid_amplitude' does not apply to motion trefoil (it is for: sinusoid)"});
}

TEST(Obstacles, UnknownMotionListsTheSix) {
  expect_only_diagnostic(
      with_world("  obstacles:\n    - {id: 1, motion: circle}\n"), "world.obstacles[0].motion",
      kFirstWorldLine + 1,
      {"one of: straight, sinusoid, vertical_wave, trefoil, samples, expression"});
}

TEST(Obstacles, HeadingMustBeADirection) {
  expect_only_diagnostic(
      with_world("  obstacles:\n    - {id: 1, anchor: [0, 0, 1], heading: [0, 0, 0]}\n"),
      "world.obstacles[0].heading", kFirstWorldLine + 1, {"must not be [0, 0, 0]"});
}

TEST(Obstacles, SinusoidHeadingMustBeHorizontal) {
  expect_only_diagnostic(
      with_world("  obstacles:\n"
                 "    - {id: 1, motion: sinusoid, anchor: [0, 0, 1], heading: [1, 0, 1]}\n"),
      "world.obstacles[0].heading", kFirstWorldLine + 1, {"must have z = 0, got [1, 0, 1]"});
}

TEST(Obstacles, DuplicateIds) {
  expect_only_diagnostic(with_world("  obstacles:\n"
                                    "    - {id: 4, anchor: [0, 0, 1]}\n"
                                    "    - {id: 4, anchor: [0, 5, 1]}\n"),
                         "world.obstacles[1].id", kFirstWorldLine + 2,
                         {"duplicate obstacle id 4 (first given at line 8)"});
}

TEST(Obstacles, IdsMustNotCollideWithTheLayouts) {
  expect_only_diagnostic(with_world("  layout: {count: 5, first_id: 1}\n"
                                    "  obstacles:\n"
                                    "    - {id: 5, anchor: [0, 0, 1]}\n"
                                    "    - {id: 6, anchor: [0, 5, 1]}\n"),
                         "world.obstacles[0].id", kFirstWorldLine + 2,
                         {"duplicate obstacle id 5 (world.layout makes ids 1 to 5)"});
}

TEST(Obstacles, MustBeAList) {
  expect_only_diagnostic(with_world("  obstacles: {id: 1}\n"), "world.obstacles", kFirstWorldLine,
                         {"expected a list of obstacle mappings, got a mapping"});
}

TEST(StaticBoxes, NeedCenterAndPositiveSize) {
  const auto diagnostics =
      diagnostics_of(with_world("  static_boxes:\n"
                                "    - {center: [1, 2, 3]}\n"
                                "    - {center: [1, 2, 3], size: [1, -1, 1]}\n"));
  EXPECT_EQ(diagnostics.size(), 2u) << config_testing::all_messages(diagnostics);
  expect_diagnostic(diagnostics, "world.static_boxes[0].size", kFirstWorldLine + 1,
                    {"missing required key 'size'"});
  expect_diagnostic(diagnostics, "world.static_boxes[1].size", kFirstWorldLine + 2,
                    {"out of range", "each in (0, 10000]"});
}

}  // namespace
}  // namespace foresight
