// Deadline: when a planner must return, as a termination condition object (OMPL style).
//
// It is wall-clock time: the host gives the planner a compute budget. A planner checks expired()
// in its loops and returns its best valid result (or PlanStatus::timeout) once it is.
#pragma once

#include <chrono>
#include <limits>

namespace foresight {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  static Deadline never() { return Deadline(Clock::time_point::max()); }
  static Deadline in_seconds(double seconds) {
    if (!(seconds < 1e9)) return never();
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(seconds)));
  }

  bool expired() const { return Clock::now() >= end_; }
  double remaining_seconds() const {
    if (end_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(end_ - Clock::now()).count();
  }

 private:
  explicit Deadline(Clock::time_point end) : end_(end) {}
  Clock::time_point end_;
};

}  // namespace foresight
