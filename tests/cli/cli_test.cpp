// The `foresight` program as a user runs it: commands, listing, exit codes, messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result foresight(const std::string& arguments) {
  const std::string command = std::string(FORESIGHT_PROGRAM) + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr)
    result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kSource = FORESIGHT_SOURCE_DIR;

TEST(Cli, ListsEveryBuiltInPluginWithItsVersionFromItsLibrary) {
  const Result result = foresight("plugins");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* name :
       {"kf_cv", "hold_last", "oracle", "direct", "sim_mocap", "replay", "run_log"}) {
    EXPECT_THAT(result.output,
                testing::ContainsRegex(std::string(" ") + name + " +[0-9]+\\.[0-9]+\\.[0-9]+ "))
        << name;
    EXPECT_THAT(result.output, HasSubstr(std::string("libforesight_") + name + ".so")) << name;
  }
  EXPECT_THAT(result.output, Not(HasSubstr("problem:")));
}

TEST(Cli, DescribesAPluginsParameters) {
  const Result result = foresight("plugins --describe kf_cv");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("predictor kf_cv"));
  EXPECT_THAT(result.output, HasSubstr("default"));
}

TEST(Cli, DescribeUnknownPluginSuggests) {
  const Result result = foresight("plugins --describe kf_vc");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_THAT(result.output, HasSubstr("did you mean 'kf_cv'?"));
}

TEST(Cli, PrintsVersionAndAbi) {
  const Result result = foresight("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output,
              testing::ContainsRegex("foresight [0-9]+\\.[0-9]+\\.[0-9]+ \\(plugin ABI [0-9]+\\)"));
}

TEST(Cli, ValidatesTheDefaultPipeline) {
  const Result result = foresight("validate " + kSource + "/configs/default.yaml");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("valid"));
}

TEST(Cli, ConfigurationErrorsExitWithThreeAndNameTheLine) {
  const Result result =
      foresight("validate " + kSource + "/tests/pipeline/configs/typo_plugin.yaml");
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_THAT(result.output, HasSubstr("typo_plugin.yaml:5"));
  EXPECT_THAT(result.output, HasSubstr("did you mean 'kf_cv'?"));
}

TEST(Cli, RunPrintsTheMetricsAndWritesTheRunLog) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_run";
  const Result result = foresight(
      "run " + kSource + "/tests/pipeline/configs/short_crossing.yaml --seed 2 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("(seed 2)"));
  EXPECT_THAT(result.output, HasSubstr("forecast accuracy"));
  EXPECT_THAT(result.output, HasSubstr("replan latency"));
  EXPECT_THAT(result.output, HasSubstr("thread CPU median"));
  // The referee's three causes have a column each.
  EXPECT_THAT(result.output, HasSubstr("obstacle     agent    bounds"));
  EXPECT_THAT(result.output, HasSubstr(out));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(foresight("").exit_code, 2);
  EXPECT_EQ(foresight("run").exit_code, 2);
  EXPECT_EQ(foresight("run /no/such/file.yaml").exit_code, 2);
  EXPECT_EQ(foresight("fly configs/default.yaml").exit_code, 2);
}

// The sweep bench of the command-line tests: 48 runs of milliseconds each (tests/cli/configs).
const std::string kSweepBench = kSource + "/tests/cli/configs/sweep_bench.yaml";

TEST(Cli, BenchRunsASweepAndPrintsTheTotals) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench";
  std::filesystem::remove_all(out);
  const Result result = foresight("bench " + kSweepBench + " --jobs 2 --out " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("48 runs (2 algorithms x 2 motions x 2 speeds x 2 noise x 3 seeds)"));
  EXPECT_THAT(result.output,
              HasSubstr("bench: 48/48 runs done (100%)"));  // plain lines: not a terminal
  EXPECT_THAT(result.output, testing::ContainsRegex(
                                 "POF vs HOLD: [-+][0-9.]+ points of success on 24 paired seeds"));
  for (const char* table : {"runs.csv", "timing.csv", "summary.csv", "summary.md", "pairs.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + table)) << table;
  const Result again = foresight("bench " + kSweepBench + " --out " + out);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("48 runs were already in"));
}

TEST(Cli, BenchMergeCombinesShards) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench_shards";
  std::filesystem::remove_all(out);
  for (const char* shard : {"1/2", "2/2"}) {
    const Result result = foresight("bench " + kSweepBench + " --shard " + shard + " --out " + out +
                                    "/" + std::string(shard).substr(0, 1));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_THAT(result.output, HasSubstr("24 runs"));
  }
  const Result merged = foresight("bench merge " + out + "/1 " + out + "/2 --out " + out + "/all");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("merged 48 runs of 48 from 2 directories"));
}

TEST(Cli, BenchMistakesExitWithTheirCodes) {
  EXPECT_EQ(foresight("bench").exit_code, 2);
  const Result shard = foresight("bench " + kSource + "/configs/bench/smoke.yaml --shard 3/2");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_THAT(shard.output, HasSubstr("--shard takes k/N with 1 <= k <= N"));
  const Result slurm = foresight("bench " + kSource + "/configs/bench/smoke.yaml --shard slurm");
  EXPECT_EQ(slurm.exit_code, 2);
  EXPECT_THAT(slurm.output, HasSubstr("SLURM_ARRAY_TASK_ID"));
  const Result pipeline = foresight("bench " + kSource + "/configs/default.yaml");
  EXPECT_EQ(pipeline.exit_code, 3);
  EXPECT_THAT(pipeline.output, HasSubstr("default.yaml:8:1: seed: unknown key 'seed'"));
  EXPECT_EQ(foresight("bench merge /no/such/directory").exit_code, 2);
  const Result not_results = foresight("bench merge " + kSource + "/configs");
  EXPECT_EQ(not_results.exit_code, 3);
  EXPECT_THAT(not_results.output, HasSubstr("is not a bench results directory"));
}

TEST(Cli, CtrlCStopsABenchAndKeepsItsFinishedRuns) {
  const std::string out = std::string(FORESIGHT_BINARY_DIR) + "/tests/cli_bench_interrupted";
  std::filesystem::remove_all(out);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bench = kSource + "/configs/bench/smoke.yaml";
    execl(FORESIGHT_PROGRAM, FORESIGHT_PROGRAM, "bench", bench.c_str(), "--jobs", "1", "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto journal_lines = [&out] {
    std::ifstream journal(out + "/journal.jsonl");
    std::string line;
    int lines = 0;
    while (std::getline(journal, line)) ++lines;
    return lines;
  };
  int status = 0;
  bool exited = false;  // before it was stopped: the test fails below instead of waiting forever
  while (journal_lines() < 3 && !exited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited) << "the bench ended before it could be interrupted";
  kill(pid, SIGINT);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream runs(out + "/runs.csv");
  std::string line;
  int rows = -1;  // the header
  while (std::getline(runs, line)) ++rows;
  EXPECT_EQ(rows, journal_lines());
  EXPECT_LT(rows, 48);
}

}  // namespace
