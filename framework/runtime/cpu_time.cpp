#include "runtime/cpu_time.hpp"

#include <time.h>

namespace foresight {

double thread_cpu_seconds() {
  timespec now{};
  // Linux always has the thread CPU clock; a failure leaves zero, so differences read as 0.
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace foresight
