#include "bench/process_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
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

/// Whether process `pid` is still there (a zombie, dead but not yet reaped, counts as gone).
bool is_running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const std::size_t after_name = text.rfind(')');
  return after_name != std::string::npos && after_name + 2 < text.size() &&
         text[after_name + 2] != 'Z' && text[after_name + 2] != 'X';
}

TEST(ProcessPool, AJobDiesWithItsParentKilledBySigkill) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {  // a bench parent whose one job reports its pid, then hangs
    ::close(pipe_fds[0]);
    ProcessPoolOptions options;
    options.time_limit = 100.0;
    run_in_processes(
        {0},
        [&](std::uint64_t) -> std::string {
          const pid_t job = ::getpid();
          (void)!::write(pipe_fds[1], &job, sizeof job);
          for (;;) ::pause();
        },
        [](const JobResult&) {}, options);
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  pid_t job = 0;
  ASSERT_EQ(::read(pipe_fds[0], &job, sizeof job), static_cast<ssize_t>(sizeof job));
  ::close(pipe_fds[0]);
  ASSERT_TRUE(is_running(job));
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  bool gone = false;  // the kernel delivers the job's SIGKILL as its parent exits
  for (int i = 0; i < 500 && !gone; ++i) {
    gone = !is_running(job);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "job " << job << " outlived its parent";
  if (!gone) ::kill(job, SIGKILL);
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
