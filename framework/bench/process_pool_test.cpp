#include "bench/process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <stdexcept>
#include <thread>

namespace foresight {
namespace {

/// Job ids choose what the job does: 1 crashes, 2 hangs, 3 throws, others return their id.
std::string scripted_job(std::uint64_t job) {
  if (job == 1) ::raise(SIGKILL);
  if (job == 2) std::this_thread::sleep_for(std::chrono::seconds(60));
  if (job == 3) throw std::runtime_error("the job failed on purpose");
  return "result " + std::to_string(job);
}

std::map<std::uint64_t, JobResult> run_all(const std::vector<std::uint64_t>& jobs, int parallel,
                                           double time_limit,
                                           const std::atomic<bool>* stop = nullptr) {
  std::map<std::uint64_t, JobResult> results;
  ProcessPoolOptions options;
  options.jobs = parallel;
  options.time_limit = time_limit;
  options.stop = stop;
  run_in_processes(
      jobs, scripted_job, [&](const JobResult& result) { results[result.job] = result; }, options);
  return results;
}

TEST(ProcessPool, EveryJobEndsOnceWithItsOwnEnding) {
  const auto results = run_all({0, 1, 2, 3, 4, 5}, 2, 1.0);
  ASSERT_EQ(results.size(), 6U);
  EXPECT_EQ(results.at(0).ending, JobResult::Ending::finished);
  EXPECT_EQ(results.at(0).output, "result 0");
  EXPECT_EQ(results.at(5).output, "result 5");
  EXPECT_EQ(results.at(1).ending, JobResult::Ending::crashed);
  EXPECT_NE(results.at(1).detail.find("signal 9"), std::string::npos) << results.at(1).detail;
  EXPECT_EQ(results.at(2).ending, JobResult::Ending::overran);
  EXPECT_GE(results.at(2).wall_seconds, 1.0);
  EXPECT_EQ(results.at(3).ending, JobResult::Ending::crashed);
  EXPECT_NE(results.at(3).detail.find("the job failed on purpose"), std::string::npos)
      << results.at(3).detail;
}

TEST(ProcessPool, OneJobAtATimeGivesTheSameResults) {
  const auto parallel = run_all({0, 4, 5, 6}, 3, 10.0);
  const auto serial = run_all({0, 4, 5, 6}, 1, 10.0);
  for (const auto& [job, result] : parallel) EXPECT_EQ(serial.at(job).output, result.output);
}

TEST(ProcessPool, StoppingKillsTheRunningJobsAndReportsNoneOfThem) {
  std::atomic<bool> stop{false};
  std::map<std::uint64_t, JobResult> results;
  ProcessPoolOptions options;
  options.jobs = 2;
  options.time_limit = 100.0;
  options.stop = &stop;
  const bool finished = run_in_processes(
      {0, 2, 2, 4}, scripted_job,
      [&](const JobResult& result) {
        results[result.job] = result;
        stop = true;  // as Ctrl-C would, once the first job is in
      },
      options);
  EXPECT_FALSE(finished);
  ASSERT_EQ(results.size(), 1U);
  EXPECT_EQ(results.begin()->first, 0U);  // the hanging jobs were killed, not waited for
}

TEST(ProcessPool, BadOptionsAreRefused) {
  ProcessPoolOptions options;
  options.jobs = 0;
  EXPECT_THROW(run_in_processes(
                   {0}, scripted_job, [](const JobResult&) {}, options),
               std::invalid_argument);
  options.jobs = 1;
  options.time_limit = 0.0;
  EXPECT_THROW(run_in_processes(
                   {0}, scripted_job, [](const JobResult&) {}, options),
               std::invalid_argument);
}

}  // namespace
}  // namespace foresight
