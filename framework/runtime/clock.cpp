#include "runtime/clock.hpp"

#include <thread>

namespace foresight {

void RealTimeClock::wait_until(double t) {
  std::this_thread::sleep_until(origin_ +
                                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(t)));
}

std::unique_ptr<Clock> make_clock(const ClockSpec& spec) {
  if (spec.mode == ClockSpec::Mode::realtime) return std::make_unique<RealTimeClock>();
  return std::make_unique<SimulatedClock>();
}

}  // namespace foresight
