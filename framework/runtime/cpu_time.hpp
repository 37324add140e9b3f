// CPU time of the calling thread, to report what a replan cost the machine apart from how loaded
// it was: on a shared machine the wall time of plan() mostly measures the other processes.
#pragma once

namespace foresight {

/// Seconds of CPU time the calling thread has used (CLOCK_THREAD_CPUTIME_ID), for differences.
double thread_cpu_seconds();

}  // namespace foresight
