#include "bench/bench_plan.hpp"

#include <gtest/gtest.h>

#include <set>

#include "config/config_test_support.hpp"

namespace foresight {
namespace {

using config_testing::TempDirectory;

const std::string kLayoutPipeline =
    "world: {layout: {count: 2, motion: straight, speed: 2.0}}\n"
    "sensing: {plugin: sim_mocap, noise: none}\n"
    "predictors: {hold: {plugin: hold_last}, pof: {plugin: kf_cv}}\n"
    "planners: {mader: {plugin: mader}, direct: {plugin: direct}}\n"
    "agents:\n"
    "  - {name: uav0, start: [0, 0, 1], goal: [90, 0, 1], predictor: hold, planner: direct}\n"
    "  - {name: uav1, start: [0, 4, 1], goal: [90, 4, 1], predictor: hold, planner: direct}\n";

class BenchPlanTest : public ::testing::Test {
 protected:
  BenchPlanTest() { directory_.write("base.yaml", kLayoutPipeline); }
  BenchPlan plan(const std::string& bench) const {
    return BenchPlan(parse_bench(bench, "bench.yaml", directory_.path().string()));
  }
  TempDirectory directory_;
};

const std::string kBench =
    "pipeline: base.yaml\n"
    "algorithms: {MADER: {predictor: hold, planner: mader}, POF+MADER: {predictor: pof, planner: "
    "mader}}\n"
    "motions: [sinusoid, trefoil]\n"
    "speeds: [1, 5, 10]\n"
    "noise: [{name: quiet, noise: none}, {name: loud, noise: isotropic, sigma: 0.5}]\n"
    "seeds: {first: 3, count: 4}\n";

TEST_F(BenchPlanTest, RunsComeInCanonicalOrderWithTheAlgorithmsOfASeedSideBySide) {
  const BenchPlan bench = plan(kBench);
  const BenchAxes& axes = bench.axes();
  ASSERT_EQ(axes.run_count(), 2U * 2 * 3 * 2 * 4);
  const std::vector<BenchRun> runs = bench.runs();
  ASSERT_EQ(runs.size(), axes.run_count());
  EXPECT_EQ(describe_run(axes, runs[0]), "MADER / sinusoid / 1 m/s / quiet / seed 3");
  EXPECT_EQ(describe_run(axes, runs[1]), "POF+MADER / sinusoid / 1 m/s / quiet / seed 3");
  EXPECT_EQ(describe_run(axes, runs[2]), "MADER / sinusoid / 1 m/s / quiet / seed 4");
  EXPECT_EQ(describe_run(axes, runs.back()), "POF+MADER / trefoil / 10 m/s / loud / seed 6");
  for (const BenchRun& run : runs) {
    EXPECT_EQ(canonical_index(axes, run), run.index);
    const BenchRun found =
        locate_run(axes, axes.algorithms[run.algorithm], axes.motions[run.motion],
                   axes.speeds[run.speed], axes.noises[run.noise], run.seed);
    EXPECT_EQ(found.index, run.index);
  }
}

TEST_F(BenchPlanTest, ShardsPartitionTheRuns) {
  const BenchPlan bench = plan(kBench);
  std::set<std::uint64_t> seen;
  for (std::uint64_t k = 1; k <= 5; ++k)
    for (const BenchRun& run : bench.runs(Shard{k, 5}))
      EXPECT_TRUE(seen.insert(run.index).second) << run.index;
  EXPECT_EQ(seen.size(), bench.axes().run_count());
}

TEST_F(BenchPlanTest, ARunsPipelineCarriesItsAlgorithmMotionSpeedNoiseAndSeed) {
  const BenchPlan bench = plan(kBench);
  const BenchRun run = locate_run(bench.axes(), "POF+MADER", "trefoil", 5.0, "loud", 5);
  const PipelineSpec pipeline = bench.pipeline_for(run);
  EXPECT_EQ(pipeline.seed, 5U);
  for (const AgentSpec& agent : pipeline.agents) {
    EXPECT_EQ(agent.predictor, "pof");
    EXPECT_EQ(agent.planner, "mader");
  }
  EXPECT_EQ(pipeline.world->layout->layout.motion, MotionKind::trefoil);
  EXPECT_DOUBLE_EQ(pipeline.world->layout->layout.speed, 5.0);
  EXPECT_EQ(pipeline.sensing.params.at("noise").items, std::vector<std::string>{"isotropic"});
  EXPECT_EQ(pipeline.sensing.params.at("sigma").items, std::vector<std::string>{"0.5"});
  EXPECT_EQ(bench.output_directory(run, "/r"), "/r/logs/POF+MADER/trefoil/5ms/loud/seed-5");
}

TEST_F(BenchPlanTest, AxesLeftOutTakeThePipelinesOwnValues) {
  const BenchPlan bench = plan("pipeline: base.yaml\nalgorithms: {A: }\nseeds: 2\n");
  EXPECT_EQ(bench.axes().motions, std::vector<std::string>{"straight"});
  EXPECT_EQ(bench.axes().speeds, std::vector<double>{2.0});
  EXPECT_EQ(bench.axes().noises, std::vector<std::string>{"configured"});
  EXPECT_EQ(bench.pipeline_for(bench.runs()[0]).agents[0].predictor, "hold");
}

TEST_F(BenchPlanTest, InstancesThePipelineLacksAreNamedWithTheOnesItHas) {
  try {
    plan("pipeline: base.yaml\nalgorithms:\n  A: {predictor: imm}\n");
    FAIL() << "an unknown predictor instance was accepted";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("bench.yaml:3:3"), std::string::npos) << text;
    EXPECT_NE(text.find("predictor 'imm' is not an instance of"), std::string::npos) << text;
    EXPECT_NE(text.find("its predictors: hold, pof"), std::string::npos) << text;
  }
}

TEST_F(BenchPlanTest, SweepingTheMotionNeedsALayout) {
  directory_.write("no_layout.yaml", config_testing::kMinimalPipeline);
  try {
    plan("pipeline: no_layout.yaml\nalgorithms: {A: }\nmotions: [straight]\n");
    FAIL() << "a motion sweep over a pipeline without a layout was accepted";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("has no world.layout"), std::string::npos)
        << error.what();
  }
}

TEST_F(BenchPlanTest, ASweepIsTheOutermostAxisWithAPipelinePerPoint) {
  const BenchPlan bench = plan(
      "pipeline: base.yaml\n"
      "algorithms: {A: {predictor: hold}, B: {predictor: pof}}\n"
      "sweep: {agents.perception_range: [4, 8], world.layout.count: [1, 3, 5]}\n"
      "seeds: 2\n");
  const BenchAxes& axes = bench.axes();
  EXPECT_EQ(axes.sweep_keys,
            (std::vector<std::string>{"agents.perception_range", "world.layout.count"}));
  ASSERT_EQ(axes.sweep_points.size(), 6u);
  EXPECT_EQ(axes.sweep_points[1], (std::vector<std::string>{"4", "3"}));
  EXPECT_EQ(axes.sweep_points[3], (std::vector<std::string>{"8", "1"}));
  ASSERT_EQ(axes.run_count(), 6u * 2 * 2);
  const std::vector<BenchRun> runs = bench.runs();
  EXPECT_EQ(describe_run(axes, runs[0]),
            "A / straight / 2 m/s / configured / seed 1 / agents.perception_range=4, "
            "world.layout.count=1");
  EXPECT_EQ(runs[4].sweep, 1u);  // 2 algorithms x 2 seeds a point
  for (const BenchRun& run : runs) {
    EXPECT_EQ(canonical_index(axes, run), run.index);
    EXPECT_EQ(locate_run(axes, axes.algorithms[run.algorithm], axes.motions[run.motion],
                         axes.speeds[run.speed], axes.noises[run.noise], run.seed,
                         axes.sweep_points[run.sweep])
                  .index,
              run.index);
    const PipelineSpec pipeline = bench.pipeline_for(run);
    const std::vector<std::string>& point = axes.sweep_points[run.sweep];
    EXPECT_EQ(pipeline.agents[1].perception_range, std::stod(point[0]));
    EXPECT_EQ(pipeline.world->layout->layout.count, std::stoi(point[1]));
  }
  EXPECT_EQ(bench.output_directory(runs[0], "/r"),
            "/r/logs/A/straight/2ms/configured/agents.perception_range=4,_world.layout.count=1/"
            "seed-1");
}

TEST_F(BenchPlanTest, ASweepValueThePipelineRefusesIsNamedInTheBench) {
  try {
    plan("pipeline: base.yaml\nalgorithms: {A: }\nsweep:\n  agents.radius: [0.2, -1]\n");
    FAIL() << "a negative radius was swept";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("bench.yaml:4:3"), std::string::npos) << text;
    EXPECT_NE(text.find("with agents.radius = -1"), std::string::npos) << text;
  }
}

TEST_F(BenchPlanTest, AMotionSweepMayNameThePipelinesOwnMotions) {
  directory_.write("named.yaml",
                   "world:\n"
                   "  layout: {count: 2, motion: straight}\n"
                   "  motions:\n"
                   "    loop: {motion: expression, x: \"cos(t)\", y: \"sin(t)\", z: \"0\"}\n"
                   "    aside: {motion: straight, lateral_offset: 1}\n" +
                       kLayoutPipeline.substr(kLayoutPipeline.find("sensing")));
  const BenchPlan bench =
      plan("pipeline: named.yaml\nalgorithms: {A: }\nmotions: [straight, loop, aside]\n");
  EXPECT_EQ(bench.axes().motions, (std::vector<std::string>{"straight", "loop", "aside"}));
  const PipelineSpec loop =
      bench.pipeline_for(locate_run(bench.axes(), "A", "loop", 5.0, "configured", 1));
  EXPECT_EQ(loop.world->layout->layout.motion, MotionKind::expression);
  const PipelineSpec aside =
      bench.pipeline_for(locate_run(bench.axes(), "A", "aside", 5.0, "configured", 1));
  EXPECT_EQ(aside.world->layout->layout.motion, MotionKind::straight);
  EXPECT_EQ(aside.world->layout->layout.lateral_offset.value(), 1.0);
  try {
    plan("pipeline: named.yaml\nalgorithms: {A: }\nmotions: [lop]\n");
    FAIL() << "an unknown motion was accepted";
  } catch (const ConfigError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("motion 'lop' is neither"), std::string::npos) << text;
    EXPECT_NE(text.find("did you mean 'loop'"), std::string::npos) << text;
  }
}

TEST_F(BenchPlanTest, TheFingerprintFollowsTheFilesContents) {
  const std::string before = plan(kBench).fingerprint();
  EXPECT_EQ(plan(kBench).fingerprint(), before);
  directory_.write("base.yaml", kLayoutPipeline + "# edited\n");
  EXPECT_NE(plan(kBench).fingerprint(), before);
}

TEST(ParseShard, AcceptsKOfNAndRefusesTheRest) {
  EXPECT_EQ(parse_shard("2/4").number, 2U);
  EXPECT_EQ(parse_shard("2/4").count, 4U);
  for (const char* bad : {"0/4", "5/4", "2", "a/4", "2/", "-1/4", "2/4x", "1/0"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace foresight
