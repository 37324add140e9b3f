#include "bench/kept_logs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace foresight {
namespace {

namespace fs = std::filesystem;

PipelineSpec pipeline_stepping(double step) {
  PipelineSpec pipeline;
  pipeline.clock.step = step;
  return pipeline;
}

TEST(KeptLog, AddsARunLogWithWhatAReplayNeeds) {
  const PipelineSpec pipeline = with_kept_log(pipeline_stepping(0.01), "bench.yaml");
  ASSERT_EQ(pipeline.outputs.size(), 1u);
  const PluginInstanceSpec& log = pipeline.outputs[0];
  EXPECT_EQ(log.plugin, "run_log");
  EXPECT_EQ(log.instance, "kept_log");
  EXPECT_EQ(log.params.at("truth_every").items, std::vector<std::string>{"5"});  // 0.05 s
  EXPECT_EQ(log.params.at("measurements").items, std::vector<std::string>{"false"});
  EXPECT_EQ(log.params.at("candidates").items, std::vector<std::string>{"all"});
  EXPECT_EQ(log.where.file, "bench.yaml");
  EXPECT_EQ(kept_log_params(0.1, "b").at("truth_every").items, std::vector<std::string>{"1"});
  EXPECT_EQ(kept_log_params(0.002, "b").at("truth_every").items, std::vector<std::string>{"25"});
}

TEST(KeptLog, APipelineWithItsOwnRunLogKeepsIt) {
  PipelineSpec pipeline = pipeline_stepping(0.01);
  PluginInstanceSpec own;
  own.instance = "log";
  own.plugin = "run_log";
  pipeline.outputs.push_back(own);
  const PipelineSpec kept = with_kept_log(pipeline, "bench.yaml");
  ASSERT_EQ(kept.outputs.size(), 1u);
  EXPECT_EQ(kept.outputs[0].instance, "log");
}

TEST(KeptLog, DirectoryBytesCountsRegularFilesBelow) {
  const fs::path root =
      fs::temp_directory_path() / ("foresight_kept_logs_bytes_" + std::to_string(::getpid()));
  fs::remove_all(root);
  EXPECT_EQ(directory_bytes(root.string()), 0u);  // absent
  fs::create_directories(root / "a" / "b");
  std::ofstream(root / "x") << "12345";
  std::ofstream(root / "a" / "b" / "y") << "123";
  EXPECT_EQ(directory_bytes(root.string()), 8u);
  fs::remove_all(root);
}

TEST(LogBudget, HasRoomUntilTheBytesReachIt) {
  LogBudget budget(100, 40);
  EXPECT_TRUE(budget.has_room());
  budget.add(59);
  EXPECT_TRUE(budget.has_room());
  budget.add(1);
  EXPECT_FALSE(budget.has_room());
  EXPECT_EQ(budget.used(), 100u);
}

}  // namespace
}  // namespace foresight
