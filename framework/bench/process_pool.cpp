#include "bench/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace foresight {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kStderrTail = 4000;  ///< bytes of a crashed job's stderr kept in its detail
constexpr int kPollMilliseconds = 50;
constexpr int kUncaughtExceptionExit = 70;
constexpr int kOrphanExit = 71;

[[noreturn]] void throw_errno(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

void write_all(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return;  // the parent is gone; nothing to report to
    written += static_cast<std::size_t>(n);
  }
}

/// The child's side: run the job, send its result, leave without running the parent's exit
/// handlers (they belong to the parent's state). It dies with its parent: a bench killed with
/// SIGKILL leaves no run behind (the parent may have died before prctl, hence the check after).
[[noreturn]] void run_child(std::uint64_t job,
                            const std::function<std::string(std::uint64_t)>& work, int result_fd,
                            int stderr_fd, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kOrphanExit);
  // The terminal's Ctrl-C and a scheduler's SIGTERM reach the whole process group: the parent
  // decides what stops, and a run killed by them must not be recorded as crashed.
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGTERM, SIG_IGN);
  ::dup2(stderr_fd, STDERR_FILENO);
  ::close(stderr_fd);
  int code = 0;
  try {
    write_all(result_fd, work(job));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "uncaught exception: %s\n", error.what());
    code = kUncaughtExceptionExit;
  } catch (...) {
    std::fprintf(stderr, "uncaught exception of unknown type\n");
    code = kUncaughtExceptionExit;
  }
  std::fflush(nullptr);
  ::close(result_fd);
  ::_exit(code);
}

struct Child {
  std::uint64_t job = 0;
  pid_t pid = -1;
  int result_fd = -1;
  int stderr_fd = -1;
  Clock::time_point started;
  std::string output;
  std::string stderr_tail;
};

/// Reads what is available; false at end of file (or an error).
bool drain(int fd, std::string& into, std::size_t keep_last = std::string::npos) {
  char buffer[65536];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) return false;
  into.append(buffer, static_cast<std::size_t>(n));
  if (keep_last != std::string::npos && into.size() > keep_last)
    into.erase(0, into.size() - keep_last);
  return true;
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

Child start_child(std::uint64_t job, const std::function<std::string(std::uint64_t)>& work) {
  int result_pipe[2];
  int stderr_pipe[2];
  if (::pipe(result_pipe) != 0) throw_errno("pipe");
  if (::pipe(stderr_pipe) != 0) {
    ::close(result_pipe[0]);
    ::close(result_pipe[1]);
    throw_errno("pipe");
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {result_pipe[0], result_pipe[1], stderr_pipe[0], stderr_pipe[1]}) ::close(fd);
    throw_errno("fork");
  }
  if (pid == 0) {
    ::close(result_pipe[0]);
    ::close(stderr_pipe[0]);
    run_child(job, work, result_pipe[1], stderr_pipe[1], parent);
  }
  ::close(result_pipe[1]);
  ::close(stderr_pipe[1]);
  for (int fd : {result_pipe[0], stderr_pipe[0]}) ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  return Child{job, pid, result_pipe[0], stderr_pipe[0], Clock::now(), {}, {}};
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string with_stderr(std::string detail, const std::string& tail) {
  if (tail.empty()) return detail;
  return detail + "; stderr: " + tail;
}

JobResult finish(Child& child) {
  while (child.stderr_fd >= 0 && drain(child.stderr_fd, child.stderr_tail, kStderrTail)) {
  }
  close_fd(child.stderr_fd);
  close_fd(child.result_fd);
  const int status = wait_for(child.pid);
  JobResult result;
  result.job = child.job;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - child.started).count();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !child.output.empty()) {
    result.output = std::move(child.output);
    return result;
  }
  result.ending = JobResult::Ending::crashed;
  if (WIFSIGNALED(status))
    result.detail =
        with_stderr(std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                        strsignal(WTERMSIG(status)) + ")",
                    child.stderr_tail);
  else
    result.detail =
        with_stderr("exited with code " + std::to_string(WEXITSTATUS(status)) + " without a result",
                    child.stderr_tail);
  return result;
}

JobResult kill_overrun(Child& child, double time_limit) {
  ::kill(child.pid, SIGKILL);
  wait_for(child.pid);
  while (child.stderr_fd >= 0 && drain(child.stderr_fd, child.stderr_tail, kStderrTail)) {
  }
  close_fd(child.stderr_fd);
  close_fd(child.result_fd);
  JobResult result;
  result.job = child.job;
  result.ending = JobResult::Ending::overran;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - child.started).count();
  result.detail =
      with_stderr("stopped after the run time limit of " + std::to_string(time_limit) + " s",
                  child.stderr_tail);
  return result;
}

void kill_all(std::vector<Child>& running) {
  for (Child& child : running) {
    ::kill(child.pid, SIGKILL);
    wait_for(child.pid);
    close_fd(child.result_fd);
    close_fd(child.stderr_fd);
  }
  running.clear();
}

/// Reads whatever the children have written; moves the children whose result pipe closed, or
/// whose time is up, out of `running` and reports them.
void service(std::vector<Child>& running, const ProcessPoolOptions& options,
             const std::function<void(const JobResult&)>& on_result) {
  std::vector<pollfd> fds;
  for (const Child& child : running) {
    fds.push_back({child.result_fd, POLLIN, 0});
    fds.push_back({child.stderr_fd, static_cast<short>(child.stderr_fd >= 0 ? POLLIN : 0), 0});
  }
  if (::poll(fds.data(), fds.size(), kPollMilliseconds) < 0 && errno != EINTR) throw_errno("poll");
  std::vector<Child> still_running;
  for (std::size_t i = 0; i < running.size(); ++i) {
    Child& child = running[i];
    if (child.stderr_fd >= 0 && (fds[2 * i + 1].revents & (POLLIN | POLLHUP | POLLERR)) != 0 &&
        !drain(child.stderr_fd, child.stderr_tail, kStderrTail))
      close_fd(child.stderr_fd);
    bool ended = false;
    if ((fds[2 * i].revents & (POLLIN | POLLHUP | POLLERR)) != 0)
      ended = !drain(child.result_fd, child.output);
    const double elapsed = std::chrono::duration<double>(Clock::now() - child.started).count();
    if (ended)
      on_result(finish(child));
    else if (elapsed > options.time_limit)
      on_result(kill_overrun(child, options.time_limit));
    else
      still_running.push_back(std::move(child));
  }
  running = std::move(still_running);
}

}  // namespace

bool run_in_processes(const std::vector<std::uint64_t>& jobs,
                      const std::function<std::string(std::uint64_t)>& work,
                      const std::function<void(const JobResult&)>& on_result,
                      const ProcessPoolOptions& options) {
  if (options.jobs < 1)
    throw std::invalid_argument("the number of jobs must be at least 1, got " +
                                std::to_string(options.jobs));
  if (!(options.time_limit > 0.0)) throw std::invalid_argument("the run time limit must be > 0 s");
  const auto stopped = [&options] { return options.stop != nullptr && options.stop->load(); };
  std::vector<Child> running;
  std::size_t next = 0;
  try {
    while (next < jobs.size() || !running.empty()) {
      if (stopped()) {
        kill_all(running);
        return false;
      }
      while (next < jobs.size() && running.size() < static_cast<std::size_t>(options.jobs))
        running.push_back(start_child(jobs[next++], work));
      service(running, options, on_result);
    }
  } catch (...) {
    kill_all(running);
    throw;
  }
  return !stopped() || next == jobs.size();
}

}  // namespace foresight
