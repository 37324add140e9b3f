#include "view/pipeline_layers.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace foresight {
namespace {

namespace fs = std::filesystem;

class PipelineLayersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() /
            ("foresight_pipeline_layers_test_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(root_);
    fs::create_directories(root_ / "configs");
    fs::create_directories(root_ / "out" / "run" / "seed-1");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path root_;
};

constexpr const char* kPipeline = R"(seed: 1
clock: {mode: sim, step: 0.01, max_duration: 10}
world:
  static_boxes:
    - {center: [10, 3, 1], size: [1, 2, 2]}
sensing: {plugin: sim_mocap}
predictors:
  pof: {plugin: kf_cv}
planners:
  open: {plugin: mader}
  arena: {plugin: mader, workspace_min: [-3, -2, 0], workspace_max: [3, 2, 2.5]}
agents:
  - {name: uav0, start: [0, 0, 1], goal: [5, 0, 1], perception_range: 6.5, predictor: pof, planner: open}
  - {name: uav1, start: [0, 1, 1], goal: [5, 1, 1], predictor: pof, planner: open}
)";

RecordedRun run_with_planners(const std::string& first, const std::string& second) {
  RecordedRun run;
  run.agents.resize(2);
  run.agents[0].name = "uav0";
  run.agents[0].planner = first;
  run.agents[1].name = "uav1";
  run.agents[1].planner = second;
  return run;
}

TEST_F(PipelineLayersTest, ReadsPerceptionStaticBoxesAndTheArenaOfThePlannersFlown) {
  const std::string path = (root_ / "configs" / "p.yaml").string();
  std::ofstream(path) << kPipeline;
  // A bench may have swapped the planner: the arena is that of the instance the run flew.
  const PipelineLayers layers = pipeline_layers(run_with_planners("arena", "arena"), path);
  EXPECT_EQ(layers.note, "");
  EXPECT_EQ(layers.perception_ranges.at("uav0"), 6.5);
  EXPECT_EQ(layers.perception_ranges.at("uav1"), 10.0);  // the default
  ASSERT_EQ(layers.static_boxes.size(), 1u);
  EXPECT_EQ(layers.static_boxes[0].half_extent, Vec3(0.5, 1, 1));
  ASSERT_EQ(layers.arenas.size(), 1u);  // listed once for the two agents
  EXPECT_EQ(layers.arenas[0].center, Vec3(0, 0, 1.25));
  EXPECT_EQ(layers.arenas[0].half_extent, Vec3(3, 2, 1.25));
  EXPECT_TRUE(pipeline_layers(run_with_planners("open", "open"), path).arenas.empty());
}

TEST_F(PipelineLayersTest, AMissingOrBrokenFileGivesANoteNotAnError) {
  const PipelineLayers missing = pipeline_layers(RecordedRun{}, (root_ / "gone.yaml").string());
  EXPECT_NE(missing.note.find("is not there (give it with --config)"), std::string::npos);
  const std::string broken = (root_ / "broken.yaml").string();
  std::ofstream(broken) << "agents: [\n";
  const PipelineLayers unreadable = pipeline_layers(RecordedRun{}, broken);
  EXPECT_NE(unreadable.note.find("cannot be read now"), std::string::npos) << unreadable.note;
  EXPECT_TRUE(unreadable.perception_ranges.empty());
}

TEST_F(PipelineLayersTest, FindsTheLoggedFileAboveTheRunDirectory) {
  std::ofstream(root_ / "configs" / "p.yaml") << kPipeline;
  const std::string run = (root_ / "out" / "run" / "seed-1").string();
  EXPECT_EQ(fs::path(locate_pipeline_file("configs/p.yaml", run)), root_ / "configs" / "p.yaml");
  EXPECT_EQ(locate_pipeline_file("configs/none.yaml", run), "configs/none.yaml");
  EXPECT_EQ(locate_pipeline_file("", run), "");
}

}  // namespace
}  // namespace foresight
