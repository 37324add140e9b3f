// The bench's results do not depend on the number of planning threads: a multi-agent bench gives
// the same runs.csv, summary tables and run logs, byte for byte, with 1, 2 and 4 threads.
//
// Its own executable (bench_threads_test, CTest label `threads`) because scripts/test.sh's
// ThreadSanitizer pass builds and runs only the tests that plan on several threads: this one
// needs the bench library and four plugins, not bench_command_test's fixture plugins.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench/bench_directory.hpp"
#include "bench/run_record.hpp"
#include "bench_test_support.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using bench_testing::read_csv;
using bench_testing::read_file;

/// Four agents swapping past obstacles, logged by run_log (mader, kf_cv, sim_mocap, run_log).
const std::string kSwarmPipeline =
    std::string(FORESIGHT_SOURCE_DIR) + "/tests/bench/configs/swarm_swap.yaml";

/// Every file of a results directory that must not depend on the machine, by relative path: the
/// tables and each run's log, but not the journal, timing.csv or the runs' timing.json.
std::map<std::string, std::string> machine_independent_files(const fs::path& directory) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name == "journal.jsonl" || name == "timing.csv" ||
        name == "timing.json" || name == "bench.json")
      continue;
    files[fs::relative(entry.path(), directory).string()] = read_file(entry.path());
  }
  return files;
}

// Under AddressSanitizer (10-20 times slower; there for memory errors on the same threaded paths)
// MADER alone with 1 and 2 threads: all six runs took 128 s under it. The normal pass and the
// ThreadSanitizer pass fly MADER and RMADER (whose delay check validates candidates on the loop's
// thread while other agents plan) with 1, 2 and 4 threads: under ThreadSanitizer the six runs take
// about 48 s of CPU (5 s in the normal pass).
#if defined(__SANITIZE_ADDRESS__)
const std::string kThreadAlgorithms = "{MADER: {planner: mader}}";
constexpr std::size_t kThreadAlgorithmCount = 1;
const std::vector<int> kThreadCounts = {1, 2};
#else
const std::string kThreadAlgorithms = "{MADER: {planner: mader}, RMADER: {planner: rmader}}";
constexpr std::size_t kThreadAlgorithmCount = 2;
const std::vector<int> kThreadCounts = {1, 2, 4};
#endif

class BenchThreads : public bench_testing::BenchFolder {
 protected:
  BenchThreads() : BenchFolder({}) {}
};

TEST_F(BenchThreads, RunsCsvAndRunLogsAreTheSameForOneTwoAndFourThreads) {
  const BenchPlan plan = plan_of("pipeline: " + kSwarmPipeline +
                                 "\nalgorithms: " + kThreadAlgorithms + "\nseeds: 1\n");
  std::map<int, std::map<std::string, std::string>> files;
  for (const int threads : kThreadCounts) {
    const std::string folder = "threads-" + std::to_string(threads);
    // Two run processes at once: the algorithms' runs overlap on CI's two cores (--jobs changes
    // no result; bench_command_test checks that).
    run(plan, folder, 2, {}, nullptr, nullptr, threads);
    // A run whose process died (a sanitizer report ends it) says why, with its stderr's tail.
    const std::vector<RunRecord> records =
        BenchDirectory::existing((root_ / folder).string()).records(nullptr);
    ASSERT_EQ(records.size(), kThreadAlgorithmCount) << threads << " threads";
    for (const RunRecord& record : records)
      EXPECT_EQ(std::string(run_status_name(record.status)), "completed")
          << record.algorithm << " with " << threads << " threads: " << record.detail;
    files[threads] = machine_independent_files(root_ / folder);
    const auto timing = read_csv(root_ / folder / "timing.csv");
    ASSERT_EQ(timing.size(), kThreadAlgorithmCount);
    EXPECT_EQ(timing.front().at("threads"), std::to_string(threads));
  }
  const auto& one = files[1];
  ASSERT_EQ(one.count("runs.csv"), 1U);
  std::size_t logs = 0;
  for (const auto& [path, text] : one) logs += fs::path(path).filename() == "run.csv" ? 1 : 0;
  EXPECT_EQ(logs, kThreadAlgorithmCount) << "a run log per run";
  const auto runs = read_csv(root_ / "threads-1" / "runs.csv");
  ASSERT_EQ(runs.size(), kThreadAlgorithmCount);
  for (const auto& row : runs) EXPECT_EQ(row.at("agents"), "4");
  for (const int threads : kThreadCounts) {
    if (threads == 1) continue;
    ASSERT_EQ(files[threads].size(), one.size()) << threads << " threads";
    for (const auto& [path, text] : one)
      EXPECT_TRUE(files[threads][path] == text)
          << path << " differs with " << threads << " threads";
  }
}

}  // namespace
}  // namespace foresight
