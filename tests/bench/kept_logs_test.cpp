// bench --keep-logs end to end: each run keeps a run log for foresight view, results do not move,
// and the logs stop at their budget.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/bench_runner.hpp"
#include "config/bench_spec.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

/// 2 runs of the bench machinery tests' 30 m route: two algorithms on seed 1.
const std::string kKeptLogsBench =
    "pipeline: " + std::string(FORESIGHT_SOURCE_DIR) +
    "/tests/bench/configs/short_route.yaml\n"
    "algorithms: {MADER: {predictor: hold}, POF+MADER: {predictor: pof}}\n"
    "motions: [straight]\n"
    "speeds: [5]\n"
    "seeds: 1\n";

std::string text_of(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// How many rows of run.csv are of `record`.
std::size_t rows_of(const fs::path& run_csv, const std::string& record) {
  std::ifstream file(run_csv);
  std::size_t count = 0;
  for (std::string line; std::getline(file, line);) count += line.rfind(record + ",", 0) == 0;
  return count;
}

/// Checks that `log` holds what a replay needs and no more (truth every 0.05 s, that is every
/// 5 steps; no measurements); returns its bytes.
std::uint64_t replay_log_bytes(const fs::path& log) {
  EXPECT_TRUE(fs::exists(log / "run.csv")) << log;
  EXPECT_TRUE(fs::exists(log / "run_info.json"));
  EXPECT_TRUE(fs::exists(log / "summary.json"));
  EXPECT_EQ(rows_of(log / "run.csv", "measurement"), 0u);
  EXPECT_GT(rows_of(log / "run.csv", "candidate"), 0u);
  EXPECT_GT(rows_of(log / "run.csv", "forecast"), 0u);
  std::ifstream csv(log / "run.csv");
  std::string header, first, next;
  std::getline(csv, header);
  std::getline(csv, first);
  while (std::getline(csv, next) && next.rfind("agent,", 0) != 0) {
  }
  EXPECT_EQ(first.substr(0, 8), "agent,0,");
  EXPECT_NEAR(std::stod(next.substr(6)), 0.05, 1e-9) << next;
  std::uint64_t bytes = 0;
  for (const auto& file : fs::directory_iterator(log)) bytes += file.file_size();
  return bytes;
}

class KeptLogs : public ::testing::Test {
 protected:
  KeptLogs() {
    root_ = fs::temp_directory_path() /
            ("foresight_kept_logs_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    std::ofstream(root_ / "bench.yaml") << kKeptLogsBench;
    registry_.scan(plugin_search_path({}));
  }
  ~KeptLogs() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }

  BenchRunSummary run(const std::string& directory, bool keep_logs,
                      std::uint64_t budget = kDefaultLogBudgetBytes) {
    const BenchPlan plan(load_bench((root_ / "bench.yaml").string()));
    BenchRunOptions options;
    options.directory = (root_ / directory).string();
    options.jobs = 1;
    options.keep_logs = keep_logs;
    options.log_budget = budget;
    return run_bench(plan, registry_, options);
  }

  fs::path log_of(const std::string& directory, const std::string& algorithm, int seed) const {
    return root_ / directory / "logs" / algorithm / "straight" / "5ms" / "configured" /
           ("seed-" + std::to_string(seed));
  }

  fs::path root_;
  PluginRegistry registry_;
};

TEST_F(KeptLogs, EveryRunKeepsALogAndNoResultMoves) {
  const BenchRunSummary without = run("plain", false);
  const BenchRunSummary with = run("kept", true);
  EXPECT_EQ(with.ran, 2u);
  EXPECT_TRUE(with.warnings.empty());
  EXPECT_FALSE(fs::exists(root_ / "plain" / "logs" / "MADER"));
  EXPECT_EQ(without.kept_log_bytes, 0u);
  // The logs only watch: the tables are the same byte for byte.
  EXPECT_EQ(text_of(root_ / "plain" / "runs.csv"), text_of(root_ / "kept" / "runs.csv"));
  EXPECT_EQ(text_of(root_ / "plain" / "summary.csv"), text_of(root_ / "kept" / "summary.csv"));
  const std::uint64_t bytes = replay_log_bytes(log_of("kept", "MADER", 1)) +
                              replay_log_bytes(log_of("kept", "POF+MADER", 1));
  EXPECT_EQ(with.kept_log_bytes, bytes);
}

TEST_F(KeptLogs, TheBudgetStopsTheLogsOfLaterRuns) {
  const BenchRunSummary summary = run("small", true, 1);  // reached by the first log
  EXPECT_EQ(summary.ran, 2u);
  EXPECT_TRUE(fs::exists(log_of("small", "MADER", 1) / "run.csv"));  // the first run in order
  EXPECT_FALSE(fs::exists(log_of("small", "POF+MADER", 1) / "run.csv"));
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("1 of the 2 runs kept no log"), std::string::npos)
      << summary.warnings[0];
}

}  // namespace
}  // namespace foresight
