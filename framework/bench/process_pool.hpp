// ProcessPool: runs jobs in child processes, up to `jobs` at once, so that a job that crashes, or
// hangs past its time limit, is recorded instead of taking the whole bench down with it.
//
// Each job runs in a fork() of the caller: it inherits the loaded plugins and the parsed bench,
// computes its result as text, and sends it back through a pipe. The parent never runs a job
// itself and uses no threads; it waits on the pipes with poll(). A job ends as
//   finished: it exited normally after sending its result;
//   crashed:  it died from a signal, or exited without a result (the tail of its stderr is kept);
//   overran:  it ran longer than time_limit seconds of wall time and was killed (SIGKILL).
// When *stop becomes true (the bench sets it on Ctrl-C), no new job starts, the running ones are
// killed and not reported, and run() returns false. Children ignore SIGINT and SIGTERM: the
// terminal and a batch scheduler send them to the whole process group, and the parent decides what
// stops. Children die with the parent
// (PR_SET_PDEATHSIG): a bench killed with SIGKILL leaves no run going on alone.
//
// POSIX only (fork, pipe, poll, waitpid). The caller must not be running other threads when it
// calls run(): a forked child holds only the forking thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace foresight {

struct JobResult {
  enum class Ending { finished, crashed, overran };
  std::uint64_t job = 0;
  Ending ending = Ending::finished;
  std::string output;         ///< what the job returned (finished jobs)
  std::string detail;         ///< for crashed and overran jobs: what happened, and the stderr tail
  double wall_seconds = 0.0;  ///< from fork to the end, as the parent saw it
};

struct ProcessPoolOptions {
  int jobs = 1;                             ///< children at once, >= 1
  double time_limit = 600.0;                ///< s of wall time per job, > 0
  const std::atomic<bool>* stop = nullptr;  ///< optional; polled about every 50 ms
};

/// Runs `work(job)` for each of `jobs` in its own child process; `on_result` is called in the
/// parent as each job ends, in the order they end. Returns false when stopped early.
/// Throws std::invalid_argument for bad options and std::system_error when a pipe or a fork fails.
bool run_in_processes(const std::vector<std::uint64_t>& jobs,
                      const std::function<std::string(std::uint64_t)>& work,
                      const std::function<void(const JobResult&)>& on_result,
                      const ProcessPoolOptions& options);

}  // namespace foresight
