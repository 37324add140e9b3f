#include "runtime/plan_workers.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace foresight {

PlanWorkers::PlanWorkers(int threads, std::size_t slots) : threads_(threads), slots_(slots) {
  if (threads < 1 || threads > kMaxThreads)
    throw std::invalid_argument("the number of planning threads must be 1 to " +
                                std::to_string(kMaxThreads) + ", got " + std::to_string(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PlanWorkers::~PlanWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  job_queued_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void PlanWorkers::start(std::size_t slot, std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  Slot& s = slots_.at(slot);
  if (s.state != State::idle)
    throw std::logic_error("PlanWorkers::start: slot " + std::to_string(slot) +
                           " already has a job in flight");
  s.job = std::move(job);
  s.error = nullptr;
  s.state = State::queued;
  if (workers_.empty()) {
    run_taken(lock, slot);
    return;
  }
  queue_.push_back(slot);
  lock.unlock();
  job_queued_.notify_one();
}

void PlanWorkers::finish(std::size_t slot) {
  std::unique_lock<std::mutex> lock(mutex_);
  Slot& s = slots_.at(slot);
  if (s.state == State::queued) {
    queue_.erase(std::find(queue_.begin(), queue_.end(), slot));
    run_taken(lock, slot);
  }
  // While a worker runs it, run the jobs queued behind it instead of waiting idle: the caller is
  // one of the pool's N threads (jobs compute from what they were handed, so who runs one changes
  // nothing but the time).
  while (s.state == State::running && !queue_.empty()) {
    const std::size_t next = queue_.front();
    queue_.pop_front();
    run_taken(lock, next);
  }
  job_done_.wait(lock, [&s] { return s.state != State::running; });
  if (s.state == State::idle) return;
  s.state = State::idle;
  if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
}

bool PlanWorkers::has_run(std::size_t slot) {
  std::lock_guard<std::mutex> lock(mutex_);
  const State state = slots_.at(slot).state;
  return state == State::done || state == State::idle;
}

void PlanWorkers::finish_all_quietly() {
  for (std::size_t slot = 0; slot < slots_.size(); ++slot) {
    try {
      finish(slot);
    } catch (...) {
      // The run is stopping for a reason of its own; this job's failure would only hide it.
    }
  }
}

void PlanWorkers::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    job_queued_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    const std::size_t slot = queue_.front();
    queue_.pop_front();
    run_taken(lock, slot);
  }
}

void PlanWorkers::run_taken(std::unique_lock<std::mutex>& lock, std::size_t slot) {
  Slot& s = slots_[slot];
  s.state = State::running;
  std::function<void()> job = std::move(s.job);
  lock.unlock();
  std::exception_ptr error;
  try {
    job();
  } catch (...) {
    error = std::current_exception();
  }
  lock.lock();
  s.error = error;
  s.state = State::done;
  job_done_.notify_all();
}

}  // namespace foresight
