// Clock: how run time relates to wall time. The run loop advances run time in fixed steps and
// asks the clock to wait until each step's time has come: a simulated clock never waits (the run
// goes as fast as the machine allows), a real-time clock sleeps until the wall clock catches up.
#pragma once

#include <chrono>
#include <memory>

#include "config/pipeline_spec.hpp"

namespace foresight {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Returns once run time `t` (seconds since the run began) may be processed.
  virtual void wait_until(double t) = 0;
  /// Whether planning latency is real (wall time passes while a planner computes).
  virtual bool is_realtime() const = 0;
};

class SimulatedClock final : public Clock {
 public:
  void wait_until(double) override {}
  bool is_realtime() const override { return false; }
};

class RealTimeClock final : public Clock {
 public:
  RealTimeClock() : origin_(std::chrono::steady_clock::now()) {}
  void wait_until(double t) override;
  bool is_realtime() const override { return true; }

 private:
  std::chrono::steady_clock::time_point origin_;
};

std::unique_ptr<Clock> make_clock(const ClockSpec& spec);

}  // namespace foresight
