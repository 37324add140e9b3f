// PlanWorkers: the threads on which the run loop's plan() calls run, so that agents whose plans
// are in flight at the same time plan at once while the loop goes on with its steps.
//
// The run loop hands over one job per agent (start()) and takes its outcome back at a fixed
// point of its schedule (finish(): when the plan is to be committed). A job computes from what
// it was handed only, so what every agent sees, and so every result of the run, is fixed by the
// schedule and not by which thread ran a job or when it ended: the thread count changes how long
// a run takes, nothing else.
//
// With one thread there are no workers: start() runs the job at once, on the caller's thread.
// With N > 1 there are N - 1 workers, which take jobs in the order they were started; finish() on
// a job that no worker has taken yet runs it on the caller's thread, and finish() on a job a
// worker is running runs the jobs queued behind it meanwhile: at most N threads compute at once,
// the caller's among them, and the caller never waits idle while a job is queued. (The run loop
// takes plans back oldest first, which the workers took first: without the help, its thread
// waited on the worker and two threads planned 1.1 times as fast as one at 32 agents.)
//
// The pool is written over std::thread, std::mutex and std::condition_variable rather than on
// TBB: Debian's TBB is not built for ThreadSanitizer, which then takes every hand-over of a task
// for a data race and would hide the races the multi-agent tests run it to find.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace foresight {

class PlanWorkers {
 public:
  static constexpr int kMaxThreads = 256;

  /// `threads` in [1, kMaxThreads] (std::invalid_argument otherwise, naming the value); `slots`
  /// jobs may be in flight at once, one per slot (the run loop's agents).
  PlanWorkers(int threads, std::size_t slots);
  /// Lets running jobs end, drops queued ones and joins the workers.
  ~PlanWorkers();
  PlanWorkers(const PlanWorkers&) = delete;
  PlanWorkers& operator=(const PlanWorkers&) = delete;

  int threads() const { return threads_; }

  /// Starts `job` in `slot`, which must have none in flight (std::logic_error otherwise). With one
  /// thread the job runs before start() returns.
  void start(std::size_t slot, std::function<void()> job);

  /// Returns once the job of `slot` has run (at once when the slot has none in flight), running
  /// queued jobs of other slots while a worker runs it; rethrows what the job threw (what the
  /// other jobs threw stays with their slots).
  void finish(std::size_t slot);

  /// Whether the job of `slot` has run (or none is in flight): finish() would then not wait.
  bool has_run(std::size_t slot);

  /// finish() for every slot, dropping what the jobs threw (for a run that is stopping anyway).
  void finish_all_quietly();

 private:
  enum class State { idle, queued, running, done };
  struct Slot {
    State state = State::idle;
    std::function<void()> job;
    std::exception_ptr error;
  };

  void work();
  /// Runs the job of `slot` (queued, taken by this thread) with the mutex released.
  void run_taken(std::unique_lock<std::mutex>& lock, std::size_t slot);

  const int threads_;
  std::mutex mutex_;
  std::condition_variable job_queued_;
  std::condition_variable job_done_;
  std::vector<Slot> slots_;
  std::deque<std::size_t> queue_;  ///< slots whose job waits for a thread, in start order
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace foresight
