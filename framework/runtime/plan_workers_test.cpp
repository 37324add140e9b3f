// PlanWorkers: jobs run (on the caller's thread with one thread, on workers otherwise), finish()
// waits for its slot's job only and rethrows what it threw, a job nobody has taken yet runs on
// the thread that asks for it, and that thread runs queued jobs while it waits for a worker.
#include "runtime/plan_workers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace foresight {
namespace {

using ::testing::HasSubstr;

TEST(PlanWorkers, WithOneThreadAJobRunsOnTheCallersThreadBeforeStartReturns) {
  PlanWorkers workers(1, 2);
  std::thread::id ran_on;
  workers.start(1, [&ran_on] { ran_on = std::this_thread::get_id(); });
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  workers.finish(1);
  workers.finish(0);  // never started: nothing to wait for
}

TEST(PlanWorkers, EveryJobRunsOnceAndFinishGivesItsResult) {
  for (const int threads : {1, 2, 4}) {
    PlanWorkers workers(threads, 16);
    std::vector<long> results(16, 0);
    for (int round = 0; round < 20; ++round) {
      for (std::size_t slot = 0; slot < results.size(); ++slot)
        workers.start(slot, [&results, slot, round] {
          long sum = 0;
          for (long k = 0; k < 2000; ++k) sum += k % static_cast<long>(slot + 2);
          results[slot] = sum + round;
        });
      for (std::size_t slot = 0; slot < results.size(); ++slot) {
        workers.finish(slot);
        long expected = 0;
        for (long k = 0; k < 2000; ++k) expected += k % static_cast<long>(slot + 2);
        EXPECT_EQ(results[slot], expected + round) << threads << " threads, slot " << slot;
      }
    }
  }
}

TEST(PlanWorkers, FinishRethrowsWhatTheJobThrewAndTheSlotCanBeUsedAgain) {
  for (const int threads : {1, 3}) {
    PlanWorkers workers(threads, 1);
    workers.start(0, [] { throw std::runtime_error("plan went wrong"); });
    try {
      workers.finish(0);
      ADD_FAILURE() << "finish() did not rethrow";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "plan went wrong");
    }
    bool ran = false;
    workers.start(0, [&ran] { ran = true; });
    workers.finish(0);
    EXPECT_TRUE(ran);
  }
}

TEST(PlanWorkers, AJobNoWorkerHasTakenRunsOnTheThreadThatFinishesIt) {
  PlanWorkers workers(2, 2);
  std::atomic<bool> release{false};
  std::atomic<bool> blocking{false};
  workers.start(0, [&] {  // keeps the only worker busy
    blocking = true;
    while (!release) std::this_thread::yield();
  });
  while (!blocking) std::this_thread::yield();
  std::thread::id ran_on;
  workers.start(1, [&ran_on] { ran_on = std::this_thread::get_id(); });
  workers.finish(1);
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  release = true;
  workers.finish(0);
}

// The only worker runs job 0, which waits (at most 10 s) for job 1 to have run: finish(0) must
// run job 1, queued behind it, on the caller's thread rather than wait for the worker.
TEST(PlanWorkers, WhileAWorkerRunsTheAwaitedJobTheCallerRunsTheQueuedOnes) {
  PlanWorkers workers(2, 2);
  std::atomic<bool> blocking{false};
  std::atomic<bool> second_ran{false};
  bool saw_second = false;
  workers.start(0, [&] {
    blocking = true;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!second_ran && std::chrono::steady_clock::now() < give_up) std::this_thread::yield();
    saw_second = second_ran;
  });
  while (!blocking) std::this_thread::yield();
  std::thread::id ran_on;
  workers.start(1, [&] {
    ran_on = std::this_thread::get_id();
    second_ran = true;
  });
  workers.finish(0);
  EXPECT_TRUE(saw_second) << "job 1 waited for the worker";
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  workers.finish(1);
}

TEST(PlanWorkers, AThreadCountOutsideItsRangeIsRefusedNamingIt) {
  for (const int threads : {0, -1, PlanWorkers::kMaxThreads + 1}) {
    try {
      PlanWorkers workers(threads, 1);
      ADD_FAILURE() << threads << " threads accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_THAT(error.what(), HasSubstr("1 to 256, got " + std::to_string(threads)));
    }
  }
}

TEST(PlanWorkers, StartingASlotThatHasAJobInFlightIsAProgrammingError) {
  PlanWorkers workers(1, 1);
  workers.start(0, [] {});
  EXPECT_THROW(workers.start(0, [] {}), std::logic_error);
  workers.finish(0);
}

}  // namespace
}  // namespace foresight
